// Preallocated scratch memory for every dynamics algorithm: nothing is allocated once it is built.
//
// Legend (Featherstone RBDA / the paper):
//   Xup[i]   iX_p(i), parent to body i        X0[i]  iX_0, world to body i
//   v[i]     body spatial velocity            a[i]   body spatial acceleration (gravity-biased in ABA/RNEA)
//   zeta[i]  velocity-product acceleration v_i x Phi_i qd_i (Eq. 29; RBDA's c_i)
//   IA[i]    articulated-body inertia         pA[i]  articulated bias force (the paper's beta^A)
//   U, D, u  ABA's I^A Phi, (Phi^T I^A Phi)^-1, tau - Phi^T p^A
//   B[i]     6 x n torque-to-force coupling of body i's subtree (Eq. 32), only its subtree's columns used
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gaittune/model/model.hpp"

namespace gaittune {

struct DynamicsWorkspace {
  explicit DynamicsWorkspace(const Model& model);

  std::vector<Transform> Xup, X0;
  std::vector<Vec6> v, a, zeta, f, pA, U, fext;
  std::vector<Mat6> IA;
  std::vector<double> D, u;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> B;  // 6 x nv each
  std::vector<Inertia> Ic;                                  // composite rigid-body inertias (CRBA)
  Eigen::MatrixXd H;                                        // nv x nv
  Eigen::VectorXd tau, nudot, scratchN;                     // nv
  bool haveVelocity = false;
};

}  // namespace gaittune
