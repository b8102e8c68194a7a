# The hand-set trot (hand.yaml, the controller's defaults) with the paper's Fig. 10 task weights [2, 2, 1, 1, 3, 1]:
# roll and pitch weighed less, lateral velocity more. Units and meaning: README.md here.
stance:
  w_wx: 2
  w_wy: 2
  w_vy: 3
