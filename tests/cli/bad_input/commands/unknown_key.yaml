commands:
  - {t: 0, vx: 1, yaw: 0.2}
