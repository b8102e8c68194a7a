// A robot YAML from a URDF alone (`gaittune robot init`), and the standing check of a robot YAML
// (`gaittune robot check`).
//
// init: the four legs from the foot frames and the geometry (model/robot_description.hpp), the foot radius from the
// collision sphere at each foot, a stand height from the leg reach (torso level, each foot under its leg's root,
// the leg at kStandReach of its reach) and the stand pose by inverse kinematics, trot ranges around the stand pose
// inside the joint limits, and the knee spring (series, or the leg spring direct-drive knees emulate) scaled from
// the built-in robot's by mass and leg length (dimensional analysis: stiffness ~ m g l, damping ~ m l sqrt(g l),
// actuator rate ~ sqrt(g / l)).
// check: 5 s standing in Bullet (stand controller, gains scaled the same way): drift, GRF / mg, joint-limit margins.
#pragma once

#include <string>
#include <vector>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune::sim {

constexpr double kStandReach = kReferenceStandReach;  // stand leg length / reach (as the built-in robot)

struct RobotInitOptions {
  double standHeight = 0;         // m, torso frame above the ground; 0: from the leg reach
  double footRadius = 0;          // m; 0: from the foot collision spheres
  std::string knee = "direct";    // "direct" or "spring"
  std::vector<std::string> feet;  // foot frames; empty: frames whose name ends in "foot"
  double kneeBackward = 1;        // knees whose limits do not tell the way they bend: +1 backward, -1 forward
};

struct RobotInitSummary {
  std::string yaml;  // the text written
  double mass = 0, reach = 0, standHeight = 0, footRadius = 0;
  std::vector<std::string> notes;  // one line each: what was found or assumed
};

// Reads the URDF (InputError naming it when it is not a quadruped of 3-joint legs, a foot has no radius, the stand
// pose is out of reach or outside the limits); yamlPath is where the YAML will live (the `urdf:` path is written
// relative to its folder). Writes nothing.
RobotInitSummary robotInit(const std::string& urdfPath, const std::string& yamlPath, const RobotInitOptions& options);

struct RobotCheckOptions {
  double duration = 5;  // s
};

struct RobotCheckSummary {
  bool stands = false;
  std::string verdict;        // one line
  double drift = 0;           // m, horizontal torso travel over the run
  double heightChange = 0;    // m, final torso height - initial
  double grfRatio = 0;        // summed vertical ground force / (m g), mean over the last second
  double minLimitMargin = 0;  // rad, closest any joint came to a position limit
  std::string minMarginJoint;
  double maxTorqueRatio = 0;  // largest |tau| / effort limit
  std::string maxTorqueJoint;
  double maxTiltDeg = 0;        // largest roll or pitch
  long velocityLimitSteps = 0;  // steps with a motor torque cut at its velocity limit
};

// Runs `stand` (a standing controller built for this model and config) from the stand pose resting on flat ground.
RobotCheckSummary robotCheck(const Model& model, const RobotConfig& config, Controller& stand,
                             const RobotCheckOptions& options = {});

}  // namespace gaittune::sim
