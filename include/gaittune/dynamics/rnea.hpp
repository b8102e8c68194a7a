// Recursive Newton-Euler inverse dynamics (RBDA Table 5.1): tau = H nudot + C + G - sum J^T f_ext. O(N_B).
#pragma once

#include <Eigen/Core>

#include "gaittune/dynamics/workspace.hpp"

namespace gaittune {

// tau (nv) for the given acceleration. ws.fext (body coordinates, force on the body) is applied when
// useExternal is true. Results in tau; the base's entry is the spatial force the virtual joint must supply.
void rnea(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
          const Eigen::Ref<const Eigen::VectorXd>& nu, const Eigen::Ref<const Eigen::VectorXd>& nudot,
          Eigen::Ref<Eigen::VectorXd> tau, bool useExternal = false);

// C + G (velocity products and gravity): rnea with nudot = 0.
void nonlinearEffects(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& nu, Eigen::Ref<Eigen::VectorXd> CG);

}  // namespace gaittune
