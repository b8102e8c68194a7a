#include "gaittune/dynamics/osc_recursive.hpp"

#include <cmath>
#include <limits>

#include "gaittune/dynamics/jacobians.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "joint_subspace.hpp"

namespace gaittune {

double groundMassHeuristic(const Model& model) {
  return model.minBodyMass(true) / std::sqrt(std::numeric_limits<double>::epsilon());
}

namespace {

// Outward pass of Table 1: v_i, zeta_i, I_i^A = I_i, beta_i^A = v_i x* I_i v_i.
void initialise(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& nu) {
  forwardKinematics(model, ws, q, nu);
  for (int i = 0; i < model.numBodies(); ++i) {
    const Inertia& I = model.bodies[i].inertia;
    ws.IA[i] = I.matrix();
    ws.pA[i] = crossForce(ws.v[i], I * ws.v[i]);
  }
}

// Inward pass of Table 1 (Eqs. 33-37 and the updates after Eq. 37).
void inwardPass(const Model& model, DynamicsWorkspace& ws) {
  for (int i = model.numBodies() - 1; i > 0; --i) {
    const Body& b = model.bodies[i];
    const int p = b.parent;
    const Transform& X = ws.Xup[i];
    const Vec6 U = detail::matPhi(b, ws.IA[i]);   // I_i^A Phi_i
    const double D = 1.0 / detail::phiDot(b, U);  // D_i
    // L_i^T y = y - U D Phi^T y (Eq. 37 with K_i = Phi D Phi^T)
    const Vec6 y = ws.pA[i] + ws.IA[i] * ws.zeta[i];
    const Vec6 Lty = y - U * (D * detail::phiDot(b, y));
    ws.IA[p] +=
        detail::congruence(X, ws.IA[i] - U * (D * U.transpose()), detail::fastAxis(b));  // L^T I^A is I^A - U D U^T
    ws.pA[p] += X.applyTranspose(Lty);
    // B_{p(i)k} := X^T L^T B_ik for k in c*(i): the subtree's columns after i's own.
    const int c0 = b.vIndex + 1;
    const int nc = (model.bodies[i].subtreeSize - 1);  // 1-DoF joints below the base: one column per body
    if (nc > 0) {
      auto Bi = ws.B[i].middleCols(c0, nc);
      auto Bp = ws.B[p].middleCols(c0, nc);
      for (int c = 0; c < nc; ++c) {
        const Vec6 col = Bi.col(c);
        Bp.col(c) = X.applyTranspose(col - U * (D * detail::phiDot(b, col)));
      }
    }
    // B_{p(i)i} := -X^T I^A Phi D
    ws.B[p].col(b.vIndex) = X.applyTranspose(Vec6(-D * U));
  }
}

void outputs(const Model& model, DynamicsWorkspace& ws, OperationalSpace& out) {
  out.Lambda = ws.IA[0];
  out.JbarT.leftCols<6>().setIdentity();
  out.JbarT.rightCols(model.nv - 6) = ws.B[0].rightCols(model.nv - 6);
  // Eq. 41: b_t = beta_1^A - I_1^A (1X_0 0a_g + [0; w x v])
  Vec6 corr = Vec6::Zero();
  corr.tail<3>() = ws.X0[0].E * model.gravity + ws.v[0].head<3>().cross(ws.v[0].tail<3>());
  out.b = ws.pA[0] - ws.IA[0] * corr;
}

}  // namespace

void oscOpenRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out) {
  initialise(model, ws, q, nu);
  // beta_i = v x* I v - f_i^e with f_i^e = +^{c_i}X_i^T f^e_{c_i} (sign corrected, see header)
  for (size_t k = 0; k < contacts.frames.size(); ++k) {
    const int f = contacts.frames[k];
    const int body = model.frames[f].body;
    const Vec3 c = framePointOnBody(model, ws, f, contacts.offset(k));  // the contact point, body coordinates
    const Vec3 f_b = ws.X0[body].E * contacts.forcesWorld[k];
    Vec6 fe;
    fe.head<3>() = c.cross(f_b);
    fe.tail<3>() = f_b;
    ws.pA[body] -= fe;
  }
  inwardPass(model, ws);
  outputs(model, ws, out);
}

void oscClosedRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, double groundMass,
                        OperationalSpace& out) {
  initialise(model, ws, q, nu);
  // Table 2 (Eqs. 46-47): with I_c = M 1 and the spherical contact joint, ^cX_i^T L_c^T I_c ^cX_i is exactly a
  // point mass M at the contact point; forming it directly avoids the spurious M*eps rotational inertia that
  // 1 - I_c K_c leaves in floating point.
  for (size_t k = 0; k < contacts.frames.size(); ++k) {
    const int f = contacts.frames[k];
    const int body = model.frames[f].body;
    const Vec3 c = framePointOnBody(model, ws, f, contacts.offset(k));  // the pinned point, body coordinates
    ws.IA[body] += pointMassInertia(groundMass, c);
    const Vec3 Mg = groundMass * (ws.X0[body].E * model.gravity);
    ws.pA[body].head<3>() += c.cross(Mg);
    ws.pA[body].tail<3>() += Mg;
  }
  inwardPass(model, ws);
  outputs(model, ws, out);
}

void oscClosedRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& nu, std::span<const int> contactFrames,
                        double groundMass, OperationalSpace& out) {
  oscClosedRecursive(model, ws, q, nu, ContactSet{contactFrames, {}, {}}, groundMass, out);
}

}  // namespace gaittune
