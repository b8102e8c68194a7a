# The shipped courses (courses/) from ten perturbed starts each, driven by a trot: `gaittune tune` with its one
# evaluation scores base_params on every run and writes each run's tracking figures (best.yaml, summary.md). Put
# another parameter file in base_params to measure it.
name: drive-courses
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/steer.yaml
parameters:
  - {name: step.k_vy, bounds: [0.0, 0.4]}  # (one evaluation: the base value)
scenarios:
  - {name: speed-steps, commands: courses/speed-steps.yaml, duration_s: 24, warmup_s: 2, perturb_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}
  - {name: turn-90, commands: courses/turn-90.yaml, duration_s: 16, warmup_s: 2, perturb_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}
  - {name: lateral-shift, commands: courses/lateral-shift.yaml, duration_s: 16, warmup_s: 2, perturb_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}
  - {name: figure-eight, commands: courses/figure-eight.yaml, duration_s: 25, warmup_s: 2, perturb_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}
  - {name: straight-3.6, commands: courses/straight-3.6.yaml, duration_s: 60, warmup_s: 2, perturb_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}
aggregation: mean
objective:
  survival: 100
  speed_error: 20
  lateral_drift: 10
  yaw: 10
constraints:
  must_not_fall: true
optimizer:
  algorithm: LN_SBPLX
  max_evaluations: 1
  seed: 1
