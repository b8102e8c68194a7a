# A gain schedule: the osc-closed trot tuned at 1, 2 and 3 m/s, each speed warm-started from the previous speed's
# best and each a stable limit cycle (limit_cycle, max_multiplier); `gaittune export outputs/schedule/best.yaml
# --format csv` writes one row per speed.
name: schedule
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/hand.yaml
speeds: [1.0, 2.0, 3.0]
parameters:
  - {name: step.neutral_gain, bounds: [0.3, 1.6]}
  - {name: step.k_vx, bounds: [0.0, 0.3]}
  - {name: step.ki_vx, bounds: [0.0, 0.3]}
  - {name: step.thrust_energy, bounds: [4, 120], scale: log}
  - {name: step.k_height, bounds: [50, 5000], scale: log}
  - {name: gait.stance_time, bounds: [0.10, 0.40]}
  - {name: stance.k_roll, bounds: [100, 5000], scale: log}
  - {name: stance.k_pitch, bounds: [100, 5000], scale: log}
scenarios:
  - name: cruise
    duration_s: 10
    warmup_s: 4
    perturb_seeds: [1, 2]
objective:
  survival: 100
  speed_error: 20
  roll_pitch: 2
  tof_height: 5
  limit_cycle: 20
constraints:
  must_not_fall: true
  penalty: 100
  max_multiplier: 1
optimizer:
  algorithm: LN_SBPLX
  max_evaluations: 80
  initial_step: 0.1
  seed: 1
