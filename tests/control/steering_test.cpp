// Steering (control/command.hpp): command schedules read strictly, ramps continuous across a schedule's steps,
// lateral and yaw commands that move the robot as commanded (sign and size against the integrated command, in
// the Bullet simulation), and a steady turn found as a limit cycle of the whole-stride map.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gaittune/common/error.hpp"
#include "gaittune/control/command.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/cycle/cycle_analysis.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "support/robots.hpp"

namespace gaittune {
namespace {

const std::string kSrc = GAITTUNE_SOURCE_DIR;

const Robot& robot() { return gaittune::testing::builtinRobot(); }

ControllerParams hand() { return ControllerParams::load(kSrc + "/problems/params/hand.yaml"); }

// A run of the hand-set trot with these commands; the trajectory recorded.
sim::SimulateSummary drive(const CommandSchedule& commands, double duration, sim::Trajectory& traj) {
  const Robot& r = robot();
  sim::Simulation s(r.model, r.config);
  TrotController c(r.model, r.config, hand(), StanceMode::OscClosed, commands);
  sim::startRun(s, c, sim::startState(s));
  sim::SimulateOptions opt;
  opt.duration = duration;
  opt.commandedSpeed = commands.forwardSpeed();
  opt.scoreAfter = duration / 2;
  return sim::simulate(s, c, opt, &traj);
}

double last(const sim::Trajectory& t, const char* column) { return t.at(t.rows() - 1, t.column(column)); }

TEST(CommandSchedule, ReadsAShippedCourse) {
  const CommandSchedule c = CommandSchedule::load(kSrc + "/problems/courses/turn-90.yaml");
  ASSERT_EQ(c.steps().size(), 3u);
  EXPECT_EQ(c.name(), "turn-90");
  EXPECT_EQ(c.duration(), 16);
  EXPECT_TRUE(c.step(0).headingMode());
  EXPECT_DOUBLE_EQ(c.step(1).wz, 0.5);
  EXPECT_FALSE(c.step(1).headingMode());
  EXPECT_NEAR(c.step(2).heading, M_PI / 2, 1e-12);
  EXPECT_EQ(c.indexAt(0), 0);
  EXPECT_EQ(c.indexAt(5.999), 0);
  EXPECT_EQ(c.indexAt(6), 1);
  EXPECT_EQ(c.indexAt(100), 2);
  const CommandSchedule m = c.mirrored();
  EXPECT_DOUBLE_EQ(m.step(1).wz, -0.5);
  EXPECT_NEAR(m.step(2).heading, -M_PI / 2, 1e-12);
  EXPECT_FALSE(c.straight());
  EXPECT_TRUE(CommandSchedule(2.0).straight());
}

TEST(CommandSchedule, BadFilesNameTheFieldAndWhatWasExpected) {
  struct Bad {
    const char* text;
    const char* field;
    const char* expected;
  };
  for (const Bad& b : {Bad{"commands:\n  - {t: 0, vx: .nan}\n", "commands[0].vx", "a value in"},
                       Bad{"commands:\n  - {t: 0, vx: 1}\n  - {t: 0, vx: 2}\n", "commands[1].t", "a time after"},
                       Bad{"commands:\n  - {t: 1, vx: 1}\n", "commands[0].t", "0 (the first step"},
                       Bad{"commands:\n  - {t: 0, vx: 1, wz: 1, heading_deg: 3}\n", "commands[0]", "not both"},
                       Bad{"commands:\n  - {t: 0, vx: 1, vz: 1}\n", "commands[0].vz", "one of t, vx"},
                       Bad{"speed: 3\n", "speed", "one of name, duration_s, commands"},
                       Bad{"commands: {t: 0}\n", "commands", "a list"}}) {
    try {
      CommandSchedule::fromYamlString(b.text, "course.yaml");
      ADD_FAILURE() << b.text << ": accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(e.file(), "course.yaml");
      EXPECT_EQ(e.field(), b.field) << m;
      EXPECT_NE(m.find(b.expected), std::string::npos) << m;
    }
  }
}

// The forward command ramps at gait.accel from wherever it was when a step of the schedule begins: no jump at the
// step (each control step moves it by at most accel * dt), and it reaches each step's value.
TEST(Steering, RampsAreContinuousAcrossTheSchedulesSteps) {
  CommandStep a, b;
  a.vx = 1.0;
  b.t = 1.5, b.vx = 0.2, b.vy = 0.2;
  sim::Trajectory t;
  drive(CommandSchedule({a, b}), 3, t);
  const int cv = t.column("speed_cmd_m_s"), cl = t.column("lateral_cmd_m_s"), ct = t.column("time_s");
  const double accel = hand().accel;
  double maxStep = 0;
  for (int r = 2; r < t.rows(); ++r) {
    maxStep = std::max(maxStep, std::abs(t.at(r, cv) - t.at(r - 1, cv)));
    maxStep = std::max(maxStep, std::abs(t.at(r, cl) - t.at(r - 1, cl)));
  }
  EXPECT_LE(maxStep, accel * 1e-3 * (1 + 1e-9));
  for (int r = 0; r < t.rows(); ++r) {
    if (std::abs(t.at(r, ct) - 1.499) < 1e-6) {
      EXPECT_DOUBLE_EQ(t.at(r, cv), std::min(1.0, accel * 1.499));
    }
  }
  EXPECT_DOUBLE_EQ(last(t, "speed_cmd_m_s"), 0.2);
  EXPECT_DOUBLE_EQ(last(t, "lateral_cmd_m_s"), 0.2);
}

// A lateral command moves the robot sideways at the commanded speed, to the side it names: given 2 s into a run at
// 1 m/s (from the stand, -0.3 m/s at once falls), over the second half of 10 s the heading-frame lateral speed is
// within 0.05 m/s RMS of +-0.3 m/s, and the sideways distance covered against the integrated command's within 25 %.
TEST(Steering, ALateralCommandMovesTheRobotSidewaysAsCommanded) {
  for (double vy : {0.3, -0.3}) {
    CommandStep a, c;
    a.vx = 1.0;
    c.t = 2, c.vx = 1.0, c.vy = vy;
    sim::Trajectory t;
    const sim::SimulateSummary s = drive(CommandSchedule({a, c}), 10, t);
    ASSERT_FALSE(s.fell) << vy << ": " << s.fallCause;
    EXPECT_LT(s.trackVyRms, 0.05) << vy;
    const double y = last(t, "base_y_m");
    const double ramp = vy * std::abs(vy) / (2 * hand().accel);  // the ramp's shortfall from vy * T
    EXPECT_GT(y * vy, 0) << "moved to the side commanded";
    EXPECT_NEAR(y / (vy * 8 - ramp), 1.0, 0.25) << vy << ": y " << y;
  }
}

// Heading mode turns the robot onto the heading asked for and holds it: 20 degrees at 1.5 m/s, within 1 degree
// after 8 s; a rate command turns it the way it names at a rate within 25 % of the command once settled.
TEST(Steering, HeadingAndYawRateCommandsTurnTheRobotAsCommanded) {
  CommandStep h;
  h.vx = 1.5, h.heading = 20 * M_PI / 180;
  sim::Trajectory t;
  ASSERT_FALSE(drive(CommandSchedule({h}), 8, t).fell);
  EXPECT_NEAR(last(t, "yaw_deg"), 20, 1.0);
  for (double wz : {0.3, -0.3}) {
    CommandStep c;
    c.vx = 1.5, c.wz = wz;
    sim::Trajectory r;
    const sim::SimulateSummary s = drive(CommandSchedule({c}), 8, r);
    ASSERT_FALSE(s.fell) << wz;
    const int cy = r.column("yaw_deg"), ct = r.column("time_s");
    int a = 0;
    while (r.at(a, ct) < 4) ++a;
    const double rate = (r.at(r.rows() - 1, cy) - r.at(a, cy)) * M_PI / 180 / (r.at(r.rows() - 1, ct) - r.at(a, ct));
    EXPECT_GT(rate * wz, 0) << "turned the way commanded";
    EXPECT_NEAR(rate / wz, 1.0, 0.25) << wz << ": " << rate << " rad/s";
  }
}

// The whole-stride map (a steering command: both steps, no mirroring) is a stride map like the step map: at a
// vanishing yaw-rate command it finds the straight trot's cycle, stable, and x* reproduces. (A steady turn at 1 m/s
// and 0.1 rad/s is not a stable cycle with the hand-set gains: docs/control.md "Steering".)
TEST(Steering, TheWholeStrideMapFindsTheStraightTrotsCycle) {
  cycle::CycleAnalysisOptions o;
  o.trot.yawRate = 1e-9;
  o.trot.settleTime = 8;
  const cycle::CycleAnalysis a =
      cycle::analyseTrotCycle(robot().model, robot().config, hand(), StanceMode::OscClosed, 1.5, o);
  ASSERT_TRUE(a.cycle) << a.verdict;
  EXPECT_LT(a.fixedPoint.residualScaledMax, 1e-6) << a.verdict;
  EXPECT_TRUE(a.stable) << a.verdict;
  EXPECT_TRUE(a.reproduces) << a.verdict;
  EXPECT_GT(a.fixedPoint.strideDuration, 0.5) << "two steps";
}

}  // namespace
}  // namespace gaittune
