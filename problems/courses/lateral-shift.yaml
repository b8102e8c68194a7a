# A 0.5 m/s lateral shift while trotting forward at 1 m/s: 2 s to the left, then straight on, the heading held.
name: lateral-shift
duration_s: 16
commands:
  - {t: 0, vx: 1, heading_deg: 0}
  - {t: 6, vx: 1, vy: 0.5, heading_deg: 0}
  - {t: 8, vx: 1, heading_deg: 0}
