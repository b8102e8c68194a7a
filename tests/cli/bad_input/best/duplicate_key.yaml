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
    objective: 0.001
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
      swing:
        retract: 0.12
        retract_time: 0.059999999999999998
        extend_time: 0.040000000000000001
        extend_lead: 0.050000000000000003
        swing_fraction: 0.80000000000000004
        kp_hip: 400
        kd_hip: 15
        kp_abad: 300
        kd_abad: 12
        kp_knee: 0
        kd_knee: 0
      stance:
        w_wx: 10
        w_wy: 10
        w_wz: 1
        w_vx: 1
        w_vy: 1
        w_vz: 1
        k_roll: 900
        kd_roll: 60
        k_pitch: 900
        kd_pitch: 60
        k_yaw_rate: 20
        yaw_passive: true
        sigma_cut: 0.01
        ground_mass: 0
        pitch_centre: 1
        spline_min: 0.050000000000000003
        td_damping: 5
      hip:
        k_roll: 600
        kd_roll: 40
        k_pitch: 1500
        kd_pitch: 100
        k_yaw: 30
    terms:
      survival: 0
      speed_error: 0.60035536070207662
      speed_rms: 0.65245209319913489
      lateral_drift: 0.034835469450713114
      yaw: 0.0055993465976134811
      roll_pitch: 0.012075888302472026
      tof_height: 0.20000000000000001
      cost_of_transport: 0.10402621694488459
      friction_cone: 0
      friction_slip: 0.025429829006888525
      torque_saturation: 0
      limit_cycle: 0
problem_text: "# A tiny problem for the tests: two parameters, two short runs per evaluation, six evaluations (a few seconds).\nname: tiny\nmodel: ../../../../models/quadruped.urdf\ncontroller: osc-closed\nbase_params: ../../../../problems/params/hand.yaml\nparameters:\n  - name: stance.k_roll\n    bounds: [100, 5000]\n    scale: log\n  - name: step.k_vx\n    initial: 0.1\n    bounds: [0.0, 0.3]\nscenarios:\n  - name: walk\n    speed_m_s: 1.0\n    duration_s: 1.5\n    warmup_s: 0.5\n    perturb_seeds: [0, 1]\nobjective:\n  survival: 100\n  speed_error: 10\n  roll_pitch: 1\n  tof_height: 1\noptimizer:\n  algorithm: LN_SBPLX\n  max_evaluations: 2\n  initial_step: 0.2\n  seed: 3\n"
