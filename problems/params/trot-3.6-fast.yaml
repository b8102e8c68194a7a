# The best of problems/trot-3.6.yaml tuned with the fast simulation settings (2 ms steps, the controller at 500 Hz:
# SimOptions::fast()), from the same start and seed as trot-3.6.yaml, which is tuned with the default accurate ones.
# The other side of the transfer check (tests/sim/settings_transfer_test.cpp, docs/simulation.md).
gait:
  accel: 0.8845246169004096
  height_tof: 0.6156950670502819
  stance_time: 0.25949109845301865
phase:
  debounce: 0.003
  firm_slip_speed: 0.05
  firm_time: 0.005
  firm_max_time: 0.06
  min_stance: 0.04
step:
  neutral_gain: 1.1213935531277544
  k_vx: 0.006131231539188647
  ki_vx: 0.022645189175431034
  i_vx_max: 1.2
  k_vy: 0.08
  k_yaw: 0.03
  leg_length_td: 0.5885576734461287
  td_length_split: 0.0002946142063576136
  max_td_angle: 0.6279587111092042
  thrust_energy: 14.498966284524135
  k_height: 466.5623629684238
  thrust_max: 109.01914756535213
  thrust_rate: 39.01526154162531
  td_preload: 0.3475362501480554
  pitch_nominal: 0
swing:
  retract: 0.12617185168294162
  retract_time: 0.05358096868806841
  extend_time: 0.019556991294903563
  extend_lead: 0.05
  swing_fraction: 1.0742752607447172
  retraction: 1
  retraction_time: 0.03
  kp_hip: 411.92605241498603
  kd_hip: 23.198607397074525
  kp_abad: 300
  kd_abad: 12
  kp_knee: 0
  kd_knee: 0.13812676254179065
stance:
  w_wx: 10
  w_wy: 10
  w_wz: 1
  w_vx: 1
  w_vy: 1
  w_vz: 1
  k_roll: 698.3145802644916
  kd_roll: 58.33052645207053
  k_pitch: 900.2908663221066
  kd_pitch: 104.51942531698117
  k_yaw_rate: 20
  yaw_passive: true
  sigma_cut: 0.01
  ground_mass: 0
  pitch_centre: 1
  spline_min: 0.05
  td_damping: 5
hip:
  k_roll: 600
  kd_roll: 40
  k_pitch: 1500
  kd_pitch: 100
  k_yaw: 30
