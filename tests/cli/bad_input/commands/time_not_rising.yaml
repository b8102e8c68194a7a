commands:
  - {t: 0, vx: 1}
  - {t: 0, vx: 2}
