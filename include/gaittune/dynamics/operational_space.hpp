// Operational-space quantities of the torso (task body = body 0 of the model) and their contact inputs.
//
// Legend (paper Sec. 3):
//   Lambda   task-space inertia (Eq. 10; Lambda-tilde, Eq. 20, when feet are pinned)
//   JbarT    dynamically consistent pseudoinverse transposed, 6 x n (Eq. 11; J-tilde^T, Eq. 22, when pinned);
//            its first 6 columns are the identity and column 6+k maps joint k's torque to a task force
//   b        bias: open chain b_t = mu_t + rho_t - JbarT J_c^T F_c (Eq. 27); closed chain b~ = mu~ + rho~
// so that Lambda xdd_t + b = JbarT S^T tau + f_t (Eqs. 28, 48), with xdd_t = [omegadot; pdd] in task-body
// coordinates (Eq. 39).
#pragma once

#include <Eigen/Core>
#include <span>

#include "gaittune/model/model.hpp"

namespace gaittune {

struct OperationalSpace {
  Mat6 Lambda = Mat6::Zero();
  Eigen::Matrix<double, 6, Eigen::Dynamic> JbarT;
  Vec6 b = Vec6::Zero();
  explicit OperationalSpace(int nv = 6) : JbarT(6, nv) { JbarT.setZero(); }
};

// Contacts: point contacts on the bodies of named frames, at each frame's origin plus offsetsWorld[k] (world
// coordinates; empty: at the origins). A foot sphere of radius r whose frame is its centre touches the ground at
// -r n (n the ground normal toward the robot): the open chain's force acts there, and there the closed chain pins
// the foot at this instant (the material point the sphere rolls on, not the centre: a rolling sphere's centre
// moves). Forces are world-frame forces of the ground on the robot.
struct ContactSet {
  std::span<const int> frames;
  std::span<const Vec3> forcesWorld;        // open chain only; same length as frames (may be empty for closed chain)
  std::span<const Vec3> offsetsWorld = {};  // empty, or same length as frames: contact point minus frame origin (m)
  Vec3 offset(size_t k) const { return offsetsWorld.empty() ? Vec3::Zero() : offsetsWorld[k]; }
};

// Eq. 58: m_min / sqrt(eps_mach), m_min the lightest moving body (the base excluded).
double groundMassHeuristic(const Model& model);

}  // namespace gaittune
