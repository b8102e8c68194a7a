# A figure eight at 1.5 m/s: a full circle to the left at 0.75 rad/s (2 m radius), then one to the right.
name: figure-eight
duration_s: 25
commands:
  - {t: 0, vx: 1.5, heading_deg: 0}
  - {t: 4, vx: 1.5, wz: 0.75}
  - {t: 12.378, vx: 1.5, wz: -0.75}
  - {t: 20.756, vx: 1.5, heading_deg: 0}
