#include "gaittune/dynamics/aba.hpp"

#include <Eigen/Cholesky>

#include "gaittune/dynamics/kinematics.hpp"
#include "joint_subspace.hpp"

namespace gaittune {

void aba(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
         const Eigen::Ref<const Eigen::VectorXd>& nu, const Eigen::Ref<const Eigen::VectorXd>& tau,
         Eigen::Ref<Eigen::VectorXd> nudot, bool useExternal) {
  forwardKinematics(model, ws, q, nu);
  const int nb = model.numBodies();
  for (int i = 0; i < nb; ++i) {
    const Inertia& I = model.bodies[i].inertia;
    ws.IA[i] = I.matrix();
    ws.pA[i] = crossForce(ws.v[i], I * ws.v[i]);
    if (useExternal) ws.pA[i] -= ws.fext[i];
  }
  // inward pass: articulated inertias and bias forces
  for (int i = nb - 1; i > 0; --i) {
    const Body& b = model.bodies[i];
    ws.U[i] = detail::matPhi(b, ws.IA[i]);
    ws.D[i] = 1.0 / detail::phiDot(b, ws.U[i]);
    ws.u[i] = tau[b.vIndex] - detail::phiDot(b, ws.pA[i]);
    const Mat6 Ia = ws.IA[i] - ws.U[i] * (ws.D[i] * ws.U[i].transpose());
    const Vec6 pa = ws.pA[i] + Ia * ws.zeta[i] + ws.U[i] * (ws.D[i] * ws.u[i]);
    ws.IA[b.parent] += detail::congruence(ws.Xup[i], Ia, detail::fastAxis(b));
    ws.pA[b.parent] += ws.Xup[i].applyTranspose(pa);
  }
  // the floating base (RBDA Table 9.6), gravity-biased: a_0 = IA_0^-1 (tau_0 - pA_0)
  ws.a[0] = ws.IA[0].llt().solve(Vec6(tau.head<6>() - ws.pA[0]));
  Vec6 ag = Vec6::Zero();
  ag.tail<3>() = model.gravity;
  nudot.head<6>() = ws.a[0] + ws.X0[0].apply(ag);
  // outward pass: accelerations
  for (int i = 1; i < nb; ++i) {
    const Body& b = model.bodies[i];
    const Vec6 ap = ws.Xup[i].apply(ws.a[b.parent]) + ws.zeta[i];
    const double qdd = ws.D[i] * (ws.u[i] - ws.U[i].dot(ap));
    nudot[b.vIndex] = qdd;
    ws.a[i] = ap + detail::phi(b) * qdd;
  }
}

}  // namespace gaittune
