# The hand-set trot (hand.yaml, the controller's defaults) for the baselines osc-open and hip-torque: their knee
# springs land with less preload (0.3 rad made both fall). Units and meaning: README.md here.
step:
  td_preload: 0.1
