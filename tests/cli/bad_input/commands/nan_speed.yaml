commands:
  - {t: 0, vx: .nan}
