# Start of problems/trot-3.6-cycle-hip.yaml (issue 6): the best of `gaittune tune problems/trot-3.6-hip.yaml`
# (issue 5) with the limit-cycle settings on (phase.continuous_events, swing.extend_at_tof, gait.stance_time_adapt 0).
gait:
  accel: 0.6126689555722232
  height_tof: 0.6103580837519894
  stance_time: 0.17242562438967968
  stance_time_adapt: 0
hip:
  k_pitch: 724.7828882664232
  k_roll: 317.4583862855064
  k_yaw: 30
  kd_pitch: 312.5752803932647
  kd_roll: 46.39809213030893
phase:
  continuous_events: 1
  debounce: 0.003
  firm_max_time: 0.06
  firm_slip_speed: 0.05
  firm_time: 0.005
  min_stance: 0.04
stance:
  ground_mass: 0
  k_pitch: 900
  k_roll: 900
  k_yaw_rate: 20
  kd_pitch: 60
  kd_roll: 60
  pitch_centre: 1
  sigma_cut: 0.01
  spline_min: 0.05
  td_damping: 5
  w_vx: 1
  w_vy: 1
  w_vz: 1
  w_wx: 10
  w_wy: 10
  w_wz: 1
step:
  i_vx_max: 0.4
  k_height: 4110.9197838911705
  k_vx: 0.29233441219154344
  k_vy: 0.08
  k_yaw: 0.03
  ki_vx: 0.09843954774660939
  leg_length_td: 0.6169140290518254
  max_td_angle: 0.6958461755135902
  neutral_gain: 0.8289985923681653
  pitch_nominal: 0
  td_preload: 0.3
  thrust_energy: 10.195365074944405
  thrust_max: 107.08300353430786
  thrust_rate: 2.806421743897613
swing:
  extend_at_tof: 1
  extend_lead: 0.06494077631012446
  extend_time: 0.04
  kd_abad: 12
  kd_hip: 26.19731429655757
  kd_knee: 0
  kp_abad: 300
  kp_hip: 307.5098864296876
  kp_knee: 0
  retract: 0.16685690847630202
  retract_time: 0.06
  swing_fraction: 0.7290134007965297
