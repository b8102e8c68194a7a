# The 3.6 m/s osc-closed trot tuned for a stable limit cycle (issue 6, docs/cycle.md): trot-3.6's objective plus
# limit_cycle (the cycle score: the local max |lambda| of a converging trot, > 1 otherwise), from
# params/trot-3.6-cycle-start.yaml (trot-3.6's best with event times inside the step and extension at TOF).
# Each evaluation averages four runs from perturbed initial states (survival is chaotic: one run is luck).
name: trot-3.6-cycle
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/trot-3.6-cycle-start.yaml
parameters:
  - {name: gait.accel, bounds: [0.3, 3.0], scale: log}
  - {name: gait.height_tof, bounds: [0.55, 0.70]}
  - {name: gait.stance_time, bounds: [0.10, 0.40]}
  - {name: step.neutral_gain, bounds: [0.3, 1.6]}
  - {name: step.k_vx, bounds: [0.0, 0.3]}
  - {name: step.ki_vx, bounds: [0.0, 0.3]}
  - {name: step.leg_length_td, bounds: [0.50, 0.62]}
  - {name: step.max_td_angle, bounds: [0.3, 0.9]}
  - {name: step.thrust_energy, bounds: [4, 120], scale: log}
  - {name: step.k_height, bounds: [50, 5000], scale: log}
  - {name: step.thrust_max, bounds: [20, 300], scale: log}
  - {name: step.thrust_rate, bounds: [1, 60], scale: log}
  - {name: swing.retract, bounds: [0.04, 0.20]}
  - {name: swing.extend_time, bounds: [0.01, 0.1]}
  - {name: step.td_preload, bounds: [0.0, 0.3]}
  - {name: stance.kd_roll, bounds: [10, 250], scale: log}
  - {name: swing.swing_fraction, bounds: [0.3, 1.5]}
  - {name: swing.kp_hip, bounds: [100, 3000], scale: log}
  - {name: swing.kd_hip, bounds: [2, 80], scale: log}
  - {name: stance.k_pitch, bounds: [100, 5000], scale: log}
  - {name: stance.kd_pitch, bounds: [10, 250], scale: log}
  - {name: stance.k_roll, bounds: [100, 5000], scale: log}
scenarios:
  - name: cruise
    speed_m_s: 3.6
    duration_s: 14
    warmup_s: 6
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
optimizer:
  algorithm: LN_SBPLX
  max_evaluations: 400
  max_time_s: 1800
  initial_step: 0.1
  seed: 1
