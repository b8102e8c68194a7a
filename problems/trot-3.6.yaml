# The paper's 3.6 m/s trot with the closed-chain operational-space stance controller (Sec. 5, Fig. 9), tuned to be a
# stable limit cycle that is robust to what a user will try: four perturbed starts, then lateral and fore-aft
# pushes, a heavier and a lighter robot, lower friction, up- and down-hill slopes and rough ground, all scored in
# every evaluation, plus the cycle score (limit_cycle: the local max |lambda| of a converging trot, > 1 otherwise).
# Starts from the controller's defaults (params/hand.yaml), which fall when asked for 3.6 m/s. Searched by the
# tool's (1+1)-ES (optimizer.algorithm ES_ONE_PLUS_ONE, raced) over 25 values; the speed term weighs 100 so that a
# stable trot off the command does not win. The template of `gaittune problem init`. Why each choice:
# problems/README.md "The default search".
name: trot-3.6
model: ../models/quadruped.urdf
controller: osc-closed
base_params: params/hand.yaml  # the controller's defaults, which fall when asked for 3.6 m/s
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
scenarios:
  # Perturbed starts (survival is chaotic: one run is luck).
  - name: cruise
    speed_m_s: 3.6
    duration_s: 14
    warmup_s: 6
    perturb_seeds: [1, 2, 3, 4]
  # What a user will try (magnitudes and why: problems/README.md "Robust by default"). Each disturbance comes
  # after the 6 s warm-up, on the unperturbed start; they are scored like the cruise runs.
  - {name: push-left, speed_m_s: 3.6, duration_s: 12, warmup_s: 6,
     pushes: [{time_s: 8, duration_s: 0.1, force_n: [0, 150, 0]}]}
  - {name: push-right, speed_m_s: 3.6, duration_s: 12, warmup_s: 6,
     pushes: [{time_s: 8.13, duration_s: 0.1, force_n: [0, -150, 0]}]}
  - {name: push-back, speed_m_s: 3.6, duration_s: 12, warmup_s: 6,
     pushes: [{time_s: 8, duration_s: 0.1, force_n: [-150, 0, 0]}]}
  - {name: push-forward, speed_m_s: 3.6, duration_s: 12, warmup_s: 6,
     pushes: [{time_s: 8.13, duration_s: 0.1, force_n: [150, 0, 0]}]}
  - {name: payload, speed_m_s: 3.6, duration_s: 12, warmup_s: 6, mass_scale: 1.15}
  - {name: lighter, speed_m_s: 3.6, duration_s: 12, warmup_s: 6, mass_scale: 0.9}
  - {name: wet, speed_m_s: 3.6, duration_s: 12, warmup_s: 6, friction_scale: 0.7}
  - {name: uphill, speed_m_s: 3.6, duration_s: 12, warmup_s: 6, terrain: "slope:0.01"}
  - {name: downhill, speed_m_s: 3.6, duration_s: 12, warmup_s: 6, terrain: "slope:-0.01"}
  - {name: rough, speed_m_s: 3.6, duration_s: 12, warmup_s: 6, terrain: "noise:0.01:0.3:7"}
aggregation: mean
objective:
  survival: 100
  speed_error: 300  # within the 0.05 m/s the paper's 3.6 m/s trot is measured to
  roll_pitch: 20
  tof_height: 5
  lateral_drift: 1
  yaw: 1
  limit_cycle: 20
  torque_saturation: 10  # time at the actuators' limits (a trot shaped to them, not riding them)
  velocity_limit: 10
constraints:
  must_not_fall: true
  penalty: 100
  max_multiplier: 1
optimizer:
  algorithm: ES_ONE_PLUS_ONE
  max_evaluations: 300
  max_time_s: 0
  initial_step: 0.05
  seed: 1
