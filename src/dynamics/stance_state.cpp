#include "gaittune/dynamics/stance_state.hpp"

#include <Eigen/Dense>

#include "gaittune/dynamics/jacobians.hpp"
#include "gaittune/dynamics/kinematics.hpp"

namespace gaittune {

namespace {
std::vector<int> legColumns(const Model& model, int frame) {
  std::vector<int> cols;
  for (int b = model.frames[frame].body; b > 0; b = model.bodies[b].parent) cols.push_back(model.bodies[b].vIndex);
  return cols;
}
}  // namespace

void pinContacts(const Model& model, DynamicsWorkspace& ws, RobotState& state, std::span<const int> contactFrames) {
  forwardKinematics(model, ws, state.q);
  const int m = 3 * static_cast<int>(contactFrames.size());
  Eigen::MatrixXd Jc(m, model.nv);
  for (size_t k = 0; k < contactFrames.size(); ++k) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, model.nv);
    pointJacobianWorld(model, ws, contactFrames[k], J);
    Jc.middleRows(3 * k, 3) = J;
  }
  std::vector<int> cols;
  for (const int f : contactFrames)
    for (const int c : legColumns(model, f))
      if (std::find(cols.begin(), cols.end(), c) == cols.end()) cols.push_back(c);
  Eigen::MatrixXd A(m, cols.size());
  for (size_t k = 0; k < cols.size(); ++k) {
    A.col(k) = Jc.col(cols[k]);
    state.nu[cols[k]] = 0;
  }
  const Eigen::VectorXd rates = A.completeOrthogonalDecomposition().solve(-Jc * state.nu);
  for (size_t k = 0; k < cols.size(); ++k) state.nu[cols[k]] = rates[k];
}

double maxContactSpeed(const Model& model, DynamicsWorkspace& ws, const RobotState& state,
                       std::span<const int> contactFrames) {
  forwardKinematics(model, ws, state.q, state.nu);
  double worst = 0;
  for (const int f : contactFrames) worst = std::max(worst, frameVelocityWorld(model, ws, f).norm());
  return worst;
}

double stanceLegConditioning(const Model& model, DynamicsWorkspace& ws, const RobotState& state,
                             std::span<const int> contactFrames) {
  forwardKinematics(model, ws, state.q);
  double worst = 1e300;
  for (const int f : contactFrames) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, model.nv);
    pointJacobianWorld(model, ws, f, J);
    const auto cols = legColumns(model, f);
    Eigen::MatrixXd leg(3, cols.size());
    for (size_t k = 0; k < cols.size(); ++k) leg.col(k) = J.col(cols[k]);
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(leg).singularValues();
    worst = std::min(worst, sv(sv.size() - 1) / sv(0));
  }
  return worst;
}

RobotState sampleTrotStance(const Model& model, DynamicsWorkspace& ws, std::span<const int> contactFrames,
                            const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, std::mt19937& rng,
                            double maxTilt, double maxSpeed) {
  std::uniform_real_distribution<double> u(0, 1), s(-1, 1);
  RobotState st = RobotState::neutral(model);
  const Quat qt = Eigen::AngleAxisd(s(rng) * 3.14159, Vec3::UnitZ()) *
                  Eigen::AngleAxisd(maxTilt * s(rng), Vec3::UnitY()) *
                  Eigen::AngleAxisd(maxTilt * s(rng), Vec3::UnitX());
  st.setBaseOrientation(qt);
  st.q.head<3>() = Vec3(s(rng), s(rng), 0.55);
  for (int j = 0; j < model.numJoints(); ++j) st.q[7 + j] = lower[j] + (upper[j] - lower[j]) * u(rng);
  st.nu.head<3>() = Vec3(0.5 * s(rng), 0.5 * s(rng), 0.3 * s(rng));
  st.nu.segment<3>(3) = Vec3(maxSpeed * u(rng), 0.3 * s(rng), 0.5 * s(rng));
  for (int j = 0; j < model.numJoints(); ++j) st.nu[6 + j] = 5.0 * s(rng);
  pinContacts(model, ws, st, contactFrames);
  return st;
}

}  // namespace gaittune
