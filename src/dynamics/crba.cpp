#include "gaittune/dynamics/crba.hpp"

#include "gaittune/dynamics/kinematics.hpp"
#include "joint_subspace.hpp"

namespace gaittune {

void crba(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q, bool kinematicsDone) {
  if (!kinematicsDone) forwardKinematics(model, ws, q);
  const int nb = model.numBodies();
  for (int i = 0; i < nb; ++i) ws.Ic[i] = model.bodies[i].inertia;
  // inward pass: composite inertias
  for (int i = nb - 1; i > 0; --i)
    ws.Ic[model.bodies[i].parent] = ws.Ic[model.bodies[i].parent] + ws.Ic[i].transformedToParent(ws.Xup[i]);
  auto& H = ws.H;
  for (int i = nb - 1; i > 0; --i) {
    const Body& b = model.bodies[i];
    Vec6 F = ws.Ic[i] * detail::phi(b);
    const int vi = b.vIndex;
    H(vi, vi) = detail::phiDot(b, F);
    // walk to the root: H_ij = F^T Phi_j for each ancestor j (RBDA Table 6.2)
    int j = i;
    while (model.bodies[j].parent > 0) {
      F = ws.Xup[j].applyTranspose(F);
      j = model.bodies[j].parent;
      const int vj = model.bodies[j].vIndex;
      H(vj, vi) = H(vi, vj) = detail::phiDot(model.bodies[j], F);
    }
    F = ws.Xup[j].applyTranspose(F);  // into the base frame: the base's six columns
    H.block<6, 1>(0, vi) = F;
    H.block<1, 6>(vi, 0) = F.transpose();
  }
  H.topLeftCorner<6, 6>() = ws.Ic[0].matrix();
}

}  // namespace gaittune
