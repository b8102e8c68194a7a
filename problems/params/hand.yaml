# The hand-set trot: the controller's defaults written out (ControllerParams; units and meaning in README.md here),
# the start of the 2 m/s main job (trot-2.yaml) and of the 3.6 m/s search (trot-3.6.yaml, where it falls).
# The feet land at rest (swing.retraction 1), heights are taken from the ground plane of the feet's contacts. Round
# hand-set values moved by a short search at 1.5 m/s on flat ground and slopes: at 1.5 m/s osc-closed has a stable
# limit cycle (docs/results.md#hand-set) and trots up 0.08 rad and down 0.05 rad (tests/control/trot_controller_test.cpp).
# Task weights: the paper's [10, 10, 1, 1, 1, 1] (Fig. 9); hand_lateral.yaml has [2, 2, 1, 1, 3, 1] (Fig. 10).
gait:
  accel: 1.0
  yaw_accel: 2.0
  k_heading: 2.0
  yaw_rate_max: 1.0
  height_tof: 0.62
  stance_time: 0.2901
phase:
  debounce: 0.003
  firm_slip_speed: 0.05
  firm_time: 0.005
  firm_max_time: 0.06
  min_stance: 0.04
step:
  neutral_gain: 1.152
  k_vx: 0.08613
  ki_vx: 0.05073
  i_vx_max: 1.2
  lateral_neutral_gain: 0.45
  k_centripetal: 0.8
  k_vy: 0.08
  k_yaw: 0.03
  leg_length_td: 0.575
  max_td_angle: 0.6
  thrust_energy: 15.49
  k_height: 505.7
  thrust_max: 80
  thrust_rate: 8
  td_preload: 0.3313
  pitch_nominal: 0
swing:
  retract: 0.1075
  retract_time: 0.06
  extend_time: 0.0365
  extend_lead: 0.05
  swing_fraction: 0.8849
  retraction: 1
  kp_hip: 400
  kd_hip: 15
  kp_abad: 300
  kd_abad: 12
  kp_knee: 0
  kd_knee: 0
stance:
  w_wx: 10
  w_wy: 10
  w_wz: 1
  w_vx: 1
  w_vy: 1
  w_vz: 1
  k_roll: 1149
  kd_roll: 52.79
  k_pitch: 1056
  kd_pitch: 75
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
