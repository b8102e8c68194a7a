# The README's main job: tune the closed-chain operational-space trot at 2 m/s (a few minutes on 2 cores).
# The hand-set parameters (params/hand.yaml) already trot here; the search tightens speed and roll/pitch tracking
# while keeping every perturbed run on its feet and the trot a stable limit cycle (limit_cycle, max_multiplier).
name: trot-2
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/hand.yaml
parameters:
  - {name: gait.height_tof, bounds: [0.55, 0.70]}
  - {name: step.leg_length_td, bounds: [0.50, 0.62]}
  - {name: step.neutral_gain, bounds: [0.3, 1.6]}
  - {name: step.k_vx, bounds: [0.0, 0.3]}
  - {name: step.ki_vx, bounds: [0.0, 0.3]}
  - {name: step.thrust_energy, bounds: [4, 120], scale: log}
  - {name: step.k_height, bounds: [50, 5000], scale: log}
  - {name: stance.k_roll, bounds: [100, 5000], scale: log}
  - {name: stance.kd_roll, bounds: [10, 250], scale: log}
  - {name: stance.k_pitch, bounds: [100, 5000], scale: log}
  - {name: stance.kd_pitch, bounds: [10, 250], scale: log}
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
  algorithm: LN_SBPLX
  max_evaluations: 150
  max_time_s: 1200
  initial_step: 0.1
  seed: 1
