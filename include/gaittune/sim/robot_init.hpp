// A robot YAML from a URDF alone (`gaittune robot init`), and the standing check of a robot YAML
// (`gaittune robot check`).
//
// init: the leg ends (foot links by name, else the last links of the legs), each foot's contact sphere from its
// collision geometry (model/foot_contact.hpp), the four legs (model/robot_description.hpp) with each knee's side
// from an SRDF pose, the user (--knees), the limits, or a guess said to be one; the stand pose from an SRDF's named
// pose, a given height, or the height that keeps every joint a margin from its limits and its torque well below its
// effort limit with the knees near the middle of their range (sim/stand_pose.hpp); trot ranges around the stand pose
// inside the joint limits, and the knee spring (series, or the leg spring direct-drive knees emulate) scaled from
// the built-in robot's by mass and leg length (dimensional analysis: stiffness ~ m g l, damping ~ m l sqrt(g l),
// actuator rate ~ sqrt(g / l)).
// check: 5 s standing in Bullet (stand controller, gains scaled the same way): drift, GRF / mg, each joint's
// margins from its limits (rad) and torque (N*m, and as a fraction of its limit), warnings for small margins,
// large torques and placeholder limits, and which body touched the ground when one other than a foot did.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune::sim {

struct RobotInitOptions {
  double standHeight = 0;         // m, torso frame above the ground; 0: chosen from the limits (stand_pose.hpp)
  double footRadius = 0;          // m, for feet whose geometry gives no sphere; 0: such feet are refused
  std::string knee = "direct";    // "direct" or "spring"
  std::vector<std::string> feet;  // foot frames; empty: frames whose name ends in "foot", else the legs' last links
  std::array<int, 4> knees{};     // per corner lf rf lh rh: +1 the knee points backward, -1 forward, 0 not given
  std::string srdf, pose;         // an SRDF and its group_state to stand in (empty: none; pose empty: srdf.hpp)
};

// Reads `--knees lf:back,rh:forward,...` (corners lf rf lh rh, sides back or forward, each corner once).
std::array<int, 4> parseKneeSides(const std::string& text);

struct RobotInitSummary {
  std::string yaml;  // the text written
  double mass = 0, reach = 0, standHeight = 0, footRadius = 0;
  std::vector<std::string> notes;     // one line each: what was found or assumed
  std::vector<std::string> warnings;  // one line each: guesses, placeholders, small margins, large torques
};

// Reads the URDF (InputError naming it when it is not a quadruped of 3-joint legs, a foot has no geometry and no
// --foot-radius, a knee side given against its limits, the stand pose is out of reach or outside the limits) and
// the SRDF when one is given; yamlPath is where the YAML will live (the `urdf:` path is written relative to its
// folder). Writes nothing.
RobotInitSummary robotInit(const std::string& urdfPath, const std::string& yamlPath, const RobotInitOptions& options);

struct RobotCheckOptions {
  double duration = 5;  // s
};

struct JointCheck {
  std::string name;
  double lower = 0, upper = 0, effort = 0;  // the URDF's limits (1e300: none)
  double marginLower = 0, marginUpper = 0;  // rad, the least over the run of q - lower and upper - q
  double torque = 0;                        // N*m, mean over the last second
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
  std::string touchedBody;      // the first body other than a foot that touched the ground ("" none)
  std::vector<JointCheck> joints;
  std::vector<std::string> warnings;  // small margins, large torques, placeholder limits
};

// Runs `stand` (a standing controller built for this model and config) from the stand pose resting on flat ground.
RobotCheckSummary robotCheck(const Model& model, const RobotConfig& config, Controller& stand,
                             const RobotCheckOptions& options = {});

}  // namespace gaittune::sim
