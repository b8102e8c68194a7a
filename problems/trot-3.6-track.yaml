# The 3.6 m/s trot's stance tracking (the paper's Fig. 9: roll and pitch within 0.1 deg) on a stable cycle, by the
# tool's own (1+1)-ES: from params/trot-3.6-stable.yaml (a stable cycle at 3.594 m/s, roll tracking 0.117 deg) with
# stiffer roll gains (stance.k_roll 1500, kd_roll 80: roll 0.077 deg, but the cycle is lost, quick score 1.63), one
# 14 s cruise run per evaluation scored by speed, roll/pitch tracking and lateral drift, the cycle score as a
# constraint (max_multiplier 1). Measured: problems/README.md "A stable cycle at 3.6 m/s".
name: trot-3.6-track
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/trot-3.6-stable.yaml
parameters:
  - {name: gait.accel, bounds: [0.3, 3.0], scale: log}
  - {name: gait.height_tof, bounds: [0.55, 0.70]}
  - {name: gait.stance_time, bounds: [0.10, 0.40]}
  - {name: step.neutral_gain, bounds: [0.3, 1.6]}
  - {name: step.k_vx, bounds: [0.0, 0.3]}
  - {name: step.ki_vx, bounds: [0.0, 0.3]}
  - {name: step.i_vx_max, bounds: [0.2, 1.2]}
  - {name: step.k_vy, bounds: [0.0, 0.5]}
  - {name: step.leg_length_td, bounds: [0.50, 0.62]}
  - {name: step.max_td_angle, bounds: [0.3, 0.9]}
  - {name: step.thrust_energy, bounds: [4, 120], scale: log}
  - {name: step.k_height, bounds: [50, 5000], scale: log}
  - {name: step.thrust_max, bounds: [20, 300], scale: log}
  - {name: step.thrust_rate, bounds: [1, 60], scale: log}
  - {name: step.td_preload, bounds: [0.0, 0.5]}
  - {name: swing.retract, bounds: [0.04, 0.20]}
  - {name: swing.retract_time, bounds: [0.01, 0.1]}
  - {name: swing.extend_time, bounds: [0.01, 0.2]}
  - {name: swing.swing_fraction, bounds: [0.3, 1.5]}
  - {name: swing.kp_hip, bounds: [100, 3000], scale: log}
  - {name: swing.kd_hip, bounds: [2, 80], scale: log}
  - {name: swing.kd_knee, bounds: [0, 10]}
  - {name: stance.k_pitch, bounds: [100, 5000], scale: log}
  - {name: stance.kd_pitch, bounds: [10, 250], scale: log}
  - {name: stance.k_roll, initial: 1500, bounds: [100, 5000], scale: log}
  - {name: stance.kd_roll, initial: 80, bounds: [10, 250], scale: log}
scenarios:
  - {name: cruise, speed_m_s: 3.6, duration_s: 14, warmup_s: 6}
aggregation: mean
objective:
  survival: 100
  speed_error: 50
  roll_pitch: 20
  lateral_drift: 1
  limit_cycle: 1
constraints:
  must_not_fall: true
  penalty: 100
  max_multiplier: 1
optimizer:
  algorithm: ES_ONE_PLUS_ONE
  max_evaluations: 300
  initial_step: 0.03
  seed: 1
