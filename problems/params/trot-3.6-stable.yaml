# hand_pinned.yaml with 22 values moved by a (1+1) evolution strategy over 25 of them, each probe scored by the
# quick cycle score and the settled speed at 3.6 m/s (`gaittune cycle --quick --speed 3.6`): a trot at the
# commanded 3.6 m/s with its speed integral at a tight clamp, for the limit-cycle tests
# (tests/cycle/trot_stride_map_test.cpp). Full precision matters: the cycle's basin is small. Units and meaning:
# problems/params/README.md.
gait:
  accel: 1.018875014644792
  height_tof: 0.6204677553110287
  stance_time: 0.29945552435128264
phase:
  debounce: 0.003
  firm_slip_speed: 0.05
  firm_time: 0.005
  firm_max_time: 0.06
  min_stance: 0.04
step:
  neutral_gain: 0.9353756606463521
  k_vx: 0.0737035146125039
  ki_vx: 0.04693233392222638
  i_vx_max: 0.4155126599078909
  k_vy: 0.08
  k_yaw: 0.03
  leg_length_td: 0.5749369167043263
  max_td_angle: 0.6158041509236061
  thrust_energy: 15.05491329835079
  k_height: 318.2774992956656
  thrust_max: 80.61387457635946
  thrust_rate: 14.864321906939232
  td_preload: 0.3391353242563145
  pitch_nominal: 0
swing:
  retract: 0.1126
  retract_time: 0.04469028648649159
  extend_time: 0.1221
  extend_lead: 0.05
  swing_fraction: 0.9964691048467311
  kp_hip: 387.83556765780173
  kd_hip: 15.302968514780728
  kp_abad: 300
  kd_abad: 12
  kp_knee: 0
  kd_knee: 3.5486
stance:
  w_wx: 10
  w_wy: 10
  w_wz: 1
  w_vx: 1
  w_vy: 1
  w_vz: 1
  k_roll: 891.0628536481488
  kd_roll: 62.58574092438642
  k_pitch: 1020.9081552623509
  kd_pitch: 61.05303553495362
  k_yaw_rate: 20
  sigma_cut: 0.01
  ground_mass: 0
  pitch_centre: 1.0
  spline_min: 0.05
  td_damping: 5
hip:
  k_roll: 600
  kd_roll: 40
  k_pitch: 1500
  kd_pitch: 100
  k_yaw: 30
