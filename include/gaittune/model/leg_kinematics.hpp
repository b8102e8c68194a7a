// Forward and inverse kinematics of one 3-joint leg (ab/ad, hip, knee) relative to its ab/ad joint, from the
// model's own transforms and axes: whatever rpy-rotated frames, joint axes (x, y, z, signs) and offsets the URDF
// uses. O(1) per call, allocation-free (fixed-size Eigen only).
//
// Legend (all vectors in torso coordinates, origin at the leg's ab/ad joint unless said otherwise):
//   q = (q_a, q_h, q_k)   the three joint coordinates as the URDF defines them (raw, not sign-corrected)
//   p(q)                  foot frame origin (the contact sphere's centre)
//   J(q) = dp/dq          3 x 3; column i = axis_i(q) x (p - o_i(q)), o_i the joint origins
//   closed form           used when the geometry is the in-line leg: hip swing axis through the ab/ad joint,
//                         at q = 0 the ab/ad axis along +-x, hip and knee axes along +-y, thigh and shank along -z
//                         (then the foot stays in the hip-knee plane: law of cosines, as on the built-in robot)
//   otherwise             damped Newton steps on J from a guess on the wanted knee branch
#pragma once

#include "gaittune/model/model.hpp"

namespace gaittune {

struct LegChain {
  int body[3] = {-1, -1, -1};  // ab/ad, hip, knee bodies (body indices), each the parent of the next
  int foot = -1;               // frame index of the foot (a frame of the knee body)
  // Constant parts of the chain: joint i's origin in its parent's frame and the parent <- joint rotation at q = 0,
  // the joint axes in their own frames, the foot in the knee body's frame.
  Vec3 origin[3];
  Mat3 R0[3];
  Vec3 axis[3];
  Vec3 footInKnee = Vec3::Zero();
  Vec3 abadOrigin = Vec3::Zero();  // in torso coordinates (the leg's reference point)
  double lower[3] = {-1e300, -1e300, -1e300}, upper[3] = {1e300, 1e300, 1e300};  // position limits
  // The in-line closed form (see the legend): sign of each joint against (+x, +y, -y) and the two lengths.
  bool inLine = false;
  double inLineSign[3] = {1, 1, 1};
  double thigh = 0, shank = 0;
};

// Reads the chain of the foot frame's body and its two ancestors; InputError naming the model's file when the foot
// is not behind three revolute joints below the floating base.
LegChain legChain(const Model& model, int footFrame);

// p(q) and J(q).
Vec3 legFootPosition(const LegChain& leg, const Vec3& q);
void legFootJacobian(const LegChain& leg, const Vec3& q, Vec3& p, Mat3& J);

struct LegInverseResult {
  Vec3 q = Vec3::Zero();
  double error = 0;  // m: |p(q) - target| before clamping (in-line form: how far the target is out of reach)
  int iterations = 0;
  bool converged = false;  // error <= tolerance
};

// q with p(q) = target, closed form for an in-line leg (on the guess's knee branch), else Newton from guess (which
// picks the knee branch), up to
// maxIterations steps; a target out of reach ends at the nearest point Newton finds. The knee (and on the in-line
// form all three) is clamped to its limits when clampKnee is set (the controller's servos never ask for more).
// knownLength > 0: |target| as the caller holds it (the in-line form then uses that number, so a caller that
// commands a leg length gets exactly the built-in robot's historical results).
LegInverseResult legInverse(const LegChain& leg, const Vec3& target, const Vec3& guess, bool clampKnee = true,
                            int maxIterations = 12, double tolerance = 1e-12, double knownLength = 0);

}  // namespace gaittune
