// The gain schedule over the command (control/gain_schedule.hpp): its stages' values at their speeds, a straight
// line between them, the ends held outside, no jump anywhere; over a grid of (v_x, v_y, omega_z) the multilinear
// interpolant, which reproduces a multilinear function of the command exactly; and the trot controller, ramping its
// speed or lateral command across a stage, moves its gains continuously (each control step by at most the line's
// slope times the ramp's step).
#include "gaittune/control/gain_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gaittune/common/error.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulation.hpp"
#include "support/temp_dir.hpp"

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

// A multilinear function of the command, the same at every grid point as the grid's sets: the interpolant must
// reproduce it everywhere inside the grid (a closed form to compare with), and hold each face outside.
double multilinear(double vx, double vy, double wz) {
  return 0.1 + 0.02 * vx - 0.03 * vy + 0.015 * wz + 0.01 * vx * vy * wz;
}

GainSchedule grid(std::vector<CommandPoint>* pointsOut = nullptr) {
  const ControllerParams base = ControllerParams::load(kSrc + "/problems/params/hand.yaml");
  std::vector<CommandPoint> pts;
  std::vector<ControllerParams> sets;
  // Given out of order, as a tune might write them.
  for (double wz : {0.5, -0.5})
    for (double vx : {3.0, 1.0, 2.0})
      for (double vy : {0.3, -0.3}) {
        ControllerParams p = base;
        p.kVx = multilinear(vx, vy, wz);
        p.yawPassive = vy > 0;
        pts.push_back({vx, vy, wz});
        sets.push_back(p);
      }
  if (pointsOut) *pointsOut = pts;
  return GainSchedule::grid(pts, sets);
}

TEST(GainSchedule, AGridInterpolatesMultilinearlyAndHoldsItsFaces) {
  const GainSchedule g = grid();
  EXPECT_EQ(g.size(), 12);
  EXPECT_EQ(g.axis(0), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(g.axis(1), (std::vector<double>{-0.3, 0.3}));
  EXPECT_EQ(g.axis(2), (std::vector<double>{-0.5, 0.5}));
  for (int i = 0; i < g.size(); ++i) {
    const CommandPoint c = g.point(i);
    EXPECT_EQ(g.stage(i).kVx, multilinear(c.vx, c.vy, c.wz)) << i;
    EXPECT_NEAR(g.at(c.vx, c.vy, c.wz).kVx, multilinear(c.vx, c.vy, c.wz), 1e-16) << i;
  }
  for (double vx : {1.0, 1.3, 2.0, 2.71, 3.0})
    for (double vy : {-0.3, -0.1, 0.0, 0.25})
      for (double wz : {-0.5, 0.0, 0.2, 0.5})
        EXPECT_NEAR(g.at(vx, vy, wz).kVx, multilinear(vx, vy, wz), 1e-15) << vx << " " << vy << " " << wz;
  // Outside, each axis clamped to its end.
  EXPECT_NEAR(g.at(5.0, 0.1, -2.0).kVx, multilinear(3.0, 0.1, -0.5), 1e-15);
  EXPECT_NEAR(g.at(0.2, -1.0, 0.1).kVx, multilinear(1.0, -0.3, 0.1), 1e-15);
  // On/off switches from the nearest point.
  EXPECT_FALSE(g.at(1.5, -0.01, 0).yawPassive);
  EXPECT_TRUE(g.at(1.5, 0.01, 0).yawPassive);
  // Continuous across a stage in each axis: both sides within the slope times the step.
  for (const CommandPoint& c :
       {CommandPoint{2.0, 0.1, 0.2}, CommandPoint{1.5, 0.3, 0.1}, CommandPoint{1.5, 0.1, 0.5}}) {
    const double e = 1e-9;
    EXPECT_NEAR(g.at(c.vx - e, c.vy, c.wz).kVx, g.at(c.vx + e, c.vy, c.wz).kVx, 0.05 * 2 * e + 1e-15);
  }
}

TEST(GainSchedule, AGridMissingAPointOrHoldingOneTwiceIsRefusedNamingIt) {
  std::vector<CommandPoint> pts;
  grid(&pts);
  const ControllerParams p;
  std::vector<ControllerParams> sets(pts.size() - 1, p);
  std::vector<CommandPoint> fewer(pts.begin() + 1, pts.end());  // (3, 0.3, 0.5) missing
  try {
    GainSchedule::grid(fewer, sets);
    ADD_FAILURE() << "an incomplete grid was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(3 m/s, 0.3 m/s, 0.5 rad/s)"), std::string::npos) << e.what();
  }
  fewer.push_back(pts[1]);
  sets.push_back(p);
  try {
    GainSchedule::grid(fewer, sets);
    ADD_FAILURE() << "a repeated point was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
  }
  EXPECT_THROW(GainSchedule::grid({{1.0, NAN, 0.0}}, {p}), InputError);
}

// A tune result whose stages name lateral speeds loads as the grid; a stage's bad command names its field.
TEST(GainSchedule, ABestYamlWithLateralStagesLoadsAsAGrid) {
  const std::string dir = testing::uniqueTempDir("gain-grid");
  const ControllerParams a = ControllerParams::load(kSrc + "/problems/params/hand.yaml");
  ControllerParams b = a;
  b.kVx = a.kVx + 0.1;
  auto stage = [](const char* command, const ControllerParams& p) {
    const std::string params = p.toYaml();
    std::string indented;
    size_t start = 0;
    while (start < params.size()) {
      const size_t end = params.find('\n', start);
      indented += "      " + params.substr(start, end - start) + "\n";
      start = end == std::string::npos ? params.size() : end + 1;
    }
    return std::string("  - ") + command + "\n    params:\n" + indented;
  };
  auto write = [&](const std::string& name, const std::string& s1) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << "schema: 1\ncontroller: osc-closed\nstages:\n"
                        << stage("speed_m_s: 1.0\n    lateral_m_s: 0.0", a) << stage(s1.c_str(), b);
    return path;
  };
  const GainSchedule g = GainSchedule::load(write("best.yaml", "speed_m_s: 1.0\n    lateral_m_s: 0.4"));
  ASSERT_EQ(g.size(), 2);
  EXPECT_EQ(g.axis(1), (std::vector<double>{0.0, 0.4}));
  EXPECT_NEAR(g.at(1.0, 0.1, 0).kVx, 0.75 * a.kVx + 0.25 * b.kVx, 1e-15);
  try {
    GainSchedule::load(write("bad.yaml", "speed_m_s: 1.0\n    lateral_m_s: .nan"));
    ADD_FAILURE() << "a NaN lateral speed was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "stages[1].lateral_m_s") << e.what();
    EXPECT_EQ(e.file(), dir + "/bad.yaml");
  }
}

TEST(GainSchedule, TheControllerMovesItsGainsContinuouslyAsTheLateralCommandCrossesAStage) {
  const Robot r = io::loadRobot(kSrc + "/models/quadruped.urdf");
  ControllerParams a = ControllerParams::load(kSrc + "/problems/params/hand.yaml"), b = a;
  b.kVx = a.kVx + 0.1;
  const GainSchedule g = GainSchedule::grid({{1.0, 0.0, 0.0}, {1.0, 0.1, 0.0}}, {a, b});
  sim::Simulation s(r.model, r.config);
  TrotController c(r.model, r.config, g, StanceMode::OscClosed, CommandSchedule({{0, 1.0, 0.25, 0, NAN}}));
  sim::startRun(s, c, sim::startState(s));
  c.reset(s.state(), s.time());
  Commands cmd;
  cmd.resize(r.model, r.config);
  double prev = c.params().kVx, maxStep = 0;
  for (int k = 0; k < 2000; ++k) {
    c.compute(s.time(), s.state(), s.contacts(), cmd);
    maxStep = std::max(maxStep, std::abs(c.params().kVx - prev));
    prev = c.params().kVx;
    s.step(cmd);
  }
  EXPECT_EQ(c.params().kVx, b.kVx) << "past the last stage: its gains";
  EXPECT_GT(maxStep, 0);
  EXPECT_LE(maxStep, 0.1 / 0.1 * a.accel * 1e-3 * (1 + 1e-9)) << "no jump where the command crosses a stage";
}

}  // namespace
}  // namespace gaittune
