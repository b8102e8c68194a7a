# Start of problems/trot-3.6-cycle.yaml (issue 6): the best of `gaittune tune problems/trot-3.6.yaml` (issue 5)
# with the limit-cycle settings on (phase.continuous_events, swing.extend_at_tof, gait.stance_time_adapt 0), then
# tuned once more (400 LN_SBPLX evaluations, the trot-3.6 objective plus limit_cycle: 20 scored by the local
# multiplier at the settled point, the hook before the cycle score). At 3.6 m/s its fixed point is still unstable
# (max |lambda| 1.11): trot-3.6-cycle.yaml takes it from there with the cycle score.
gait:
  accel: 0.5289871256954173
  height_tof: 0.6072894820575919
  stance_time: 0.3691285552978516
  stance_time_adapt: 0
hip:
  k_pitch: 1500
  k_roll: 600
  k_yaw: 30
  kd_pitch: 100
  kd_roll: 40
phase:
  continuous_events: 1
  debounce: 0.003
  firm_max_time: 0.06
  firm_slip_speed: 0.05
  firm_time: 0.005
  min_stance: 0.04
stance:
  ground_mass: 0
  k_pitch: 2093.892159788182
  k_roll: 934.4922288889305
  k_yaw_rate: 20
  kd_pitch: 96.09934603171311
  kd_roll: 60.00000000000001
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
  k_height: 183.71588908401213
  k_vx: 0.26845942845592563
  k_vy: 0.08
  k_yaw: 0.03
  ki_vx: 0.10325349873270051
  leg_length_td: 0.5992005308333072
  max_td_angle: 0.8877254216993735
  neutral_gain: 0.8451932452126276
  pitch_nominal: 0
  td_preload: 0.29625
  thrust_energy: 120
  thrust_max: 78.24036922515609
  thrust_rate: 15.918740329324246
swing:
  extend_at_tof: 1
  extend_lead: 0.11420502182239327
  extend_time: 0.039999999999999994
  kd_abad: 12
  kd_hip: 11.369318648605237
  kd_knee: 0
  kp_abad: 300
  kp_hip: 100
  kp_knee: 0
  retract: 0.134124635099775
  retract_time: 0.06
  swing_fraction: 0.41666944678649975
