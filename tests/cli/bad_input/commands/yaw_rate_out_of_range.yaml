commands:
  - {t: 0, vx: 1, wz: 45}
