// `gaittune problem init` and `scaling: robot`: one problem text serves robots of different size. The template
// written for the second quadruped (30 kg, 0.5 m legs) reads, pointed at the built-in robot, as the reference
// values; pointed at the second robot, every bound is the reference bound times the dimensional factor of its unit,
// computed here from the two robots' figures (models/README.md), and the Froude speed is the asked speed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "gaittune/common/error.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/robot.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/speed_ladder.hpp"
#include "gaittune/tune/trot_limits.hpp"
#include "support/cli.hpp"
#include "support/robots.hpp"
#include "tune_test_support.hpp"

namespace gaittune::tune {
namespace {

using namespace gaittune::tune::testing;

const TunedParam& param(const Problem& p, const std::string& name) {
  for (const auto& t : p.params)
    if (t.name == name) return t;
  throw std::runtime_error("no parameter " + name);
}

TEST(ProblemScaling, OneTemplateForTwoRobots) {
  const std::string d = gaittune::testing::freshTempDir("problem_scaling");
  const auto r = gaittune::testing::runCli("problem init --robot " + kSrc +
                                           "/models/quadruped_b.yaml --speed 3.18 -o " + d + "/b.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  const Problem b = loadProblem(d + "/b.yaml");
  // The same text for the built-in robot: only the robot line differs.
  std::ifstream in(d + "/b.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto pos = text.find("robot: ");
  text.replace(pos, text.find('\n', pos) - pos, "robot: " + kSrc + "/models/quadruped.yaml");
  std::ofstream(d + "/q.yaml") << text;
  const Problem q = loadProblem(d + "/q.yaml");

  // Second robot: 30.000001 kg, reach 0.25 + 0.25 m, stand height 0.42 m; reference 76 kg, 0.64 m, 0.60 m.
  const double M = 30.000001 / 76, L = 0.5 / 0.64, T = std::sqrt(L), H = 0.42 / 0.60;
  struct Row {
    const char* name;
    double factor;
  };
  const Row rows[] = {{"swing.kp_hip", M * L},    {"swing.kd_hip", M * L * T}, {"step.thrust_energy", M * L},
                      {"step.k_height", M},       {"gait.stance_time", T},     {"stance.k_roll", 1 / (T * T)},
                      {"stance.kd_pitch", 1 / T}, {"swing.retract", L},        {"step.k_vx", T},
                      {"gait.height_tof", H},     {"step.neutral_gain", 1},    {"gait.accel", 1}};
  for (const Row& row : rows) {
    const TunedParam& tq = param(q, row.name);
    const TunedParam& tb = param(b, row.name);
    EXPECT_NEAR(tb.lo, tq.lo * row.factor, 1e-9 * tq.hi) << row.name;
    EXPECT_NEAR(tb.hi, tq.hi * row.factor, 1e-9 * tq.hi) << row.name;
    EXPECT_NEAR(tb.initial, tq.initial * row.factor, 1e-9 * tq.hi) << row.name;
  }
  // For the reference robot the template's bounds are the numbers written (kp_hip [100, 3000]).
  EXPECT_NEAR(param(q, "swing.kp_hip").lo, 100, 1e-9);
  EXPECT_NEAR(param(q, "swing.kp_hip").hi, 3000, 1e-9);
  // Speeds by Froude number v^2 / (g l): 3.18 m/s asked on the 0.5 m legs; the built-in robot's legs are 0.64 m.
  // Pushes by the weight and the Froude time (the same velocity change per leg-length speed).
  ASSERT_EQ(b.scenarios.size(), q.scenarios.size());
  int pushes = 0;
  for (size_t i = 0; i < b.scenarios.size(); ++i) {
    SCOPED_TRACE(b.scenarios[i].name);
    EXPECT_NEAR(b.scenarios[i].speed, 3.18, 2e-3);
    EXPECT_NEAR(q.scenarios[i].speed, 3.18 * std::sqrt(0.64 / 0.5), 3e-3);
    ASSERT_EQ(b.scenarios[i].pushes.size(), q.scenarios[i].pushes.size());
    for (size_t k = 0; k < b.scenarios[i].pushes.size(); ++k, ++pushes) {
      EXPECT_NEAR((b.scenarios[i].pushes[k].force_W - M * q.scenarios[i].pushes[k].force_W).norm(), 0, 1e-9);
      EXPECT_NEAR(b.scenarios[i].pushes[k].duration, T * q.scenarios[i].pushes[k].duration, 1e-12);
    }
  }
  EXPECT_GT(pushes, 0) << "the default problem's pushes";
  // Fixed values ride along, scaled like tuned ones: the yaw is damped rather than passive, at 60 1/s for the
  // reference robot (a rate: x 1 / T).
  EXPECT_FALSE(b.base.yawPassive);
  EXPECT_NEAR(q.base.kYawRate, 60, 1e-9);
  EXPECT_NEAR(b.base.kYawRate, 60 / T, 1e-9);
}

// The template is the default 3.6 m/s problem made for any robot: written for the built-in robot it tunes the same
// parameters over the same boxes as problems/trot-3.6.yaml. (A template that drifted from it tuned a parameter that
// only acts without a flight phase; the second quadruped's tune then ended at 2.79 m/s against 3.18 asked.)
TEST(ProblemScaling, TemplateTunesTheTrot36ParameterSet) {
  const std::string d = gaittune::testing::freshTempDir("problem_scaling_set");
  const auto r = gaittune::testing::runCli("problem init --robot " + kSrc + "/models/quadruped.yaml --speed 3.6 -o " +
                                           d + "/q.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  const Problem q = loadProblem(d + "/q.yaml");
  const Problem t = loadProblem(kSrc + "/problems/trot-3.6.yaml");
  ASSERT_EQ(q.params.size(), t.params.size());
  for (const TunedParam& want : t.params) {
    const TunedParam& got = param(q, want.name);
    EXPECT_NEAR(got.lo, want.lo, 1e-12 * want.hi) << want.name;
    EXPECT_NEAR(got.hi, want.hi, 1e-12 * want.hi) << want.name;
    EXPECT_EQ(got.scale, want.scale) << want.name;
  }
  EXPECT_NEAR(q.scenarios.at(0).speed, 3.6, 1e-3);
  // The same runs, objective, constraints and search.
  ASSERT_EQ(q.scenarios.size(), t.scenarios.size());
  for (size_t i = 0; i < t.scenarios.size(); ++i) {
    EXPECT_EQ(q.scenarios[i].name, t.scenarios[i].name);
    EXPECT_EQ(q.scenarios[i].seeds, t.scenarios[i].seeds);
    EXPECT_EQ(q.scenarios[i].terrain, t.scenarios[i].terrain);
    EXPECT_EQ(q.scenarios[i].duration, t.scenarios[i].duration);
  }
  EXPECT_EQ(q.weights.limitCycle, t.weights.limitCycle);
  EXPECT_EQ(q.weights.speedError, t.weights.speedError);
  EXPECT_EQ(q.constraints.maxMultiplier, t.constraints.maxMultiplier);
  EXPECT_EQ(q.optimizer.algorithms, t.optimizer.algorithms);
  EXPECT_EQ(q.optimizer.maxEvaluations, t.optimizer.maxEvaluations);
}

TEST(ProblemScaling, BadScalingFieldsNameTheField) {
  const std::string d = gaittune::testing::freshTempDir("problem_scaling_bad");
  const std::string head = "name: x\nrobot: " + kSrc + "/models/quadruped.yaml\ncontroller: osc-closed\n";
  const std::string tail =
      "parameters:\n  - {name: step.k_vx, bounds: [0, 0.3]}\nscenarios:\n  - {froude: 1, duration_s: 2}\n";
  struct Case {
    std::string text, field;
  };
  const Case cases[] = {
      {head + "scaling: metric\n" + tail, "scaling"},
      {head + "model: " + kSrc + "/models/quadruped.urdf\n" + tail, "robot"},
      {head + "base_values: {stance.nope: 1}\n" + tail, "base_values.stance.nope"},
      {head + "base_values: {stance.yaw_passive: 3}\n" + tail, "base_values.stance.yaw_passive"},
      {head + "parameters:\n  - {name: step.k_vx, bounds: [0, 0.3]}\nscenarios:\n  - {froude: 1, speed_m_s: 2, "
              "duration_s: 2}\n",
       "froude"},
      {head + "parameters:\n  - {name: step.k_vx, bounds: [0, 0.3]}\nscenarios:\n  - {froude: -1, duration_s: 2}\n",
       "froude"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string path = d + "/p" + std::to_string(i++) + ".yaml";
    std::ofstream(path) << c.text;
    try {
      loadProblem(path);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gaittune::tune

namespace gaittune::tune {
namespace {
// The actuators' estimate (tune/trot_limits.hpp): the speed the hips' velocity limits allow is proportional to the
// slowest hip's limit (v = 1.5^-1 w r f: the stance sweep v T_st / r swept back in f T_st), and names that hip.
TEST(TrotLimits, TheHipsVelocityLimitBoundsTheSpeedInProportion) {
  Robot r = io::loadRobot(kSrc + "/models/quadruped.urdf");
  const TrotLimits a = trotLimits(r);
  ASSERT_TRUE(std::isfinite(a.fastest));
  for (auto& b : r.model.bodies) b.limits.velocity *= 0.25;
  r.model.bodies[r.config.legs[2].chain.body[1]].limits.velocity *= 0.5;  // one hip slower still: it binds
  const TrotLimits q = trotLimits(r);
  EXPECT_NEAR(q.fastest, a.fastest * 0.125, 1e-9 * a.fastest);
  EXPECT_EQ(q.fastestJoint, r.model.bodies[r.config.legs[2].chain.body[1]].jointName);
  // The knees' retraction: a quarter of the limit needs at least the default time, four times the rate margin.
  EXPECT_GE(q.retractTimeNeeded, a.retractTimeNeeded);
  EXPECT_NEAR(q.kneeVelocityLimit, 0.25 * a.kneeVelocityLimit, 1e-12 * a.kneeVelocityLimit);
}

// problem init --speed max: the default problem as a gain schedule of rising speeds up to what the actuators allow
// (at most the paper's 3.6 m/s on the built-in robot, by Froude number), no scenario keeping its own speed.
TEST(ProblemScaling, TopSpeedModeIsAScheduleOfRisingSpeeds) {
  const std::string d = gaittune::testing::freshTempDir("problem_max");
  const auto r = gaittune::testing::runCli("problem init --robot " + kSrc + "/models/quadruped.yaml --speed max -o " +
                                           d + "/max.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("velocity limits allow trotting up to about"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the stages start at"), std::string::npos) << r.out;
  const Problem p = loadProblem(d + "/max.yaml");
  ASSERT_GE(p.speeds.size(), 2u);
  const double ratio = SpeedLadderOptions{}.ratio;
  for (size_t k = 1; k < p.speeds.size(); ++k) EXPECT_NEAR(p.speeds[k] / p.speeds[k - 1], ratio, 1e-3);
  EXPECT_TRUE(p.stopAtInfeasible) << "the climb stops where a stage fails";
  EXPECT_NEAR(p.speeds.back(), 3.6, 1e-3) << "the built-in robot's hips allow more than 3.6 m/s";
  // The defaults were set at 1.5 m/s and trot there, so the stages start no lower.
  EXPECT_GE(p.speeds.front(), 1.5);
  EXPECT_EQ(p.scenarios.size(), loadProblem(kSrc + "/problems/trot-3.6.yaml").scenarios.size());
  const auto bad = gaittune::testing::runCli("problem init --robot " + kSrc +
                                             "/models/quadruped.yaml --speed fast -o " + d + "/bad.yaml");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--speed"), std::string::npos) << bad.out;
}
// The top-speed stages start where the scaled defaults trot: on the second quadruped (30 kg, 0.5 m legs) they fall
// at the Froude number they were set for on the built-in robot, so its stages start lower. An unperturbed 10 s trot
// (not one of the ladder's perturbed probes) at the first stage's speed stands, and the rung above it fell.
TEST(ProblemScaling, TopSpeedStagesStartWhereTheScaledDefaultsTrot) {
  const Robot& qb = gaittune::testing::secondRobot();
  const double top = 3.0;
  const SpeedLadder L = speedLadder(qb, ControllerParams{}, StanceMode::OscClosed, top);
  ASSERT_TRUE(L.startTrots) << L.report();
  ASSERT_GE(L.speeds.size(), 2u);
  EXPECT_NEAR(L.speeds.back(), top, 1e-12);
  const double ratio = SpeedLadderOptions{}.ratio;
  for (size_t k = 1; k < L.speeds.size(); ++k) EXPECT_NEAR(L.speeds[k] / L.speeds[k - 1], ratio, 1e-9);
  EXPECT_NEAR(L.fellAt, ratio * L.speeds.front(), 1e-9) << L.report();
  const double froude = L.speeds.front() * L.speeds.front() / (9.81 * robotScale(qb).reach);
  EXPECT_LT(froude, 1.5 * 1.5 / (9.81 * 0.64)) << "the built-in robot's defaults trot at 1.5 m/s";
  const RobotScale sc = robotScale(qb);
  const ControllerParams p = ControllerParams{}.scaledTo(sc.mass, sc.length, sc.height);
  sim::Simulation s(qb.model, qb.config);
  TrotController c(qb.model, qb.config, p, StanceMode::OscClosed, L.speeds.front());
  sim::startRun(s, c, sim::startState(s));
  sim::SimulateOptions opt;
  opt.duration = 10;
  opt.record = false;
  EXPECT_FALSE(sim::simulate(s, c, opt, nullptr).fell);
}

// A robot whose knees cannot retract as fast as the default swing asks (offset_foot: 7.5 rad/s) gets a slower
// retraction as a base value; the template tunes that parameter too, so its bounds are widened to hold the value and
// the problem loads (it did not: "the base parameter value is outside the bounds").
TEST(ProblemScaling, ASlowerRetractionIsInsideTheTunedBounds) {
  const std::string d = gaittune::testing::freshTempDir("slow_knees");
  ASSERT_EQ(gaittune::testing::runCli("robot init " + kSrc + "/models/test/offset_foot.urdf -o " + d + "/r.yaml").code,
            0);
  const auto r = gaittune::testing::runCli("problem init --robot " + d + "/r.yaml --speed 1 -o " + d + "/p.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("too fast"), std::string::npos) << r.out;
  const Problem p = loadProblem(d + "/p.yaml");
  EXPECT_GT(p.base.retractTime, ControllerParams{}.retractTime * robotScale(*p.robot).length)
      << "slower than the default";
  bool tuned = false;
  for (const TunedParam& t : p.params)
    if (t.name == "swing.retract_time") {
      tuned = true;
      EXPECT_GE(p.base.retractTime, t.lo);
      EXPECT_LE(p.base.retractTime, t.hi);
      EXPECT_DOUBLE_EQ(t.initial, p.base.retractTime);
    }
  EXPECT_TRUE(tuned);
}

// The stand pose robot init chooses is one the scaled defaults trot from. The 12 kg calf_end robot's knees range
// over [0.9, 2.7] rad of flexion: standing at the middle of that range (1.8 rad, 0.281 m), the defaults fall at every
// rung of the ladder down to a Froude number of 0.02; at robot init's choice (the middle clamped to 1.5 rad) they
// trot from perturbed starts at 0.45 m/s or faster.
TEST(ProblemScaling, TheStandPoseRobotInitChoosesIsOneTheDefaultsTrotFrom) {
  const std::string d = gaittune::testing::freshTempDir("calf_end_stand");
  const std::string urdf = kSrc + "/models/test/calf_end.urdf";
  ASSERT_EQ(gaittune::testing::runCli("robot init " + urdf + " -o " + d + "/chosen.yaml").code, 0);
  ASSERT_EQ(gaittune::testing::runCli("robot init " + urdf + " --height 0.281 -o " + d + "/crouched.yaml").code, 0);
  const Robot chosen = io::loadRobotYaml(d + "/chosen.yaml");
  for (const auto& L : chosen.config.legs) EXPECT_NEAR(L.flexion(chosen.config.standPose[L.joint[2]]), 1.5, 0.01);
  const SpeedLadder good = speedLadder(chosen, ControllerParams{}, StanceMode::OscClosed, 2.0);
  EXPECT_TRUE(good.startTrots) << good.report();
  EXPECT_GE(good.speeds.front(), 0.45) << good.report();
  const Robot crouched = io::loadRobotYaml(d + "/crouched.yaml");
  for (const auto& L : crouched.config.legs) EXPECT_NEAR(L.flexion(crouched.config.standPose[L.joint[2]]), 1.8, 0.02);
  const SpeedLadder bad = speedLadder(crouched, ControllerParams{}, StanceMode::OscClosed, 2.0);
  EXPECT_FALSE(bad.startTrots) << bad.report();
  // It says how the lowest rung's probe fell: when, and the attitude, height and joints of the fall.
  EXPECT_NE(bad.report().find("perturbed start 1 fell after"), std::string::npos) << bad.report();
  EXPECT_NE(bad.report().find("above the ground"), std::string::npos) << bad.report();
  EXPECT_TRUE(good.lowestFall.empty()) << good.lowestFall;
  // Its legs are offset from the ab/ad axes, and with the stance yaw damping problem init gives such legs the start
  // falls everywhere: the top-speed problem leaves the yaw passive, says so, and its first stage is where it trots.
  ControllerParams damped;
  damped.set("stance.yaw_passive", 0);
  damped.set("stance.k_yaw_rate", 60);
  EXPECT_FALSE(speedLadder(chosen, damped, StanceMode::OscClosed, 2.0).startTrots);
  const auto r =
      gaittune::testing::runCli("problem init --robot " + d + "/chosen.yaml --speed max -o " + d + "/p.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("yaw left passive"), std::string::npos) << r.out;
  const Problem p = loadProblem(d + "/p.yaml");
  EXPECT_TRUE(p.base.yawPassive);
  EXPECT_GE(p.speeds.front(), 0.45);
}
// problem init --envelope: the built-in robot's command envelope (problems/envelope.yaml) with its commands scaled
// by Froude number -- speeds by sqrt(l / 0.64 m), yaw rates by its inverse, l the robot file's leg length -- the
// forward speeds above what the hips' velocity limits allow left out and said, the steering trot as its start.
TEST(ProblemScaling, TheEnvelopeIsTheBuiltInOnesScaledByFroudeNumber) {
  const std::string d = gaittune::testing::freshTempDir("envelope_init");
  const Problem ref = loadProblem(kSrc + "/problems/envelope.yaml");
  auto made = [&](const std::string& robot, const std::string& name) {
    const auto r =
        gaittune::testing::runCli("problem init --robot " + robot + " --envelope -o " + d + "/" + name + ".yaml");
    EXPECT_EQ(r.code, 0) << r.out;
    return std::make_pair(loadProblem(d + "/" + name + ".yaml"), r.out);
  };
  const auto [b, bOut] = made(kSrc + "/models/quadruped_b.yaml", "b");
  const double v = std::sqrt(0.5 / 0.64);  // models/quadruped_b.yaml: leg_length_m 0.5
  ASSERT_EQ(b.stageCount(), ref.stageCount()) << bOut;
  for (int k = 0; k < ref.stageCount(); ++k) {
    EXPECT_NEAR(b.envelope[k].vx, ref.envelope[k].vx * v, 1e-3 * ref.envelope[k].vx) << k;
    EXPECT_NEAR(b.envelope[k].vy, ref.envelope[k].vy * v, 1e-3) << k;
    EXPECT_NEAR(b.envelope[k].wz, ref.envelope[k].wz / v, 1e-3) << k;
    EXPECT_EQ(b.stageBudget(k), ref.stageBudget(k)) << k;
  }
  EXPECT_EQ(b.params.size(), ref.params.size());
  // The start is the steering trot scaled: on the built-in robot itself, the trot problems/envelope.yaml starts from.
  const auto [self, selfOut] = made(kSrc + "/models/quadruped.yaml", "self");
  ASSERT_EQ(self.stageCount(), ref.stageCount()) << selfOut;
  for (const ControllerParams::Spec& s : ControllerParams::specs())
    EXPECT_NEAR(self.base.value(s), ref.base.value(s), 1e-3 * std::abs(ref.base.value(s))) << s.name;
  // offset_foot's hips (7.5 rad/s) allow about 2.4 m/s: the grid keeps the forward speeds up to there.
  const std::string robot = d + "/offset_foot.yaml";
  ASSERT_EQ(gaittune::testing::runCli("robot init " + kSrc + "/models/test/offset_foot.urdf -o " + robot).code, 0);
  const auto [o, oOut] = made(robot, "o");
  const double fastest = trotLimits(io::loadRobotYaml(robot)).fastest;
  EXPECT_NE(oOut.find("left out: above what the hips' velocity limits allow"), std::string::npos) << oOut;
  double top = 0;
  for (const CommandPoint& c : o.envelope) top = std::max(top, c.vx);
  EXPECT_LE(top, fastest);
  EXPECT_LT(o.stageCount(), ref.stageCount());
  // One of --speed and --envelope.
  const auto both =
      gaittune::testing::runCli("problem init --robot " + robot + " --envelope --speed 1 -o " + d + "/both.yaml");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.out.find("--speed"), std::string::npos) << both.out;
  EXPECT_FALSE(std::filesystem::exists(d + "/both.yaml"));
}

}  // namespace
}  // namespace gaittune::tune
