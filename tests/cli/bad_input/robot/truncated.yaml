# Bad-input corpus (bad_input_corpus_test.cpp): models/quadruped.yaml with one fault
# Poses and operating ranges of models/quadruped.urdf (reasoning in models/README.md). Radians, metres.
# Other sections (knee_spring: ...) are added by the simulation; keep this file plain YAML.

urdf: ../../../../models/quadruped.urdf  # the URDF this file describes (relative to this file)

# Contact frames (sphere centres) and the foot sphere radius, for the simulation and the controller.
feet: [lf_foot, rf_foot, lh_foot, rh_foot]
foot_radius_m: 0.025

# Torso frame origin (= the four hip joints) above flat ground when standing in stand_pose, unloaded.
stand_height: 0.60

# Standing: each foot sphere (r = 0.025 m) directly below its hip, sphere bottom on the ground, so
# hip-to-foot-centre 0.575 m = 2 * 0.32 m * cos(knee / 2), hip = knee / 2 keeps the foot under the hip.
stand_pose:
  lf_abad: [0.