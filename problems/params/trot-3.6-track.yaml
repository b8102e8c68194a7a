# A stable limit cycle at the 3.6 m/s command whose stance tracks roll and pitch within the paper's 0.1 deg (Fig. 9):
# the best of `gaittune tune problems/trot-3.6-track.yaml` (the tool's (1+1)-ES from trot-3.6-stable.yaml with
# stiffer roll gains, 300 evaluations; problems/README.md "A stable cycle at 3.6 m/s"). 30 s at 3.606 m/s, roll /
# pitch tracking RMS 0.048 / 0.068 deg. Its cycle's basin is small: `gaittune cycle --params THIS --speed 3.6
# --settle 8` finds it (max |lambda| 0.894, reproduces, decay 0.8875 against 0.8881 predicted); from the default
# 10 s settled point the strides have not reached it. Units and meaning: problems/params/README.md.
gait:
  accel: 1.1438507401480513
  height_tof: 0.6205497582930524
  stance_time: 0.277699903497544
  stance_time_adapt: 0.0
phase:
  continuous_events: 1
  debounce: 0.003
  firm_slip_speed: 0.05
  firm_time: 0.005
  firm_max_time: 0.06
  min_stance: 0.04
step:
  neutral_gain: 1.0422327176990083
  k_vx: 0.0737035146125039
  ki_vx: 0.04888432028424962
  i_vx_max: 0.47931472256931223
  k_vy: 0.08398773784780436
  k_yaw: 0.03
  leg_length_td: 0.573781622678067
  max_td_angle: 0.5995712574667122
  thrust_energy: 14.904372558118435
  k_height: 331.57604897730073
  thrust_max: 87.2582633208767
  thrust_rate: 14.96377636636724
  td_preload: 0.3521569259608535
  pitch_nominal: 0
swing:
  extend_at_tof: 1
  retract: 0.1055692102205592
  retract_time: 0.04469028648649159
  extend_time: 0.12245909195207079
  extend_lead: 0.05
  swing_fraction: 1.004509974887595
  kp_hip: 395.9213242030403
  kd_hip: 15.490902877114356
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
  k_roll: 1501.7826033890321
  kd_roll: 77.91005496197998
  k_pitch: 1063.9116476424235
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
