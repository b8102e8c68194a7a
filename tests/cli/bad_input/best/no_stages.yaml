# Bad-input corpus (bad_input_corpus_test.cpp): a best.yaml of the tiny problem with one fault. gaittune tune result: the best parameters found, their metrics and provenance (src/tune/results.hpp).
schema: 1
problem: "tiny"
problem_file: "tiny.yaml"
problem_hash: "7a44af205f2d4a6b"
project_version: "0.1.0"
seed: 3
controller: "osc-closed"
algorithm: "LN_SBPLX"
created_utc: "2026-12-16T00:00:00Z"
problem_text: "# A tiny problem for the tests: two parameters, two short runs per evaluation, six evaluations (a few seconds).\nname: tiny\nmodel: ../../../../models/quadruped.urdf\ncontroller: osc-closed\nbase_params: ../../../../problems/params/hand.yaml\nparameters:\n  - name: stance.k_roll\n    bounds: [100, 5000]\n    scale: log\n  - name: step.k_vx\n    initial: 0.1\n    bounds: [0.0, 0.3]\nscenarios:\n  - name: walk\n    speed_m_s: 1.0\n    duration_s: 1.5\n    warmup_s: 0.5\n    perturb_seeds: [0, 1]\nobjective:\n  survival: 100\n  speed_error: 10\n  roll_pitch: 1\n  tof_height: 1\noptimizer:\n  algorithm: LN_SBPLX\n  max_evaluations: 2\n  initial_step: 0.2\n  seed: 3\n"
