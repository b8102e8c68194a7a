#include "gaittune/dynamics/kinematics.hpp"

#include <cmath>

namespace gaittune {

Transform jointTransform(const Body& body, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const double qi = q[body.qIndex];
  Transform XJ;
  if (body.jointType == JointType::Revolute) {
    // Child frame rotated by +qi about the axis: iR_joint = R(axis, qi)^T.
    if (body.coordinateAxis >= 0) {
      // about +-e_k: only the plane of the other two axes turns (no general Rodrigues formula needed)
      const int k = body.coordinateAxis, i = (k + 1) % 3, j = (k + 2) % 3;
      const double c = std::cos(qi), s = body.axisSign * std::sin(qi);
      XJ.E(i, i) = c;
      XJ.E(i, j) = s;
      XJ.E(j, i) = -s;
      XJ.E(j, j) = c;
    } else {
      XJ.E = axisRotation(body.axis, qi).transpose();
    }
  } else {
    XJ.r = body.axis * qi;
  }
  return XJ;
}

Transform baseTransform(const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Quat qt(q[3], q[4], q[5], q[6]);
  return Transform::fromPose(qt.normalized().toRotationMatrix(), q.head<3>());
}

namespace {
Vec6 jointMotion(const Body& b, double qd) {
  Vec6 s = Vec6::Zero();
  if (b.jointType == JointType::Revolute)
    s.head<3>() = b.axis * qd;
  else
    s.tail<3>() = b.axis * qd;
  return s;
}
}  // namespace

void forwardKinematics(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) {
  ws.Xup[0] = baseTransform(q);
  ws.X0[0] = ws.Xup[0];
  for (int i = 1; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    if (b.treeRotationIdentity && b.jointType == JointType::Revolute) {
      ws.Xup[i].E = jointTransform(b, q).E;  // XJ * Xtree with a pure-translation Xtree
      ws.Xup[i].r = b.Xtree.r;
    } else {
      ws.Xup[i] = jointTransform(b, q) * b.Xtree;
    }
    ws.X0[i] = ws.Xup[i] * ws.X0[b.parent];
  }
  ws.haveVelocity = false;
}

void forwardKinematics(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& nu) {
  forwardKinematics(model, ws, q);
  ws.v[0] = nu.head<6>();
  ws.zeta[0].setZero();
  for (int i = 1; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    const Vec6 vJ = jointMotion(b, nu[b.vIndex]);
    ws.v[i] = ws.Xup[i].apply(ws.v[b.parent]) + vJ;
    ws.zeta[i] = crossMotion(ws.v[i], vJ);
  }
  ws.haveVelocity = true;
}

Vec3 framePositionWorld(const Model& model, const DynamicsWorkspace& ws, int frame) {
  const Frame& fr = model.frames[frame];
  const Transform& X = ws.X0[fr.body];
  return X.r + X.E.transpose() * fr.X_body.r;
}

Mat3 frameRotationWorld(const Model& model, const DynamicsWorkspace& ws, int frame) {
  const Frame& fr = model.frames[frame];
  return (fr.X_body * ws.X0[fr.body]).rotation();
}

Vec3 frameVelocityWorld(const Model& model, const DynamicsWorkspace& ws, int frame) {
  const Frame& fr = model.frames[frame];
  const Vec6& v = ws.v[fr.body];
  const Vec3 vp = v.tail<3>() + v.head<3>().cross(fr.X_body.r);
  return ws.X0[fr.body].E.transpose() * vp;
}

double kineticEnergy(const Model& model, const DynamicsWorkspace& ws) {
  double T = 0;
  for (int i = 0; i < model.numBodies(); ++i) T += 0.5 * ws.v[i].dot(model.bodies[i].inertia * ws.v[i]);
  return T;
}

Vec3 centerOfMassWorld(const Model& model, const DynamicsWorkspace& ws) {
  Vec3 c = Vec3::Zero();
  double m = 0;
  for (int i = 0; i < model.numBodies(); ++i) {
    const Inertia& I = model.bodies[i].inertia;
    const Transform& X = ws.X0[i];
    c += I.m * (X.r + X.E.transpose() * I.com());
    m += I.m;
  }
  return c / m;
}

double potentialEnergy(const Model& model, const DynamicsWorkspace& ws) {
  return -model.totalMass() * model.gravity.dot(centerOfMassWorld(model, ws));
}

}  // namespace gaittune
