# A 90 degree left turn at 2 m/s: straight, a yaw rate of 0.5 rad/s for pi/2 / 0.5 s, straight again on the new
# heading (heading mode before and after).
name: turn-90
duration_s: 16
commands:
  - {t: 0, vx: 2, heading_deg: 0}
  - {t: 6, vx: 2, wz: 0.5}
  - {t: 9.1416, vx: 2, heading_deg: 90}
