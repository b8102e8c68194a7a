// Standing: joint-space PD to the stand pose plus the static torques that carry the weight, the simplest
// client of the control interface.
//   tau_ff = G_joints(q*) - sum_k J_k^T(q*) F_k,  F_k = (0, 0, m g / N_feet)   (feet sharing the weight equally)
//   tau    = tau_ff + Kp (q* - q) - Kd qdot      on every joint but a spring-loaded knee
//   delta  = theta* - theta0 + tau_ff,knee / k   a spring knee is held through its spring, its own torque 0
// Computed once at reset for the level stand pose: standing then starts loaded, without a sag transient.
#pragma once

#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune {

struct StandParams {
  double kp = 300;  // N*m/rad
  double kd = 10;   // N*m*s/rad (bounded by the time step: kd/I_link*dt well below 1)
};

class StandController final : public Controller {
 public:
  StandController(const Model& model, const RobotConfig& config, StandParams params = {});
  std::string name() const override { return "stand"; }
  void reset(const RobotState& initial, double time) override;
  void compute(double time, const RobotState& state, const ContactReadings& contacts, Commands& out) override;
  const Eigen::VectorXd& feedforward() const { return tauFF_; }

 private:
  const Model& model_;
  const RobotConfig& config_;
  StandParams params_;
  Eigen::VectorXd pose_, tauFF_;
  std::vector<bool> isSpringKnee_;
};

}  // namespace gaittune
