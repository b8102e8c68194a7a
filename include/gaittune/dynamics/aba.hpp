// Articulated-body algorithm, forward dynamics nudot = H^-1 (tau - C - G + J^T f_ext) (RBDA Table 7.1). O(N_B).
//
// Legend: IA articulated inertia, pA articulated bias force, U = IA Phi, D = 1/(Phi^T U), u = tau - Phi^T pA.
// The floating base (body 0) is solved with its 6x6 articulated inertia (RBDA Table 9.6).
#pragma once

#include <Eigen/Core>

#include "gaittune/dynamics/workspace.hpp"

namespace gaittune {

// tau: nv generalized forces (the base's six entries are a spatial force on the base, normally zero).
// ws.fext (body coordinates, force on the body) is applied when useExternal is true. Result in nudot.
void aba(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
         const Eigen::Ref<const Eigen::VectorXd>& nu, const Eigen::Ref<const Eigen::VectorXd>& tau,
         Eigen::Ref<Eigen::VectorXd> nudot, bool useExternal = false);

}  // namespace gaittune
