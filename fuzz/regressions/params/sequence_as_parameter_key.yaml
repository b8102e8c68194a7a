gait:
  ? [x]
  : 1
