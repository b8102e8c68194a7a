# Feet and stand pose of models/quadruped_b.urdf (reasoning in models/README.md, "The second quadruped").
# Radians, metres. Hand-written; no knee_spring: the knees are rigid direct drives.

# Contact frames (foot sphere centres) and the foot sphere radius.
feet: [LF_FOOT, RF_FOOT, LH_FOOT, RH_FOOT]
foot_radius_m: 0.02

# TRUNK frame origin (= the HAA and HFE joints) above flat ground when standing in stand_pose, unloaded.
stand_height: 0.42

# Each foot sphere centre 0.40 m straight below its HFE joint: 0.40 = 2 * 0.25 m * cos(a) with a = acos(0.8),
# thigh at a, knee at -2a on the front legs (knees backwards) and the mirror on the hind legs (knees forwards);
# all HFE and KFE axes are the TRUNK's +y (after the joint frames' rotations), so the signs differ front/hind.
stand_pose:
  LF_HAA: 0.0
  LF_HFE: 0.643501
  LF_KFE: -1.287002
  RF_HAA: 0.0
  RF_HFE: 0.643501
  RF_KFE: -1.287002
  LH_HAA: 0.0
  LH_HFE: -0.643501
  LH_KFE: 1.287002
  RH_HAA: 0.0
  RH_HFE: -0.643501
  RH_KFE: 1.287002
