// A quadruped's stand pose from its geometry and limits (robot init), and what a pose leaves of the limits (robot
// init and robot check): each joint's margin from its position limits and its standing torque against its effort
// limit, and whether the limits look like placeholders.
//
// Legend:
//   h          torso frame above flat ground, the torso level, each foot sphere's centre r above the ground
//              straight under its leg's root (robot_description.hpp)
//   f_k        knee flexion of leg k (rad, 0 straight)
//   f*_k       the flexion aimed at: the middle of the knee's flexion range within [0.1, 2.7] rad (straight knee,
//              shank on the thigh), clamped to [1.2, 1.5] rad, where makers stand their robots; a knee there has
//              room to extend for thrust and to fold for swing. Bent further, the stand leg is so much shorter than
//              the scaled touchdown length that a swing leg extends into the ground before it lifts (models/README.md)
//   margin_j   min(q_j - lower_j, upper_j - q_j) (rad)
//   tau_j      static torque holding the robot level, its weight shared by the four feet:
//              tau = g(q) - sum_k J_k^T (m g / 4) z (N*m)
// The chosen h: among heights (1 mm apart) at which every joint keeps kStandMargin and every |tau_j| stays below
// kStandTorqueFraction of its effort limit, the one minimising sum_k (f_k - f*_k)^2; when no height does, the one
// with the most slack (the least of margin_j / kStandMargin and kStandTorqueFraction effort_j / |tau_j|).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_description.hpp"

namespace gaittune::sim {

constexpr double kStandMargin = 0.25;         // rad each joint keeps from its position limits standing
constexpr double kStandTorqueFraction = 0.4;  // of each joint's effort limit, standing

struct StandEvaluation {
  Eigen::VectorXd pose, margin, torque;  // per joint (body order): rad, rad, N*m
  double minMargin = 1e300, maxTorqueFraction = 0;
  int minMarginJoint = -1, maxTorqueJoint = -1;  // joint index (0 .. nv - 7)
  std::array<double, 4> flexion{};               // per leg, lf rf lh rh (rad)
  bool meetsLimits() const { return minMargin >= kStandMargin && maxTorqueFraction <= kStandTorqueFraction; }
};

// Static joint torques of tau above at a level pose (feet = the four contact frames).
Eigen::VectorXd standingTorques(const Model& model, const std::vector<int>& feet, const Eigen::VectorXd& pose);

StandEvaluation evaluateStand(const Model& model, const std::vector<LegDescription>& legs, const Eigen::VectorXd& pose);

// The pose with each foot under its root at height h (inverse kinematics per leg on the knee's branch, from
// `guess` when it is given); false, with the largest miss in *error, when a leg does not reach.
bool standPoseAt(const Model& model, const std::vector<LegDescription>& legs, double h, double radius,
                 Eigen::VectorXd& pose, const Eigen::VectorXd* guess = nullptr, double* error = nullptr);

// f*_k of the legend.
double targetFlexion(const LegDescription& leg);

struct StandChoice {
  double height = 0;  // m, rounded to the millimetre
  StandEvaluation eval;
  bool found = false;  // some height meets kStandMargin and kStandTorqueFraction
};
// InputError (naming sourceFile) when no height between 0.25 and 0.99 of the legs' reach has every leg reaching.
StandChoice chooseStandHeight(const Model& model, const std::vector<LegDescription>& legs, double radius,
                              const std::string& sourceFile);

// Limits that say nothing about the real actuators, judged against the robot's mass m and leg reach l: effort
// above 5 m g l (a real joint's is 0.25-1 m g l), velocity above 20 sqrt(g / l) (a real one's is 2-6), a position
// range wider than a turn. One line per kind naming the joints.
std::vector<std::string> placeholderLimits(const Model& model, const std::vector<LegDescription>& legs);

}  // namespace gaittune::sim
