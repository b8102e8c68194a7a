duration_s: 5
commands:
  - {t: 0, vx: 1}
  - {t: 6, vx: 2}
