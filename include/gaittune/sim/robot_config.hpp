// The model-side YAML next to the URDF (models/quadruped.yaml, documented in models/README.md): feet, stand
// pose and the knee series spring, resolved against a Model into a RobotConfig (model/robot_io.hpp).
#pragma once

#include <string>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune::sim {

// The YAML beside a URDF: same path with the extension replaced by .yaml.
std::string robotConfigPathFor(const std::string& urdfPath);

// Reads feet (optional: default the frames whose name ends in "foot"), foot_radius_m (optional), stand_pose
// (optional, joint -> rad; joints left out stay 0) and knee_spring (optional as a whole; when present every
// field but joints is required). Throws InputError(file, field, expected) on a missing or bad field.
RobotConfig loadRobotConfig(const std::string& yamlPath, const Model& model);

// A simulated robot as the verbs, the tuner, the tests and the benchmarks load it: the URDF with its collision
// shapes and the YAML beside it (or yamlPath). The config's indices refer to this model.
struct LoadedRobot {
  Model model;
  RobotConfig config;
};
LoadedRobot loadRobot(const std::string& urdfPath, const std::string& yamlPath = "");

// A config without a file: feet by name, no spring, zero stand pose (tests, free-floating models).
RobotConfig defaultRobotConfig(const Model& model);

}  // namespace gaittune::sim
