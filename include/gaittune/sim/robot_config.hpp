// The model-side YAML next to the URDF (models/quadruped.yaml, documented in models/README.md): feet, stand
// pose and the knee series spring, resolved against a Model into a RobotConfig (model/robot_io.hpp).
#pragma once

#include <string>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune::sim {

// The YAML beside a URDF: same path with the extension replaced by .yaml.
std::string robotConfigPathFor(const std::string& urdfPath);

// Reads feet (optional: default the frames whose name ends in "foot", any case), foot_radius_m, stand_height,
// stand_pose (joint -> rad; joints left out stay 0), knee_actuation (spring | direct) and knee_spring (optional as
// a whole; when present every field but joints is required; rest_angle_rad is knee flexion, one number or a map per
// knee). On a quadruped the legs are described from the geometry (model/robot_description.hpp), the feet reordered
// lf, rf, lh, rh and the knees found by role. A foot with a centre in foot_centres_m becomes a contact frame added
// to the model at that centre, and the colliders of the feet's bodies are cut back to the foot spheres
// (model/foot_contact.hpp). Throws InputError(file, field, expected) on a missing or bad field.
RobotConfig loadRobotConfig(const std::string& yamlPath, Model& model);

// A simulated robot as the verbs, the tuner, the tests and the benchmarks load it: the URDF with its collision
// shapes and the YAML beside it (or yamlPath). The config's indices refer to this model.
struct LoadedRobot {
  Model model;
  RobotConfig config;
};
LoadedRobot loadRobot(const std::string& urdfPath, const std::string& yamlPath = "");
// The URDF a robot YAML names (its `urdf:` field, relative to the YAML), and the robot loaded from the YAML alone.
std::string urdfOfRobotYaml(const std::string& yamlPath);
LoadedRobot loadRobotYaml(const std::string& yamlPath);

// The robot against the reference robot of the hand-set gains (model/robot_description.hpp): mass ratio, length
// ratio (the shortest leg's reach) and stand-height ratio, for ControllerParams::scaledTo and Froude speeds.
// InputError (naming the robot YAML) when the robot is not a quadruped.
struct RobotScale {
  double mass = 1, length = 1, height = 1;
  double reach = kReferenceReach;  // m
};
RobotScale robotScale(const LoadedRobot& robot);

// A config without a file: feet by name, no spring, zero stand pose (tests, free-floating models).
RobotConfig defaultRobotConfig(const Model& model);

}  // namespace gaittune::sim
