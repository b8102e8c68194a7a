// The URDF's actuator limits in the simulation: a constant torque on a free-floating robot's hip would spin it past
// its <limit velocity>; the motor model cuts the torque in the direction of motion near the limit, so the rate stays
// at the limit, and it is reported. Torques above <limit effort> are clipped.
#include <gtest/gtest.h>

#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/simulation.hpp"

namespace gaittune {
namespace {

const std::string kSrc = GAITTUNE_SOURCE_DIR;

TEST(ActuatorLimits, VelocityLimitCapsTheJointRateAndIsReported) {
  const Robot r = io::loadRobot(kSrc + "/models/quadruped.urdf");
  sim::SimOptions so;
  so.ground = false;
  sim::Simulation s(r.model, r.config, so);
  const int hip = r.model.jointBody("lf_hip") - 1;
  const double vmax = r.model.bodies[hip + 1].limits.velocity;  // 20 rad/s
  ASSERT_LT(vmax, 1e299);
  Commands cmd;
  cmd.resize(r.model, r.config);
  cmd.tau[hip] = 60;  // N*m: a 3 kg thigh + shank reaches 20 rad/s in well under 0.1 s
  double maxRate = 0;
  bool reported = false;
  RobotState x = s.state();
  x.q.segment(7, r.model.numJoints()).setZero();
  s.setState(x);
  for (int k = 0; k < 400; ++k) {
    s.step(cmd);
    maxRate = std::max(maxRate, std::abs(s.state().nu[6 + hip]));
    reported |= s.velocityLimited();
  }
  EXPECT_TRUE(reported);
  EXPECT_GT(maxRate, 0.85 * vmax) << "the torque does accelerate the joint";
  EXPECT_LT(maxRate, vmax * 1.01) << "and the rate stops at the limit";
  // Without the limit the same torque goes far past it (the check can fail).
  Robot fast = r;
  fast.model.bodies[hip + 1].limits.velocity = 1e300;
  sim::Simulation s2(fast.model, fast.config, so);
  s2.setState(x);
  double maxFree = 0;
  for (int k = 0; k < 400; ++k) {
    s2.step(cmd);
    maxFree = std::max(maxFree, std::abs(s2.state().nu[6 + hip]));
    EXPECT_FALSE(s2.velocityLimited());
  }
  EXPECT_GT(maxFree, 1.3 * vmax);
}

// The same torque drives the hip into its upper stop, and the stop holds, also when the leg's links above the foot
// carry no collision shape (SimOptions::allLinksCollide off): Bullet solves a joint limit only in the simulation
// island of its links' colliders.
TEST(ActuatorLimits, JointLimitsHoldWithOrWithoutLinkColliders) {
  const Robot r = io::loadRobot(kSrc + "/models/quadruped.urdf");
  const int hip = r.model.jointBody("lf_hip") - 1;
  const double upper = r.model.bodies[hip + 1].limits.upper;
  for (bool all : {true, false}) {
    sim::SimOptions so;
    so.ground = false;
    so.allLinksCollide = all;
    sim::Simulation s(r.model, r.config, so);
    Commands cmd;
    cmd.resize(r.model, r.config);
    cmd.tau[hip] = 60;
    RobotState x = s.state();
    x.q.segment(7, r.model.numJoints()).setZero();
    s.setState(x);
    double qMax = -1e9;
    for (int k = 0; k < 200; ++k) {
      s.step(cmd);
      qMax = std::max(qMax, s.state().q[7 + hip]);
    }
    EXPECT_GT(qMax, upper - 0.05) << "the torque reaches the stop (all links colliding: " << all << ")";
    EXPECT_LT(qMax, upper + 0.1) << "and the stop holds (all links colliding: " << all << ")";
  }
}

TEST(ActuatorLimits, EffortLimitClipsTheTorque) {
  const Robot r = io::loadRobot(kSrc + "/models/quadruped.urdf");
  sim::SimOptions so;
  so.ground = false;
  sim::Simulation s(r.model, r.config, so);
  const int abad = r.model.jointBody("rf_abad") - 1;
  Commands cmd;
  cmd.resize(r.model, r.config);
  cmd.tau[abad] = -5000;
  s.step(cmd);
  EXPECT_DOUBLE_EQ(s.appliedTorques()[abad], -r.model.bodies[abad + 1].limits.effort);
}

}  // namespace
}  // namespace gaittune
