// The robot's state in the project convention (see model.hpp) and helpers to build and check it.
#pragma once

#include <Eigen/Core>

#include "gaittune/model/model.hpp"

namespace gaittune {

struct RobotState {
  Eigen::VectorXd q;   // nq
  Eigen::VectorXd nu;  // nv

  static RobotState neutral(const Model& model);  // base at origin, identity orientation, joints at 0
  Vec3 basePosition() const { return q.head<3>(); }
  Quat baseOrientation() const { return Quat(q[3], q[4], q[5], q[6]); }  // world <- base
  void setBaseOrientation(const Quat& qt) {
    q[3] = qt.w();
    q[4] = qt.x();
    q[5] = qt.y();
    q[6] = qt.z();
  }
  bool allFinite() const { return q.allFinite() && nu.allFinite(); }
};

}  // namespace gaittune

namespace gaittune {

// Advances q by nu over dt: base rotation by the exponential of the body angular velocity, base position
// by the world-frame velocity R v, joints linearly. Exact for the rotation, first order otherwise.
Eigen::VectorXd integrateConfiguration(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& nu, double dt);

}  // namespace gaittune
