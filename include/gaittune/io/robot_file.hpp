// The robot YAML next to the URDF (models/quadruped.yaml, documented in models/README.md): feet, stand pose and
// the knee series spring, resolved against a Model into a RobotConfig (model/robot_io.hpp); and the Robot
// (model/robot.hpp) loaded from a URDF and its YAML.
#pragma once

#include <string>

#include "gaittune/model/robot.hpp"

namespace gaittune::io {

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

// The URDF with its collision shapes and the YAML beside it (or yamlPath).
Robot loadRobot(const std::string& urdfPath, const std::string& yamlPath = "");
// The URDF a robot YAML names (its `urdf:` field, relative to the YAML), and the robot loaded from the YAML alone.
std::string urdfOfRobotYaml(const std::string& yamlPath);
Robot loadRobotYaml(const std::string& yamlPath);

}  // namespace gaittune::io
