# A wide problem for the scale-out measurement (docs/throughput.md): 64 runs per evaluation, 4 speeds x 4
# disturbances (none, a 150 N shove left, right, backwards at 4 s) x 4 perturbation seeds, 6 s each. On one core an
# evaluation is about a minute of simulation; under `mpirun -np K` the 64 runs spread over up to 64 ranks.
name: farm-64
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/hand.yaml
parameters:
  - {name: gait.height_tof, bounds: [0.55, 0.70]}
  - {name: step.neutral_gain, bounds: [0.3, 1.6]}
  - {name: step.k_vx, bounds: [0.0, 0.3]}
  - {name: step.thrust_energy, bounds: [4, 120], scale: log}
  - {name: stance.k_roll, bounds: [100, 5000], scale: log}
  - {name: stance.k_pitch, bounds: [100, 5000], scale: log}
scenarios:
  - name: v1.0-calm
    speed_m_s: 1.0
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
  - name: v1.0-push-left
    speed_m_s: 1.0
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [0, 150, 0]}
  - name: v1.0-push-right
    speed_m_s: 1.0
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [0, -150, 0]}
  - name: v1.0-push-back
    speed_m_s: 1.0
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [-150, 0, 0]}
  - name: v1.5-calm
    speed_m_s: 1.5
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
  - name: v1.5-push-left
    speed_m_s: 1.5
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [0, 150, 0]}
  - name: v1.5-push-right
    speed_m_s: 1.5
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [0, -150, 0]}
  - name: v1.5-push-back
    speed_m_s: 1.5
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [-150, 0, 0]}
  - name: v2.0-calm
    speed_m_s: 2.0
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
  - name: v2.0-push-left
    speed_m_s: 2.0
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [0, 150, 0]}
  - name: v2.0-push-right
    speed_m_s: 2.0
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [0, -150, 0]}
  - name: v2.0-push-back
    speed_m_s: 2.0
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [-150, 0, 0]}
  - name: v2.5-calm
    speed_m_s: 2.5
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
  - name: v2.5-push-left
    speed_m_s: 2.5
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [0, 150, 0]}
  - name: v2.5-push-right
    speed_m_s: 2.5
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [0, -150, 0]}
  - name: v2.5-push-back
    speed_m_s: 2.5
    duration_s: 6
    warmup_s: 2
    perturb_seeds: [1, 2, 3, 4]
    pushes:
      - {time_s: 4, duration_s: 0.1, force_n: [-150, 0, 0]}
aggregation: mean
objective:
  survival: 100
  speed_error: 20
  roll_pitch: 2
  tof_height: 5
  lateral_drift: 1
  yaw: 1
constraints:
  must_not_fall: true
  penalty: 100
optimizer:
  algorithm: LN_SBPLX
  max_evaluations: 40
  initial_step: 0.1
  seed: 1
