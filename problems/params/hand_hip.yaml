# The hip-torque baseline (Eqs. 56-57) with hand-set gains: hand_baselines.yaml with the grid phase logic of
# issues 4-5 (phase.continuous_events 0, swing.extend_at_tof 0, gait.stance_time_adapt 0.5), as hand_grid.yaml is
# for hand.yaml. Why: with the limit-cycle phase logic these gains let the torso sink with all four feet down and
# the baseline falls within 5 s at 1.5 and 2.5 m/s; with the grid logic it trots 30 s at both and falls at 3.6 m/s,
# as the paper's baseline does (docs/control.md, tests/control/trot_controller_test.cpp). Units: params/README.md.
gait:
  accel: 1.0
  height_tof: 0.62
  stance_time: 0.30
  stance_time_adapt: 0.5
phase:
  continuous_events: 0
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
  k_height: 400
  thrust_max: 80
  thrust_rate: 8
  td_preload: 0.1
  pitch_nominal: 0
swing:
  extend_at_tof: 0
  retract: 0.12
  retract_time: 0.06
  extend_time: 0.04
  extend_lead: 0.05
  swing_fraction: 0.8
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
