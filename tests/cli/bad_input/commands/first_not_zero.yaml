commands:
  - {t: 0.5, vx: 1}
