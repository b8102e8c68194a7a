# The README's main job: tune the closed-chain operational-space trot at 2 m/s (a few minutes on 2 cores).
# It starts from the default tuned 3.6 m/s trot (params/trot-3.6.yaml), which trots at 2 m/s but whose strides do
# not settle there, with the same 25 parameters and search as trot-3.6.yaml; the search keeps every perturbed run on
# its feet and makes the trot a stable limit cycle at 2 m/s (limit_cycle, max_multiplier).
name: trot-2
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/trot-3.6.yaml  # the default tuned trot, re-tuned here for 2 m/s
parameters:
  - {name: gait.accel, bounds: [0.3, 3.0], scale: log}
  - {name: gait.height_tof, bounds: [0.55, 0.70]}
  - {name: gait.stance_time, bounds: [0.10, 0.40]}
  - {name: step.neutral_gain, bounds: [0.3, 1.6]}
  - {name: step.k_vx, bounds: [0.0, 0.3]}
  - {name: step.ki_vx, bounds: [0.02, 0.3]}
  - {name: step.leg_length_td, bounds: [0.50, 0.62]}
  - {name: step.max_td_angle, bounds: [0.3, 0.9]}
  - {name: step.td_length_split, bounds: [-0.01, 0.01]}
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
  - {name: stance.k_roll, bounds: [100, 5000], scale: log}
  - {name: stance.kd_roll, bounds: [10, 250], scale: log}
scenarios:
  - name: cruise
    speed_m_s: 2.0
    duration_s: 10
    warmup_s: 4
    perturb_seeds: [1, 2, 3, 4]
aggregation: mean
objective:
  survival: 100
  speed_error: 20
  roll_pitch: 2
  tof_height: 5
  lateral_drift: 1
  yaw: 1
  limit_cycle: 20
constraints:
  must_not_fall: true
  penalty: 100
  max_multiplier: 1
optimizer:
  algorithm: ES_ONE_PLUS_ONE
  max_evaluations: 300
  max_time_s: 0
  initial_step: 0.05
  seed: 1
