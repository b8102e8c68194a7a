// Composite-rigid-body algorithm for the joint-space mass matrix H (RBDA Table 6.2). O(N_B d).
#pragma once

#include <Eigen/Core>

#include "gaittune/dynamics/workspace.hpp"

namespace gaittune {

// Fills ws.H (nv x nv, symmetric, both triangles). Needs forwardKinematics(q) first when kinematicsDone.
void crba(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
          bool kinematicsDone = false);

}  // namespace gaittune
