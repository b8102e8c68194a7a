# The tuned 3.6 m/s trot (`gaittune tune problems/trot-3.6-skidding.yaml`: its best.yaml's parameters, best 15.22) with
# its feet landing at rest: swing.retraction 1 (the swing leg sweeps back before touchdown: the feet landed skidding
# at 2.2 m/s), step.speed_mean 1 (the speed integral on the step's mean speed) and step.i_vx_max 1.0 (was 0.507,
# where the integral sat). Nothing re-tuned. 30 s at 3.602 m/s, stance roll / pitch tracking RMS 0.095 / 0.005 deg
# (the paper's Fig. 9: within 0.1). Its cycle's basin is small: `gaittune cycle --params THIS --speed 3.6 --settle 8`
# finds it (max |lambda| 0.865, reproduces, decay 0.9213 against 0.9208 predicted); from the default 10 s settled
# point the strides have not reached it. Measured: problems/README.md "Landing at rest". Units and meaning:
# problems/params/README.md.
gait:
  accel: 1.0000000000000002
  height_tof: 0.6437806562030135
  stance_time: 0.26340677611011504
  stance_time_adapt: 0
phase:
  continuous_events: 1
  debounce: 0.003
  firm_max_time: 0.06
  firm_slip_speed: 0.05
  firm_time: 0.005
  min_stance: 0.04
step:
  ground_estimate: 0
  i_vx_max: 1
  k_height: 706.4386331677041
  k_vx: 0.012941150989293864
  k_vy: 0.08
  k_yaw: 0.03
  ki_vx: 0.028736113735741642
  leg_length_td: 0.5802616344940783
  max_td_angle: 0.5768616090075476
  neutral_gain: 1.157476132219518
  pitch_nominal: 0
  speed_mean: 1
  td_preload: 0.3263043706532772
  thrust_energy: 12.823178923286944
  thrust_max: 81.63776279463305
  thrust_rate: 9.250907172227091
swing:
  extend_at_tof: 1
  extend_lead: 0.05
  extend_time: 0.017053692133486266
  kd_abad: 12
  kd_hip: 20.778298420079512
  kd_knee: 1.4109264407872772
  kp_abad: 300
  kp_hip: 442.62102947069826
  kp_knee: 0
  retract: 0.13268771836030097
  retract_time: 0.05104663375172533
  retraction: 1
  swing_fraction: 0.8221770032533771
stance:
  ground_mass: 0
  k_pitch: 1104.3654739261958
  k_roll: 900.0000000000002
  k_yaw_rate: 20
  kd_pitch: 63.60021419759227
  kd_roll: 58.13349066680867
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
  yaw_passive: 1
hip:
  k_pitch: 1500
  k_roll: 600
  k_yaw: 30
  kd_pitch: 100
  kd_roll: 40
