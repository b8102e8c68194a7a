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
stages:
  - speed_m_s: null
    objective: 6.2156294953232383
    score: 6.2156294953232383
    feasible: true
    call: 1
    calls: 2
    tuned:
      stance.k_roll: 900
      step.k_vx: 0.10000000000000001
    params:
      gait:
        accel: 1
        height_tof: 0.62
        stance_time: 0.29999999999999999
      phase:
        debounce: 0.0030000000000000001
        firm_slip_speed: 0.050000000000000003
        firm_time: 0.0050000000000000001
        firm_max_time: 0.059999999999999998
        min_stance: 0.040000000000000001
      step:
        neutral_gain: 1
        k_vx: 0.10000000000000001
        ki_vx: 0.050000000000000003
        i_vx_max: 0.40000000000000002
        k_vy: 0.080000000000000002
        k_yaw: 0.029999999999999999
        leg_length_td: 0.57499999999999996
        max_td_angle: 0.59999999999999998
        thrust_energy: 15
        k_height: 400
        thrust_max: 80
        thrust_rate: 8
        td_preload: 0.29999999999999999
        pitch_nominal: 0
      swing: {retract: 0.1