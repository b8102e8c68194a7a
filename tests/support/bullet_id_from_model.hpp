// Builds Bullet's MultiBodyTree (an independent inverse-dynamics / mass-matrix implementation) from our Model,
// and maps states between the two (see bullet_inverse_dynamics.hpp for Bullet's conventions).
//
// The floating base is given zero Euler angles and gravity is rotated into the base's coordinates instead
// (g_B = R_WB^T g): the dynamics are invariant under a rotation of the world, H and tau in body coordinates do
// not depend on the base orientation, and this keeps Bullet's Euler-angle root parametrisation (and its
// world/body frame handling of the root's linear velocity) out of the comparison.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "gaittune/model/model.hpp"
#include "support/bullet_inverse_dynamics.hpp"

namespace gaittune::testing {

namespace bid = btInverseDynamicsBullet3;

inline bid::vec3 toId(const Vec3& v) { return bid::vec3(btVector3(v.x(), v.y(), v.z())); }
inline bid::mat33 toId(const Mat3& m) {
  return bid::mat33(btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)));
}

// One Bullet body per model body, same numbering; Bullet's DoF order then equals our nu order.
inline std::unique_ptr<bid::MultiBodyTree> multiBodyTreeFromModel(const Model& model) {
  auto tree = std::make_unique<bid::MultiBodyTree>();
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    const Inertia& I = b.inertia;
    bid::JointType type = bid::FLOATING;
    Vec3 r = Vec3::Zero();
    Mat3 E = Mat3::Identity();
    if (i > 0) {
      type = b.jointType == JointType::Revolute ? bid::REVOLUTE : bid::PRISMATIC;
      r = b.Xtree.r;  // joint origin in parent coordinates
      E = b.Xtree.E;  // body_T_parent_ref = iR_p
    }
    const int rc =
        tree->addBody(i, b.parent, type, toId(r), toId(E), toId(b.axis), I.m, toId(I.com()), toId(I.Ibar), 0, nullptr);
    if (rc != 0) return nullptr;
  }
  if (tree->finalize() != 0) return nullptr;
  return tree;
}

inline bid::vecx toIdVec(const Eigen::VectorXd& v) {
  bid::vecx out(static_cast<int>(v.size()));
  for (int i = 0; i < v.size(); ++i) out(i) = v[i];
  return out;
}

// Bullet's generalized coordinates for our q: base angles 0 (see above), position 0, joints as ours.
inline bid::vecx idPositions(const Model& model, const Eigen::VectorXd& q) {
  bid::vecx out(model.nv);
  for (int i = 0; i < 6; ++i) out(i) = 0;
  for (int j = 0; j < model.numJoints(); ++j) out(6 + j) = q[7 + j];
  return out;
}

// Bullet's dot_u for our nudot: the root's linear entry is the classical acceleration of the base origin,
// ours the spatial one: a_classical = vdot + omega x v (both in base coordinates).
inline Eigen::VectorXd idAccelerations(const Eigen::VectorXd& nu, const Eigen::VectorXd& nudot) {
  Eigen::VectorXd out = nudot;
  out.segment<3>(3) += nu.head<3>().cross(nu.segment<3>(3));
  return out;
}

inline Eigen::MatrixXd fromId(const bid::matxx& m) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) out(i, j) = m(i, j);
  return out;
}
inline Eigen::VectorXd fromId(const bid::vecx& v) {
  Eigen::VectorXd out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = v(i);
  return out;
}

}  // namespace gaittune::testing
