# The command envelope of the built-in robot: a gain schedule over v_x 0.5 ... 4.75 m/s (Palmer & Orin's simulated
# top speed), v_y +-0.5 m/s and omega_z +-1 rad/s, one tuning stage per grid point (63), each a stable cycle of its
# own command (a steady turn or sideways trot in the heading frame: limit_cycle, max_multiplier) that survives
# perturbed starts and lateral pushes. Starts from the steering trot (params/steer.yaml); the trot-3.6 parameters
# plus the lateral and yaw gains, 55 evaluations per point and three times that on the straight ones, the chain
# the others start from (about 40 minutes on 2 cores). best.yaml is the grid
# schedule the controller interpolates (docs/control.md); docs/results.md#envelope has its table.
name: envelope
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/steer.yaml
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
  - {name: step.k_vy, bounds: [0.0, 0.4]}
  - {name: step.k_yaw, bounds: [0.0, 0.2]}
  - {name: stance.k_yaw_rate, bounds: [1, 100], scale: log}
envelope: {vx_m_s: [0.5, 1, 2, 3, 3.6, 4.2, 4.75], vy_m_s: [-0.5, 0, 0.5], wz_rad_s: [-1, 0, 1], straight_budget: 3}
scenarios:
  - {name: cruise, duration_s: 12, warmup_s: 6, perturb_seeds: [1, 2, 3]}
  - {name: push-left, duration_s: 12, warmup_s: 6, pushes: [{time_s: 8, duration_s: 0.1, force_n: [0, 150, 0]}]}
  - {name: push-right, duration_s: 12, warmup_s: 6, pushes: [{time_s: 8.13, duration_s: 0.1, force_n: [0, -150, 0]}]}
aggregation: mean
objective:
  survival: 100
  speed_error: 300
  roll_pitch: 20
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
  max_evaluations: 55
  max_time_s: 0
  initial_step: 0.05
  seed: 1
