# Hand-set trot controller parameters. Units and meaning: problems/params/README.md.
# Only values that differ from the defaults matter, but the set is written out so it reads as one whole.
# Task weights: the paper's [10, 10, 1, 1, 1, 1] (Fig. 9); hand_lateral.yaml has [2, 2, 1, 1, 3, 1] (Fig. 10).
gait:
  accel: 1.0
  height_tof: 0.62
  stance_time: 0.30
phase:
  debounce: 0.003
  firm_slip_speed: 0.05
  firm_time: 0.005
  firm_max_time: 0.06
  min_stance: 0.04
step:
  neutral_gain: 1.0
  k_vx: 0.08
  ki_vx: 0.05
  i_vx_max: 0.4
  k_vy: 0.08
  k_yaw: 0.03
  leg_length_td: 0.575
  max_td_angle: 0.6
  thrust_energy: 15
  k_height: [4