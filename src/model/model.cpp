#include "gaittune/model/model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "gaittune/common/error.hpp"
#include "gaittune/model/state.hpp"

namespace gaittune {

int Model::maxDepth() const {
  int d = 0;
  for (const auto& b : bodies) d = std::max(d, b.depth);
  return d;
}

double Model::totalMass() const {
  double m = 0;
  for (const auto& b : bodies) m += b.inertia.m;
  return m;
}

double Model::minBodyMass(bool excludeBase) const {
  double m = 1e300;
  for (int i = excludeBase ? 1 : 0; i < numBodies(); ++i) m = std::min(m, bodies[i].inertia.m);
  return m;
}

int Model::bodyIndex(const std::string& n) const {
  for (int i = 0; i < numBodies(); ++i)
    if (bodies[i].name == n) return i;
  throw InputError(sourceFile, "link '" + n + "'", "no such link in the model");
}

int Model::frameIndex(const std::string& n) const {
  for (int i = 0; i < static_cast<int>(frames.size()); ++i)
    if (frames[i].name == n) return i;
  throw InputError(sourceFile, "frame '" + n + "'", "no such frame (link) in the model");
}

int Model::jointBody(const std::string& n) const {
  for (int i = 1; i < numBodies(); ++i)
    if (bodies[i].jointName == n) return i;
  throw InputError(sourceFile, "joint '" + n + "'", "no such moving joint in the model");
}

std::vector<std::string> Model::dofNames() const {
  std::vector<std::string> names = {"base_wx", "base_wy", "base_wz", "base_vx", "base_vy", "base_vz"};
  for (int i = 1; i < numBodies(); ++i) names.push_back(bodies[i].jointName);
  return names;
}

void Model::finalize() {
  const int nb = numBodies();
  if (nb == 0) throw InputError(sourceFile, "robot", "the model has no bodies");
  if (bodies[0].parent != -1 || bodies[0].jointType != JointType::Floating)
    throw InputError(sourceFile, "root", "body 0 must be the floating base");
  int q = 7, v = 6;
  bodies[0].qIndex = 0;
  bodies[0].vIndex = 0;
  bodies[0].nv = 6;
  bodies[0].depth = 1;
  for (int i = 1; i < nb; ++i) {
    Body& b = bodies[i];
    if (b.parent < 0 || b.parent >= i)
      throw InputError(sourceFile, "link '" + b.name + "'", "parent must be numbered before its child");
    if (b.jointType == JointType::Floating)
      throw InputError(sourceFile, "joint '" + b.jointName + "'", "floating joints are only allowed at the root");
    if (std::abs(b.axis.norm() - 1.0) > 1e-9) {
      if (b.axis.norm() < 1e-12) throw InputError(sourceFile, "joint '" + b.jointName + "' axis", "a non-zero axis");
      b.axis.normalize();
    }
    b.coordinateAxis = -1;
    b.axisSign = 1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(std::abs(b.axis[k]) - 1.0) < 1e-15 && std::abs(b.axis.norm() - 1.0) < 1e-15) {
        b.coordinateAxis = k;
        b.axisSign = b.axis[k] > 0 ? 1.0 : -1.0;
      }
    b.treeRotationIdentity = b.Xtree.E == Mat3::Identity();
    b.qIndex = q;
    b.vIndex = v;
    b.nv = 1;
    b.depth = bodies[b.parent].depth + 1;
    ++q;
    ++v;
  }
  nq = q;
  nv = v;
  for (auto& b : bodies) b.subtreeSize = 1;
  for (int i = nb - 1; i > 0; --i) bodies[bodies[i].parent].subtreeSize += bodies[i].subtreeSize;
  // Preorder: each child's subtree must directly follow its parent's earlier children.
  for (int i = 1; i < nb; ++i) {
    const int p = bodies[i].parent;
    if (i >= p + bodies[p].subtreeSize)
      throw InputError(sourceFile, "link '" + bodies[i].name + "'", "bodies must be in depth-first preorder");
  }
  for (const auto& b : bodies) {
    const std::string where = "link '" + b.name + "' inertial";
    if (!(b.inertia.m > 0) || !std::isfinite(b.inertia.m))
      throw InputError(sourceFile, where,
                       "a moving body needs a positive mass (got " + std::to_string(b.inertia.m) + ")");
    const Mat3 Ic = b.inertia.inertiaAtCom();
    Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (Ic + Ic.transpose()));
    if (!Ic.allFinite() || es.eigenvalues().minCoeff() <= 0)
      throw InputError(sourceFile, where, "the rotational inertia must be positive definite");
  }
  for (const auto& f : frames)
    if (f.body < 0 || f.body >= nb) throw InputError(sourceFile, "frame '" + f.name + "'", "attached to no body");
}

RobotState RobotState::neutral(const Model& model) {
  RobotState s;
  s.q = Eigen::VectorXd::Zero(model.nq);
  s.q[3] = 1.0;
  s.nu = Eigen::VectorXd::Zero(model.nv);
  return s;
}

}  // namespace gaittune

namespace gaittune {

Eigen::VectorXd integrateConfiguration(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& nu, double dt) {
  Eigen::VectorXd out = q;
  const Quat qt = Quat(q[3], q[4], q[5], q[6]).normalized();
  out.head<3>() += qt.toRotationMatrix() * nu.segment<3>(3) * dt;
  const Vec3 w = nu.head<3>() * dt;
  const double angle = w.norm();
  const Quat dq = angle > 0 ? Quat(Eigen::AngleAxisd(angle, w / angle)) : Quat::Identity();
  const Quat qn = (qt * dq).normalized();
  out[3] = qn.w();
  out[4] = qn.x();
  out[5] = qn.y();
  out[6] = qn.z();
  out.tail(model.nq - 7) += nu.tail(model.nv - 6) * dt;
  return out;
}

}  // namespace gaittune
