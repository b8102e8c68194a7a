commands:
  - {t: 0, vx: 1, wz: 0.2, heading_deg: 30}
