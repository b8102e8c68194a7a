// Preallocated scratch memory for every dynamics algorithm: nothing is allocated once it is built.
//
// Legend (Featherstone RBDA / the paper):
//   Xup[i]   iX_p(i), parent to body i        X0[i]  iX_0, world to body i
//   v[i]     body spatial velocity            a[i]   body spatial acceleration (gravity-biased in ABA/RNEA)
//   zeta[i]  velocity-product acceleration v_i x Phi_i qd_i (Eq. 29; RBDA's c_i)
//   IA[i]    articulated-body inertia         pA[i]  articulated bias force (the paper's beta^A)
//   U, D, u  ABA's I^A Phi, (Phi^T I^A Phi)^-1, tau - Phi^T p^A
//   B[i]     6 x n torque-to-force coupling of body i's subtree (Eq. 32), only its subtree's columns used
// Tables 1-2 (osc_recursive.hpp) work in the task body's coordinates (frame 1, the torso), so that a child's
// articulated inertia joins its parent's without a 6 x 6 congruence:
//   R_W1          rotation of frame 1 in the world (world <- 1)
//   R1[i], p1[i]  rotation 1R_i and origin of body i in frame 1     S1[i]  motion subspace of joint i in frame 1
//   v1[i]         spatial velocity of body i in frame 1              c1[i]  v1[i] x S1[i] qd_i (zeta in frame 1)
//   o1[i]         the point of frame 1 that IA, pA, B of body i are taken about in those tables: frame 1's origin,
//                 or (Table 2, pinned[i]) the pinned contact point of the subtree of the base that holds body i;
//                 Sp, cp, vp: S1, c1, v1 about that point (pinned bodies only)
//   and IA, pA, B in frame 1's axes while those tables run.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gaittune/model/model.hpp"

namespace gaittune {

struct DynamicsWorkspace {
  explicit DynamicsWorkspace(const Model& model);

  std::vector<Transform> Xup, X0;
  std::vector<Vec6> v, a, zeta, f, pA, U, fext;
  Mat3 R_W1 = Mat3::Identity();
  std::vector<Mat3> R1;
  std::vector<Vec3> p1;
  std::vector<Vec6> S1, v1, c1;
  std::vector<Vec3> o1;
  std::vector<Vec6> Sp, cp, vp;
  std::vector<char> pinned;
  std::vector<Mat6> IA;
  std::vector<double> D, u;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> B;  // 6 x nv each
  std::vector<Inertia> Ic;                                  // composite rigid-body inertias (CRBA)
  Eigen::MatrixXd H;                                        // nv x nv
  Eigen::VectorXd tau, nudot, scratchN;                     // nv
  bool haveVelocity = false;
};

}  // namespace gaittune
