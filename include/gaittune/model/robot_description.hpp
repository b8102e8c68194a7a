// What a quadruped is beyond its kinematic tree, found from the geometry, not from names: its four legs (the path
// from each foot frame to the torso), each leg's corner (from where its ab/ad joint sits on the torso), the role
// of each joint (ab/ad: axis along the torso's x; hip swing and knee: axes along the torso's y) and the sign that
// maps the URDF's joint coordinate onto the project's conventions, the leg's kinematics, its reference point for
// foot placement and its reach. Works for rpy-rotated joint frames, axes along z, mirrored right legs, ab/ad-hip
// and knee offsets, and any naming convention.
//
// Legend (torso coordinates: x forward, y left, z up):
//   canonical angles   ab/ad  = sign_a q_a       > 0 swings the leg toward +y (a rotation about +x)
//                      hip    = sign_h q_h       > 0 swings the thigh backward (a rotation about +y)
//                      knee   = sign_k (q_k - straight_k) > 0 is flexion (the way the knee bends)
//   straight_k         the knee coordinate at which thigh and shank are in line (m, rad)
//   root               the point above which the foot stands with leg angles zero: the ab/ad joint origin moved
//                      along y by the foot's constant offset along the hip axis (an ab/ad-hip or knee offset)
//   reach              |hip joint -> knee| + |knee -> foot| in the plane normal to the hip axis (m)
//   pair               0: lf + rh, 1: rf + lh (the trot's diagonal pairs)
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gaittune/model/leg_kinematics.hpp"
#include "gaittune/model/model.hpp"

namespace gaittune {

enum class LegRole { Abad = 0, Hip = 1, Knee = 2 };

// What decided which way a knee bends: the stand pose, the user (robot init --knees), the joint limits (one side
// of straight has the room), or nothing (a symmetric range: the default side, a guess).
enum class KneeSideFrom { Pose, Given, Limits, Guess };

struct LegDescription {
  std::string corner;        // "lf", "rf", "lh", "rh"
  LegChain chain;            // bodies, foot frame, kinematics
  int joint[3] = {0, 0, 0};  // joint indices (0 .. nv - 7) of ab/ad, hip, knee
  double sign[3] = {1, 1, 1};
  double kneeStraight = 0;  // straight_k
  KneeSideFrom kneeSideFrom = KneeSideFrom::Guess;
  bool front = true, left = true;
  int pair = 0;
  Vec3 root = Vec3::Zero();
  double reach = 0;
  double thighLength = 0, shankLength = 0;  // in the hip plane (m)
  double flexion(double qKnee) const { return sign[2] * (qKnee - kneeStraight); }
  double kneeFromFlexion(double f) const { return kneeStraight + sign[2] * f; }
  // Flexion turns the shank about -y (the knee points backward), else about +y (forward).
  bool kneeBackward() const { return sign[2] * (chain.R0[0] * chain.R0[1] * chain.R0[2] * chain.axis[2]).y() < 0; }
};

// Frames that name a foot: the name, case-insensitively, ends in "foot" (lf_foot, LF_FOOT, FL_foot, front_left_foot);
// when one body carries several, the one farthest from its joint.
std::vector<int> findFootFrames(const Model& model);

struct LegDetectOptions {
  // Knee bending direction when the joint limits do not tell (symmetric range): +1 "knee points backward"
  // (flexion turns the shank forward), -1 forward; the stand pose, when given, decides first.
  double defaultKneeBackward = 1;
  // Per corner (lf, rf, lh, rh): +1 backward, -1 forward, 0 not given. Decides after the stand pose and before the
  // limits; InputError when the limits leave room on the other side only.
  std::array<int, 4> kneeBackward{};
  const Eigen::VectorXd* standPose = nullptr;  // joint positions (nv - 6), optional
  std::string sourceFile;                      // named in errors (the robot YAML or the URDF)
};

// Dimensional scaling against the robot the hand-set gains and springs were chosen for (the built-in quadruped,
// models/README.md): joint torques per radian scale with m g l, so gains and spring stiffness with
// torqueScale = (m l) / (kReferenceMass kReferenceReach); times with sqrt(l / g), speeds with sqrt(g l).
constexpr double kReferenceMass = 76.0;         // kg
constexpr double kReferenceReach = 0.64;        // m, thigh + shank
constexpr double kReferenceStandHeight = 0.60;  // m, torso frame above ground standing
constexpr double kReferenceStandReach = 0.9;    // stand leg length / reach (0.575 m of 0.64 m)
inline double torqueScale(double mass, double reach) { return (mass * reach) / (kReferenceMass * kReferenceReach); }

// Whether the knee's limits tell the way it bends: +1 flexion is toward larger coordinates, -1 smaller, 0 they do
// not (no limits, or room on both sides of straight: the smaller side has at least half the larger's).
int kneeSideFromLimits(double lower, double upper, double straight);

// The four legs in corner order lf, rf, lh, rh. InputError (naming the file, the foot or joint, and what was
// expected) when the tree is not a quadruped of three revolute joints per leg, corners repeat, or an axis fits no
// role.
std::array<LegDescription, 4> describeLegs(const Model& model, const std::vector<int>& feet,
                                           const LegDetectOptions& options = {});

// The leg's joint angles for a foot position relative to its root (torso coordinates), on the knee branch of
// `guess` (raw joint coordinates; a guess of nullptr uses the middle of the hip limits and a knee flexed 0.8 rad).
// clampKnee: as legInverse's (a stand-pose search leaves it off to see a knee past its limits).
LegInverseResult legInverseFromRoot(const LegDescription& leg, const Vec3& footFromRoot, const Vec3* guess = nullptr,
                                    bool clampKnee = true);

}  // namespace gaittune
