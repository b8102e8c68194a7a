commands:
  - {t: 0, vx: 1e400}
