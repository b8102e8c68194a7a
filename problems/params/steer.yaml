# The steering trot: the default 3.6 m/s trot (trot-3.6.yaml) with its lateral and yaw laws tuned for turns and
# sideways trots at 2 m/s, the best of problems/steer-2.yaml (gaittune tune problems/steer-2.yaml, 300 evaluations of
# the (1+1)-ES), its parameter set written out. It drives the shipped courses (courses/; docs/results.md#steering).
gait:
  accel: 1.1923547023726244
  yaw_accel: 1.4216404596676535
  k_heading: 1.9739416454920389
  yaw_rate_max: 1
  height_tof: 0.6197198891219848
  stance_time: 0.2544787692455078
phase:
  debounce: 0.003
  firm_slip_speed: 0.05
  firm_time: 0.005
  firm_max_time: 0.06
  min_stance: 0.04
step:
  neutral_gain: 1.1595576516599673
  k_vx: 4.746988520945156e-05
  ki_vx: 0.020513735974652586
  i_vx_max: 1.2
  lateral_neutral_gain: 0.46577781981920463
  k_centripetal: 0.9117221032176682
  k_vy: 0.0846911672634594
  k_yaw: 0.07663852345965726
  leg_length_td: 0.5877800693559082
  td_length_split: 0.00014066216733052937
  max_td_angle: 0.6327317556444378
  thrust_energy: 12.698905396633945
  k_height: 692.0146269646959
  thrust_max: 125.99753931859638
  thrust_rate: 14.621096565483002
  td_preload: 0.34681331646627545
  pitch_nominal: 0
swing:
  retract: 0.11444485424242082
  retract_time: 0.03712989034238762
  extend_time: 0.03025675034731109
  extend_lead: 0.05
  swing_fraction: 0.8973487898915589
  retraction: 1
  retraction_time: 0.03
  kp_hip: 426.58033030708896
  kd_hip: 22.70322313397174
  kp_abad: 300
  kd_abad: 12
  kp_knee: 0
  kd_knee: 0.5277549972158544
stance:
  w_wx: 10
  w_wy: 10
  w_wz: 1.6093234439261117
  w_vx: 1
  w_vy: 1
  w_vz: 1
  k_roll: 804.8730881404866
  kd_roll: 59.27307426721104
  k_pitch: 792.6593210074109
  kd_pitch: 101.15829373367143
  k_yaw_rate: 83.79887189120902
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
