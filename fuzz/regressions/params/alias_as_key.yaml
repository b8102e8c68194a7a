gait:
  &k accel: 1
  *k : 2
