#include "gaittune/dynamics/rnea.hpp"

#include "gaittune/dynamics/kinematics.hpp"
#include "joint_subspace.hpp"

namespace gaittune {

void rnea(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
          const Eigen::Ref<const Eigen::VectorXd>& nu, const Eigen::Ref<const Eigen::VectorXd>& nudot,
          Eigen::Ref<Eigen::VectorXd> tau, bool useExternal) {
  forwardKinematics(model, ws, q, nu);
  const int nb = model.numBodies();
  // Gravity enters as an upward acceleration of the world (RBDA Sec. 5.3).
  Vec6 a0 = Vec6::Zero();
  a0.tail<3>() = -model.gravity;
  // outward pass: accelerations and body forces
  ws.a[0] = ws.X0[0].apply(a0) + nudot.head<6>();
  for (int i = 0; i < nb; ++i) {
    const Body& b = model.bodies[i];
    if (i > 0) ws.a[i] = ws.Xup[i].apply(ws.a[b.parent]) + detail::phi(b) * nudot[b.vIndex] + ws.zeta[i];
    const Inertia& I = b.inertia;
    ws.f[i] = I * ws.a[i] + crossForce(ws.v[i], I * ws.v[i]);
    if (useExternal) ws.f[i] -= ws.fext[i];
  }
  // inward pass: joint forces
  for (int i = nb - 1; i > 0; --i) {
    const Body& b = model.bodies[i];
    tau[b.vIndex] = detail::phiDot(b, ws.f[i]);
    ws.f[b.parent] += ws.Xup[i].applyTranspose(ws.f[i]);
  }
  tau.head<6>() = ws.f[0];
}

void nonlinearEffects(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& nu, Eigen::Ref<Eigen::VectorXd> CG) {
  ws.nudot.setZero();
  rnea(model, ws, q, nu, ws.nudot, CG, false);
}

}  // namespace gaittune
