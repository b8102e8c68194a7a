# hand.yaml with nine values changed (found by a random search over swing, thrust and placement values, scored with
# `gaittune cycle --quick` at 3.6 m/s, issue 12): at the 3.6 m/s command osc-closed runs a stable limit cycle, but
# at 3.44 m/s, with the speed integral held at its clamp step.i_vx_max (0.4 m). Freed (i_vx_max 0.405-0.6) or with
# step.neutral_gain 0.5-0.92 the trot reaches 3.47-3.63 m/s and the strides wander (quick score 1.60-1.75); with
# swing.kd_knee 0 the score is 1.78, with swing.extend_time 0.04 it falls (problems/README.md, issue 12;
# tests/cycle/trot_stride_map_test.cpp). Units and meaning: problems/params/README.md.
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
