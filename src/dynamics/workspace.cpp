#include "gaittune/dynamics/workspace.hpp"

namespace gaittune {

DynamicsWorkspace::DynamicsWorkspace(const Model& model) {
  const int nb = model.numBodies();
  const int nv = model.nv;
  Xup.assign(nb, Transform{});
  X0.assign(nb, Transform{});
  v.assign(nb, Vec6::Zero());
  a.assign(nb, Vec6::Zero());
  zeta.assign(nb, Vec6::Zero());
  f.assign(nb, Vec6::Zero());
  pA.assign(nb, Vec6::Zero());
  U.assign(nb, Vec6::Zero());
  fext.assign(nb, Vec6::Zero());
  R1.assign(nb, Mat3::Identity());
  p1.assign(nb, Vec3::Zero());
  S1.assign(nb, Vec6::Zero());
  v1.assign(nb, Vec6::Zero());
  c1.assign(nb, Vec6::Zero());
  o1.assign(nb, Vec3::Zero());
  Sp.assign(nb, Vec6::Zero());
  cp.assign(nb, Vec6::Zero());
  vp.assign(nb, Vec6::Zero());
  pinned.assign(nb, 0);
  IA.assign(nb, Mat6::Zero());
  Ic.assign(nb, Inertia{});
  D.assign(nb, 0.0);
  u.assign(nb, 0.0);
  B.assign(nb, Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, nv));
  H = Eigen::MatrixXd::Zero(nv, nv);
  tau = Eigen::VectorXd::Zero(nv);
  nudot = Eigen::VectorXd::Zero(nv);
  scratchN = Eigen::VectorXd::Zero(nv);
}

}  // namespace gaittune
