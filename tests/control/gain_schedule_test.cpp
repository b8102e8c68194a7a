// The gain schedule over the forward speed (control/gain_schedule.hpp): its stages' values at their speeds, a
// straight line between them, the ends held outside, no jump anywhere; and the trot controller, ramping its speed
// command across a stage, moves its gains continuously (each control step by at most the line's slope times the
// ramp's step).
#include "gaittune/control/gain_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gaittune/common/error.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulation.hpp"

namespace gaittune {
namespace {

const std::string kSrc = GAITTUNE_SOURCE_DIR;

GainSchedule twoStages() {
  ControllerParams a = ControllerParams::load(kSrc + "/problems/params/hand.yaml"), b = a;
  b.kVx = a.kVx + 0.1;
  b.stanceTime = a.stanceTime - 0.05;
  b.yawPassive = !a.yawPassive;
  return GainSchedule({1.0, 2.0}, {a, b});
}

TEST(GainSchedule, InterpolatesBetweenStagesAndHoldsTheEnds) {
  const GainSchedule g = twoStages();
  const ControllerParams &a = g.stage(0), &b = g.stage(1);
  EXPECT_EQ(g.at(1.0).kVx, a.kVx);
  EXPECT_EQ(g.at(2.0).kVx, b.kVx);
  EXPECT_EQ(g.at(0.2).kVx, a.kVx);
  EXPECT_EQ(g.at(5.0).stanceTime, b.stanceTime);
  EXPECT_NEAR(g.at(1.25).kVx, 0.75 * a.kVx + 0.25 * b.kVx, 1e-15);
  EXPECT_NEAR(g.at(1.5).stanceTime, 0.5 * (a.stanceTime + b.stanceTime), 1e-15);
  EXPECT_EQ(g.at(1.4).yawPassive, a.yawPassive);
  EXPECT_EQ(g.at(1.6).yawPassive, b.yawPassive);
  // Continuous at the stages' speeds: both sides within the slope times the step.
  for (double v : {1.0, 2.0}) EXPECT_NEAR(g.at(v - 1e-9).kVx, g.at(v + 1e-9).kVx, 0.1 * 2e-9 + 1e-15) << v;
  EXPECT_THROW(GainSchedule({2.0, 1.0}, {a, b}), InputError);
}

TEST(GainSchedule, TheControllerMovesItsGainsContinuouslyAcrossAStage) {
  const Robot r = io::loadRobot(kSrc + "/models/quadruped.urdf");
  const GainSchedule g = twoStages();
  sim::Simulation s(r.model, r.config);
  TrotController c(r.model, r.config, g, StanceMode::OscClosed, CommandSchedule(2.5));
  sim::startRun(s, c, sim::startState(s));
  c.reset(s.state(), s.time());
  Commands cmd;
  cmd.resize(r.model, r.config);
  double prev = c.params().kVx, maxStep = 0;
  const double accel = g.stage(0).accel;  // the ramp, from the first stage's gait.accel on
  for (int k = 0; k < 3000; ++k) {
    c.compute(s.time(), s.state(), s.contacts(), cmd);
    maxStep = std::max(maxStep, std::abs(c.params().kVx - prev));
    prev = c.params().kVx;
    s.step(cmd);
  }
  EXPECT_EQ(c.params().kVx, g.stage(1).kVx) << "past the last stage: its gains";
  EXPECT_GT(maxStep, 0);
  EXPECT_LE(maxStep, 0.1 * accel * 1e-3 * (1 + 1e-9)) << "no jump where the command crosses a stage";
}

}  // namespace
}  // namespace gaittune
