// What a robot's actuators allow a trot with the controller's default gait scaled to it (the start of every
// problem `gaittune problem init` writes): the fastest forward speed its joint velocity limits allow the swing leg
// to sweep, whether its knees can retract the swing leg in the default time, and how the stance torques of a trot
// compare with its effort limits. An estimate from the stride's geometry, not a simulation: it tells a user which
// speeds to ask for and why, before minutes of tuning.
//
// Legend: T_st the scaled gait.stance_time, r the scaled step.leg_length_td, f the scaled swing.swing_fraction; in
// stance the leg sweeps v T_st / r radians, and the swing hip sweeps it back in f T_st along a smooth step whose
// peak rate is 1.5 times its mean: v is allowed while 1.5 v / (r f) stays below every hip's velocity limit. The knee retracts the leg by the scaled swing.retract in swing.retract_time (peak 1.5
// times the mean rate of the flexion change). Stance: a pair carries the weight over the stance, the peak vertical
// force of a leg pi / 2 times its mean over a duty factor of 1/2, m g pi / 4, against the standing torque's m g / 4.
#pragma once

#include <string>

#include "gaittune/model/robot.hpp"

namespace gaittune::tune {

struct TrotLimits {
  double fastest = 0;             // m/s, by the hips' velocity limits (infinite when they never bind)
  std::string fastestJoint;       // the hip that binds first
  double kneeRetractRate = 0;     // rad/s, the swing knee's peak rate in the default retraction
  double kneeVelocityLimit = 0;   // rad/s, the slowest knee's limit
  double retractTimeNeeded = 0;   // s, the retraction time that keeps it within that limit (>= the default)
  double stanceTorqueRatio = 0;   // the largest peak stance torque / effort limit over the joints
  std::string stanceTorqueJoint;  // where that is
  std::string report() const;     // lines for people
};

// InputError naming the robot YAML when the robot is not a quadruped.
TrotLimits trotLimits(const Robot& robot);

}  // namespace gaittune::tune
