#include "gaittune/control/stand_controller.hpp"

#include "gaittune/dynamics/jacobians.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/rnea.hpp"

namespace gaittune {

StandController::StandController(const Model& model, const RobotConfig& config, StandParams params)
    : model_(model), config_(config), params_(params) {
  const int nj = model.numJoints();
  pose_ = config.standPose.size() == nj ? config.standPose : Eigen::VectorXd::Zero(nj);
  isSpringKnee_.assign(nj, false);
  if (config.hasSpring())
    for (int b : config.knees) isSpringKnee_[b - 1] = true;
  // Static torques at the level stand pose.
  DynamicsWorkspace ws(model);
  RobotState x = RobotState::neutral(model);
  x.q.tail(nj) = pose_;
  Eigen::VectorXd G(model.nv);
  nonlinearEffects(model, ws, x.q, x.nu, G);
  tauFF_ = G.tail(nj);
  if (!config.feet.empty()) {
    forwardKinematics(model, ws, x.q);
    const Vec3 F(0, 0, model.totalMass() * model.gravity.norm() / config.feet.size());
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, model.nv);
    for (int f : config.feet) {
      pointJacobianWorld(model, ws, f, J);
      tauFF_ -= J.rightCols(nj).transpose() * F;
    }
  }
}

void StandController::reset(const RobotState&, double) {}

void StandController::compute(double, const RobotState& x, const ContactReadings&, Commands& out) {
  const int nj = model_.numJoints();
  for (int j = 0; j < nj; ++j)
    out.tau[j] = isSpringKnee_[j] ? 0.0 : tauFF_[j] + params_.kp * (pose_[j] - x.q[7 + j]) - params_.kd * x.nu[6 + j];
  // Series springs: the set-point that holds the pose with the static torque (flexion coordinates).
  for (int k = 0; k < config_.numKneeActuators(); ++k) {
    const int j = config_.knees[k] - 1;
    out.kneeDelta[k] = config_.kneeFlexion(k, pose_[j]) - config_.kneeRest[k] +
                       config_.kneeSign[k] * tauFF_[j] / config_.spring.stiffness;
  }
}

}  // namespace gaittune
