# Speed steps on a straight line: 1 -> 3.6 -> 1 m/s, holding the start heading.
name: speed-steps
duration_s: 24
commands:
  - {t: 0, vx: 1, heading_deg: 0}
  - {t: 8, vx: 3.6, heading_deg: 0}
  - {t: 16, vx: 1, heading_deg: 0}
