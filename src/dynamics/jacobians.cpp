#include "gaittune/dynamics/jacobians.hpp"

#include <array>
#include <cassert>

#include "joint_subspace.hpp"

namespace gaittune {

namespace {
constexpr int kMaxDepth = 256;

// Bodies from the root to `body`, root first; returns the count.
int pathToRoot(const Model& model, int body, std::array<int, kMaxDepth>& path) {
  int n = 0;
  for (int j = body; j >= 0; j = model.bodies[j].parent) path[n++] = j;
  for (int k = 0; k < n / 2; ++k) std::swap(path[k], path[n - 1 - k]);
  return n;
}

// Spatial acceleration of `body` (body coordinates) with nudot = 0 and no gravity: sum of propagated zetas.
Vec6 biasAcceleration(const Model& model, const DynamicsWorkspace& ws, int body) {
  std::array<int, kMaxDepth> path;
  const int n = pathToRoot(model, body, path);
  Vec6 a = Vec6::Zero();
  for (int k = 1; k < n; ++k) a = ws.Xup[path[k]].apply(a) + ws.zeta[path[k]];
  return a;
}
}  // namespace

void bodyPointJacobianWorld(const Model& model, const DynamicsWorkspace& ws, int body, const Vec3& p_b_B,
                            Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) {
  const Transform& Xb = ws.X0[body];
  const Vec3 p_W = Xb.r + Xb.E.transpose() * p_b_B;
  J.setZero();
  for (int j = body; j > 0; j = model.bodies[j].parent) {
    const Body& b = model.bodies[j];
    const Vec6 m_W = ws.X0[j].applyInverse(detail::phi(b));
    J.col(b.vIndex) = m_W.tail<3>() + m_W.head<3>().cross(p_W);
  }
  for (int k = 0; k < 6; ++k) {
    const Vec6 m_W = ws.X0[0].applyInverse(Vec6::Unit(k));
    J.col(k) = m_W.tail<3>() + m_W.head<3>().cross(p_W);
  }
}

void pointJacobianWorld(const Model& model, const DynamicsWorkspace& ws, int frame,
                        Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) {
  const Frame& fr = model.frames[frame];
  bodyPointJacobianWorld(model, ws, fr.body, fr.X_body.r, J);
}

Vec3 bodyPointBiasAccelerationWorld(const Model& model, const DynamicsWorkspace& ws, int body, const Vec3& p) {
  assert(ws.haveVelocity);
  const Vec6 a = biasAcceleration(model, ws, body);
  const Vec6& v = ws.v[body];
  const Vec3 w = v.head<3>();
  const Vec3 vp = v.tail<3>() + w.cross(p);
  const Vec3 acc = a.tail<3>() + a.head<3>().cross(p) + w.cross(vp);
  return ws.X0[body].E.transpose() * acc;
}

Vec3 pointBiasAccelerationWorld(const Model& model, const DynamicsWorkspace& ws, int frame) {
  const Frame& fr = model.frames[frame];
  return bodyPointBiasAccelerationWorld(model, ws, fr.body, fr.X_body.r);
}

Vec3 framePointOnBody(const Model& model, const DynamicsWorkspace& ws, int frame, const Vec3& offset_W) {
  const Frame& fr = model.frames[frame];
  return fr.X_body.r + ws.X0[fr.body].E * offset_W;
}

void bodyJacobian(const Model& model, const DynamicsWorkspace& ws, int body,
                  Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  J.setZero();
  for (int j = body; j > 0; j = model.bodies[j].parent) {
    const Transform Xbj = ws.X0[body] * ws.X0[j].inverse();
    J.col(model.bodies[j].vIndex) = Xbj.apply(detail::phi(model.bodies[j]));
  }
  const Transform Xb0 = ws.X0[body] * ws.X0[0].inverse();
  J.leftCols<6>() = Xb0.matrix();
}

Vec6 bodyTaskBiasAcceleration(const Model& model, const DynamicsWorkspace& ws, int body) {
  assert(ws.haveVelocity);
  Vec6 a = biasAcceleration(model, ws, body);
  const Vec6& v = ws.v[body];
  a.tail<3>() += v.head<3>().cross(v.tail<3>());
  return a;
}

}  // namespace gaittune
