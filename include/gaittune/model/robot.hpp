// A robot as every verb, evaluator, run and score shares it: the URDF's tree with its collision shapes (Model) and
// the robot description beyond the URDF (RobotConfig: feet, legs, stand pose, knee actuation). Loaded once
// (io/robot_file.hpp) and then only read: one Robot serves any number of threads.
#pragma once

#include <memory>
#include <string>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune {

struct Robot {
  Model model;         // with the URDF's collision shapes (model/urdf_collision.hpp)
  RobotConfig config;  // its indices refer to model
};
using RobotPtr = std::shared_ptr<const Robot>;

// The robot against the reference robot of the hand-set gains (model/robot_description.hpp): mass ratio, length
// ratio (the shortest leg's reach) and stand-height ratio, for ControllerParams::scaledTo and Froude speeds.
// InputError (naming the robot YAML) when the robot is not a quadruped.
struct RobotScale {
  double mass = 1, length = 1, height = 1;
  double reach = kReferenceReach;  // m
};
RobotScale robotScale(const Robot& robot);
RobotScale robotScale(const Model& model, const RobotConfig& config);
// The scale of a quadruped, the reference robot's (all ratios 1) for any other tree: what the per-robot thresholds
// of the simulation and the disturbances are scaled by (m g, l, sqrt(l / g)).
RobotScale thresholdScale(const Model& model, const RobotConfig& config);

// The name of foot k in columns, plots and reports: its leg's role on a quadruped (lf_foot, rf_foot, lh_foot,
// rh_foot), whatever the URDF calls its frames, else the frame's name.
std::string footLabel(const Model& model, const RobotConfig& config, int k);
// footLabel of a quadruped's foot by its leg's corner (0 lf, 1 rf, 2 lh, 3 rh): readers of a trajectory that have
// no robot at hand (the gait plots) find the feet's columns by it.
std::string quadrupedFootLabel(int corner);
// The corners of the trot's diagonal pair 0 (lf, rh; LegDescription::pair), whose stance Fig. 11 shows.
inline constexpr int kPairZeroCorners[2] = {0, 3};

// A config without a file: feet by name, no spring, zero stand pose (tests, free-floating models).
RobotConfig defaultRobotConfig(const Model& model);

}  // namespace gaittune
