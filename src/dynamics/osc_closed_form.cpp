#include "gaittune/dynamics/osc_closed_form.hpp"

#include <Eigen/LU>

#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/jacobians.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/rnea.hpp"

namespace gaittune {

ClosedFormWorkspace::ClosedFormWorkspace(const Model& model, int maxContacts)
    : dyn(model), llt(model.nv), lltC(3 * maxContacts) {
  const int n = model.nv, m = 3 * maxContacts;
  Jc = Eigen::MatrixXd::Zero(m, n);
  HinvJcT = Eigen::MatrixXd::Zero(n, m);
  LambdaCInv = Eigen::MatrixXd::Zero(m, m);
  LcJtYT = Eigen::MatrixXd::Zero(m, 6);
  HinvJtT = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(n, 6);
  Jt = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n);
  JtY = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, m);
  P = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n);
  CG = Eigen::VectorXd::Zero(n);
  JcdotNu = Eigen::VectorXd::Zero(m);
  rhs = Eigen::VectorXd::Zero(std::max(n, m));
}

namespace {

// H (CRBA), C + G (RNEA), the Cholesky factor of H, the task Jacobian and Jdot_t nu.
Vec6 jointSpaceTerms(const Model& model, ClosedFormWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& nu, int taskBody) {
  nonlinearEffects(model, ws.dyn, q, nu, ws.CG);  // also leaves kinematics with velocities in ws.dyn
  crba(model, ws.dyn, q, true);
  ws.llt.compute(ws.dyn.H);
  bodyJacobian(model, ws.dyn, taskBody, ws.Jt);
  // H^-1 J_t^T by two triangular solves
  ws.HinvJtT = ws.Jt.transpose();
  ws.llt.solveInPlace(ws.HinvJtT);
  return bodyTaskBiasAcceleration(model, ws.dyn, taskBody);
}

// J_c and Jdot_c nu of each contact point (frame origin + offset, a material point of the frame's body now).
void contactTerms(const Model& model, ClosedFormWorkspace& ws, const ContactSet& contacts) {
  const int m = 3 * static_cast<int>(contacts.frames.size());
  for (size_t k = 0; k < contacts.frames.size(); ++k) {
    const int body = model.frames[contacts.frames[k]].body;
    const Vec3 c = framePointOnBody(model, ws.dyn, contacts.frames[k], contacts.offset(k));
    bodyPointJacobianWorld(model, ws.dyn, body, c, ws.Jc.middleRows<3>(3 * k));
    ws.JcdotNu.segment<3>(3 * k) = bodyPointBiasAccelerationWorld(model, ws.dyn, body, c);
  }
  if (m == 0) return;  // no contacts: nothing to solve (Eigen's solve of an empty block reads a null pointer)
  auto Y = ws.HinvJcT.leftCols(m);
  Y = ws.Jc.topRows(m).transpose();
  ws.llt.solveInPlace(Y);
}

}  // namespace

void oscOpenClosedForm(const Model& model, ClosedFormWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out,
                       int taskBody) {
  const Vec6 JtdotNu = jointSpaceTerms(model, ws, q, nu, taskBody);
  // Eq. 10: Lambda = (J_t H^-1 J_t^T)^-1, via a 6x6 Cholesky
  const Mat6 LambdaInv = ws.Jt * ws.HinvJtT;
  Eigen::LLT<Mat6> lltL(LambdaInv);
  out.Lambda = lltL.solve(Mat6::Identity());
  // Eq. 11: JbarT = Lambda J_t H^-1
  out.JbarT.noalias() = out.Lambda * ws.HinvJtT.transpose();
  // Eqs. 12, 13, 27: b = JbarT (C + G) - Lambda Jdot_t nu - JbarT J_c^T F_c
  ws.rhs.head(model.nv) = ws.CG;
  for (size_t k = 0; k < contacts.frames.size(); ++k) {
    const int body = model.frames[contacts.frames[k]].body;
    const Vec3 c = framePointOnBody(model, ws.dyn, contacts.frames[k], contacts.offset(k));
    bodyPointJacobianWorld(model, ws.dyn, body, c, ws.Jc.middleRows<3>(3 * k));
    ws.rhs.head(model.nv).noalias() -= ws.Jc.middleRows<3>(3 * k).transpose() * contacts.forcesWorld[k];
  }
  out.b.noalias() = out.JbarT * ws.rhs.head(model.nv);
  out.b.noalias() -= out.Lambda * JtdotNu;
}

void oscClosedClosedForm(const Model& model, ClosedFormWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out,
                         int taskBody) {
  const int m = 3 * static_cast<int>(contacts.frames.size());
  const Vec6 JtdotNu = jointSpaceTerms(model, ws, q, nu, taskBody);
  contactTerms(model, ws, contacts);
  auto Y = ws.HinvJcT.leftCols(m);  // H^-1 J_c^T
  // Lambda_c^-1 = J_c H^-1 J_c^T, factored once
  auto LcInv = ws.LambdaCInv.topLeftCorner(m, m);
  LcInv.noalias() = ws.Jc.topRows(m) * Y;
  ws.lltC.compute(LcInv);
  // J_t H^-1 N_c^T = J_t H^-1 - (J_t Y) Lambda_c (Y^T)   (6 x n)
  auto JtY = ws.JtY.leftCols(m);
  JtY.noalias() = ws.Jt * Y;
  auto LcJtYT = ws.LcJtYT.topRows(m);  // Lambda_c (J_t Y)^T, m x 6
  LcJtYT = JtY.transpose();
  ws.lltC.solveInPlace(LcJtYT);
  auto& P = ws.P;
  P = ws.HinvJtT.transpose();
  P.noalias() -= LcJtYT.transpose() * Y.transpose();
  // Eq. 20: Lambda~ = (J_t H^-1 N_c^T J_t^T)^-1
  const Mat6 LambdaInv = P * ws.Jt.transpose();
  Eigen::LLT<Mat6> lltL(0.5 * (LambdaInv + LambdaInv.transpose()));
  out.Lambda = lltL.solve(Mat6::Identity());
  // Eq. 22: J~^T = Lambda~ J_t H^-1 N_c^T
  out.JbarT.noalias() = out.Lambda * P;
  // Eqs. 25-26: b~ = J~^T (C + G) + Lambda~ J_t H^-1 J_c^T Lambda_c Jdot_c nu - Lambda~ Jdot_t nu
  const Vec6 contactBias = LcJtYT.transpose() * ws.JcdotNu.head(m);
  out.b.noalias() = out.JbarT * ws.CG;
  out.b.noalias() += out.Lambda * (contactBias - JtdotNu);
}

void oscClosedClosedForm(const Model& model, ClosedFormWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& nu, std::span<const int> contactFrames,
                         OperationalSpace& out, int taskBody) {
  oscClosedClosedForm(model, ws, q, nu, ContactSet{contactFrames, {}, {}}, out, taskBody);
}

// The paper's direct method as the equations are written: explicit inverses and dynamic-size temporaries.
void oscOpenDirect(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out) {
  const int n = model.nv;
  Eigen::VectorXd CG(n);
  nonlinearEffects(model, ws, q, nu, CG);
  crba(model, ws, q, true);
  const Eigen::MatrixXd Hinv = ws.H.inverse();
  Eigen::MatrixXd Jt = Eigen::MatrixXd::Zero(6, n);
  Jt.leftCols(6).setIdentity();
  Eigen::VectorXd JtdotNu = Eigen::VectorXd::Zero(6);
  // Blocks of compile-time size 3: copied into a run-time-sized block, a 3-vector makes GCC 12 with AVX warn
  // (-Warray-bounds) about Eigen's 4-wide packet loop, which never runs for 3 elements (docs/dynamics.md).
  JtdotNu.tail<3>() = ws.v[0].head<3>().cross(ws.v[0].tail<3>());
  const Eigen::MatrixXd Lambda = (Jt * Hinv * Jt.transpose()).inverse();
  const Eigen::MatrixXd JbarT = Lambda * Jt * Hinv;
  Eigen::MatrixXd Jc(3 * contacts.frames.size(), n);
  Eigen::VectorXd Fc(3 * contacts.frames.size());
  for (size_t k = 0; k < contacts.frames.size(); ++k) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n);
    const Vec3 c = framePointOnBody(model, ws, contacts.frames[k], contacts.offset(k));
    bodyPointJacobianWorld(model, ws, model.frames[contacts.frames[k]].body, c, J);
    Jc.middleRows(3 * k, 3) = J;
    Fc.segment<3>(3 * k) = contacts.forcesWorld[k];
  }
  const Eigen::VectorXd mu = JbarT * CG - Lambda * JtdotNu;  // mu_t + rho_t (Eqs. 12-13)
  out.Lambda = Lambda;
  out.JbarT = JbarT;
  out.b = mu - JbarT * Jc.transpose() * Fc;
}

void oscClosedDirect(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out) {
  const std::span<const int> contactFrames = contacts.frames;
  const int n = model.nv, m = 3 * static_cast<int>(contactFrames.size());
  Eigen::VectorXd CG(n);
  nonlinearEffects(model, ws, q, nu, CG);
  crba(model, ws, q, true);
  const Eigen::MatrixXd Hinv = ws.H.inverse();
  Eigen::MatrixXd Jt = Eigen::MatrixXd::Zero(6, n);
  Jt.leftCols(6).setIdentity();
  Eigen::VectorXd JtdotNu = Eigen::VectorXd::Zero(6);
  JtdotNu.tail<3>() = ws.v[0].head<3>().cross(ws.v[0].tail<3>());
  Eigen::MatrixXd Jc(m, n);
  Eigen::VectorXd JcdotNu(m);
  for (int k = 0; k < static_cast<int>(contactFrames.size()); ++k) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n);
    const int body = model.frames[contactFrames[k]].body;
    const Vec3 c = framePointOnBody(model, ws, contactFrames[k], contacts.offset(k));
    bodyPointJacobianWorld(model, ws, body, c, J);
    Jc.middleRows(3 * k, 3) = J;
    JcdotNu.segment<3>(3 * k) = bodyPointBiasAccelerationWorld(model, ws, body, c);
  }
  const Eigen::MatrixXd LambdaC = (Jc * Hinv * Jc.transpose()).inverse();
  const Eigen::MatrixXd JbarCT = LambdaC * Jc * Hinv;                                     // Eq. 11 for contacts
  const Eigen::MatrixXd NcT = Eigen::MatrixXd::Identity(n, n) - Jc.transpose() * JbarCT;  // N_c^T
  const Eigen::MatrixXd Lambda = (Jt * Hinv * NcT * Jt.transpose()).inverse();            // Eq. 20
  const Eigen::MatrixXd JtildeT = Lambda * Jt * Hinv * NcT;                               // Eq. 22
  const Eigen::VectorXd mu = JtildeT * CG + Lambda * Jt * Hinv * Jc.transpose() * LambdaC * JcdotNu -
                             Lambda * JtdotNu;  // Eqs. 25-26 (CG holds C + G)
  out.Lambda = Lambda;
  out.JbarT = JtildeT;
  out.b = mu;
}

void oscClosedDirect(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& nu, std::span<const int> contactFrames,
                     OperationalSpace& out) {
  oscClosedDirect(model, ws, q, nu, ContactSet{contactFrames, {}, {}}, out);
}

}  // namespace gaittune
