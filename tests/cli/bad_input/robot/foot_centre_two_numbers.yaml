# Bad-input corpus (bad_input_corpus_test.cpp): models/quadruped.yaml with one fault
# Poses and operating ranges of models/quadruped.urdf (reasoning in models/README.md). Radians, metres.
# Other sections (knee_spring: ...) are added by the simulation; keep this file plain YAML.

urdf: ../../../../models/quadruped.urdf  # the URDF this file describes (relative to this file)

# Contact frames (sphere centres) and the foot sphere radius, for the simulation and the controller.
feet: [lf_foot, rf_foot, lh_foot, rh_foot]
foot_radius_m: 0.025
foot_centres_m:
  lh_foot: [0, 0.01]

# Torso frame origin (= the four hip joints) above flat ground when standing in stand_pose, unloaded.
stand_height: 0.60

# Standing: each foot sphere (r = 0.025 m) directly below its hip, sphere bottom on the ground, so
# hip-to-foot-centre 0.575 m = 2 * 0.32 m * cos(knee / 2), hip = knee / 2 keeps the foot under the hip.
stand_pose:
  lf_abad: 0.0
  lf_hip: 0.454598
  lf_knee: 0.909197
  rf_abad: 0.0
  rf_hip: 0.454598
  rf_knee: 0.909197
  lh_abad: 0.0
  lh_hip: 0.454598
  lh_knee: 0.909197
  rh_abad: 0.0
  rh_hip: 0.454598
  rh_knee: 0.909197

# [lo, hi] each joint covers during a trot up to 3.6 m/s, stance and swing, with a margin (README.md).
# For sampling test states (the paper's Sec. 6.1 used "the limits of the joint angles attained during a trot").
trot_ranges:
  lf_abad: [-0.15, 0.15]
  lf_hip: [-0.3, 1.4]
  lf_knee: [0.7, 1.8]
  rf_abad: [-0.15, 0.15]
  rf_hip: [-0.3, 1.4]
  rf_knee: [0.7, 1.8]
  lh_abad: [-0.15, 0.15]
  lh_hip: [-0.3, 1.4]
  lh_knee: [0.7, 1.8]
  rh_abad: [-0.15, 0.15]
  rh_hip: [-0.3, 1.4]
  rh_knee: [0.7, 1.8]

# Knee series spring (simulation, models/README.md "Knee spring"): knee torque = k (f0 + delta - f) - c fdot in knee
# flexion f (here the knee's own coordinate: its axis is -y and it bends that way),
# delta set by the knee actuator at |d delta / dt| <= delta_rate_max within [delta_min, delta_max].
knee_actuation: spring
knee_spring:
  joints: [lf_knee, rf_knee, lh_knee, rh_knee]  # Commands::kneeDelta order
  stiffness_nm_per_rad: 280
  damping_nms_per_rad: 6
  rest_angle_rad: 0.90
  delta_rate_max_rad_per_s: 10
  delta_min_rad: -0.6
  delta_max_rad: 0.8
