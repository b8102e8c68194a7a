# Robot description of quadruped_b.urdf, written by `gaittune robot init` from the URDF alone; edit freely.
# `gaittune robot check` on this file stands it for 5 s in simulation. Radians, metres, kilograms.
urdf: quadruped_b.urdf  # relative to this file
mass_kg: 30.000001  # from the URDF (for reading: the URDF is what is simulated)
leg_length_m: 0.5  # thigh + shank reach of the shortest leg (problem init scales by it)

# Feet in leg order lf, rf, lh, rh (found by a name ending in 'foot'; the legs from the geometry):
feet: [LF_FOOT, RF_FOOT, LH_FOOT, RH_FOOT]
foot_radius_m: 0.02
#   lf: ab/ad LF_HAA (+), hip LF_HFE (+), knee LF_KFE (-), reach 0.5 m, knee bends backward
#   rf: ab/ad RF_HAA (-), hip RF_HFE (+), knee RF_KFE (-), reach 0.5 m, knee bends backward
#   lh: ab/ad LH_HAA (+), hip LH_HFE (+), knee LH_KFE (+), reach 0.5 m, knee bends forward
#   rh: ab/ad RH_HAA (-), hip RH_HFE (+), knee RH_KFE (+), reach 0.5 m, knee bends forward
#   (+)/(-): the joint turns with/against the project's convention (ab/ad +x, hip +y, knee flexion)

# Torso frame above flat ground standing in stand_pose (each foot under its leg).
stand_height: 0.42
stand_pose:
  LF_HAA: 0
  LF_HFE: 0.643501109
  LF_KFE: -1.287002218
  RF_HAA: 0
  RF_HFE: 0.643501109
  RF_KFE: -1.287002218
  LH_HAA: 0
  LH_HFE: -0.643501109
  LH_KFE: 1.287002218
  RH_HAA: 0
  RH_HFE: -0.643501109
  RH_KFE: 1.287002218

# [lo, hi] each joint covers in a trot (test states, verify): the stand pose +- a trot's excursion,
# inside the joint limits.
trot_ranges:
  LF_HAA: [-0.15, 0.15]
  LF_HFE: [-0.1065, 1.594]
  LF_KFE: [-2.187, -1.087]
  RF_HAA: [-0.15, 0.15]
  RF_HFE: [-0.1065, 1.594]
  RF_KFE: [-2.187, -1.087]
  LH_HAA: [-0.15, 0.15]
  LH_HFE: [-1.594, 0.1065]
  LH_KFE: [1.087, 2.187]
  RH_HAA: [-0.15, 0.15]
  RH_HFE: [-1.594, 0.1065]
  RH_KFE: [1.087, 2.187]

# Joint PD of the standing controller (robot check, simulate --controller stand): the built-in robot's 300 and
# 10 scaled like the spring.
stand_gains:
  kp_nm_per_rad: 92.52
  kd_nms_per_rad: 2.726

# Knees: rigid, driven by their motors; the controller emulates the leg spring below.
knee_actuation: direct
# The built-in robot's spring scaled by (m l) / (76 kg * 0.64 m) (stiffness), with damping ~ m l sqrt(g l) and
# the set-point actuator rate ~ sqrt(g / l). rest_angle_rad is knee FLEXION (> 0 bends the knee the way it
# bends, on every leg); one number or a map knee joint -> flexion.
knee_spring:
  joints: [LF_KFE, RF_KFE, LH_KFE, RH_KFE]
  stiffness_nm_per_rad: 86.35
  damping_nms_per_rad: 1.635
  rest_angle_rad: 1.29  # the stand pose's flexion
  delta_rate_max_rad_per_s: 11.31
  delta_min_rad: -0.6
  delta_max_rad: 0.8
