# Bad-input corpus (bad_input_corpus_test.cpp): problems/tiny.yaml with one fault: an envelope axis whose values do not rise.
name: tiny
model: ../../../../models/quadruped.urdf
controller: osc-closed
base_params: ../../../../problems/params/hand.yaml
parameters:
  - name: stance.k_roll
    bounds: [100, 5000]
    scale: log
  - name: step.k_vx
    initial: 0.1
    bounds: [0.0, 0.3]
envelope: {vx_m_s: [1.0, 1.5], vy_m_s: [0.2, 0]}
scenarios:
  - name: walk
    duration_s: 1.5
    warmup_s: 0.5
    perturb_seeds: [0, 1]
objective:
  survival: 100
  speed_error: 10
  roll_pitch: 1
  tof_height: 1
optimizer:
  algorithm: LN_SBPLX
  max_evaluations: 6
  initial_step: 0.2
  seed: 3
