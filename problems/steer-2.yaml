# Steering at 2 m/s: the step controller's lateral and yaw laws (docs/control.md "Steering") tuned on the default
# 3.6 m/s trot (params/trot-3.6.yaml) for turns of +-0.5 rad/s and sideways trots of +-0.3 m/s at 2 m/s, with the
# straight 3.6 m/s trot kept on its feet. Steered scenarios score tracking against the commands
# (problems/README.md); the straight one its speed. The courses in courses/ are the check (not tuned on).
name: steer-2
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/trot-3.6.yaml
parameters:
  - {name: step.lateral_neutral_gain, bounds: [0.0, 1.5]}
  - {name: step.k_centripetal, bounds: [0.0, 2.5]}
  - {name: step.k_vy, bounds: [0.0, 0.4]}
  - {name: step.k_yaw, bounds: [0.0, 0.2]}
  - {name: stance.k_yaw_rate, bounds: [1, 100], scale: log}
  - {name: stance.w_wz, bounds: [0.1, 30], scale: log}
  - {name: gait.k_heading, bounds: [0.3, 8], scale: log}
  - {name: gait.yaw_accel, bounds: [0.5, 10], scale: log}
scenarios:
  - {name: turn-left, speed_m_s: 2.0, yaw_rate_rad_s: 0.5, duration_s: 10, warmup_s: 4, perturb_seeds: [1]}
  - {name: turn-right, speed_m_s: 2.0, yaw_rate_rad_s: -0.5, duration_s: 10, warmup_s: 4, perturb_seeds: [2]}
  - {name: left, speed_m_s: 2.0, lateral_speed_m_s: 0.3, duration_s: 10, warmup_s: 4, perturb_seeds: [3]}
  - {name: right, speed_m_s: 2.0, lateral_speed_m_s: -0.3, duration_s: 10, warmup_s: 4, perturb_seeds: [4]}
  - {name: course, commands: courses/turn-90.yaml, duration_s: 16, warmup_s: 5, perturb_seeds: [5]}
  - {name: straight, speed_m_s: 3.6, duration_s: 10, warmup_s: 4, perturb_seeds: [6]}
aggregation: mean
objective:
  survival: 100
  speed_error: 20
  speed_rms: 2
  lateral_drift: 10
  yaw: 10
  roll_pitch: 1
  tof_height: 2
constraints:
  must_not_fall: true
  penalty: 100
optimizer:
  algorithm: ES_ONE_PLUS_ONE
  max_evaluations: 300
  max_time_s: 0
  initial_step: 0.08
  seed: 1
