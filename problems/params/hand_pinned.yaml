# A hand-set trot with nine swing, thrust and placement values changed, found by a random search scored with
# `gaittune cycle --quick` at 3.6 m/s: a trot at the 3.6 m/s command whose speed integral is held at a tight clamp
# (step.i_vx_max 0.4 m), so that the integral is a constant. The limit-cycle tests use it for what holding and
# freeing the integral does to the cycle, and for a stable cycle whose basin is small enough for the quick analysis
# to miss it (tests/cycle/trot_stride_map_test.cpp). Units and meaning: problems/params/README.md.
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
  neutral_gain: 0.9566
  k_vx: 0.08
  ki_vx: 0.05
  i_vx_max: 0.4
  k_vy: 0.08
  k_yaw: 0.03
  leg_length_td: 0.575
  max_td_angle: 0.6
  thrust_energy: 15
  k_height: 320.2896
  thrust_max: 80
  thrust_rate: 13.7002
  td_preload: 0.3406
  pitch_nominal: 0
swing:
  retract: 0.1126
  retract_time: 0.0449
  extend_time: 0.1221
  extend_lead: 0.05
  swing_fraction: 1.0098
  kp_hip: 400
  kd_hip: 15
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
  k_roll: 900
  kd_roll: 60
  k_pitch: 900
  kd_pitch: 60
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
