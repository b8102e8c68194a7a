# 60 s straight at 3.6 m/s in heading mode: the heading held at 0 by the heading law alone.
name: straight-3.6
duration_s: 60
commands:
  - {t: 0, vx: 3.6, heading_deg: 0}
