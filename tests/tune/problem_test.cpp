// Problem files: the committed ones load; each malformed field gives an InputError naming the file, the field
// and what was expected.
#include "gaittune/tune/problem.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/tune/evaluate.hpp"
#include "tune_test_support.hpp"

namespace gaittune::tune {
namespace {

using namespace gaittune::tune::testing;

TEST(Problem, CommittedProblemsLoad) {
  for (const char* f : {"tiny.yaml", "trot-3.6.yaml", "trot-2.yaml", "trot-3.6-hip.yaml", "schedule.yaml",
                        "farm-64.yaml", "steer-2.yaml", "drive-courses.yaml", "envelope.yaml"}) {
    SCOPED_TRACE(f);
    const Problem p = loadProblem(kSrc + "/problems/" + f);
    EXPECT_FALSE(p.params.empty());
    EXPECT_FALSE(p.scenarios.empty());
    for (const auto& t : p.params) {
      EXPECT_LT(t.lo, t.hi);
      EXPECT_GE(t.initial, t.lo);
      EXPECT_LE(t.initial, t.hi);
    }
  }
}

// The built-in envelope is the one the steering work set out to tune: v_x 0.5 ... 4.75 m/s (Palmer & Orin's
// simulated top speed), v_y +-0.5 m/s, omega_z +-1 rad/s, every combination once, each scored by its cycle.
TEST(Problem, TheBuiltInEnvelopeSpansTheSteeringCommands) {
  const Problem p = loadProblem(kSrc + "/problems/envelope.yaml");
  ASSERT_EQ(p.stageCount(), 63);
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  for (const CommandPoint& c : p.envelope) {
    const double v[3] = {c.vx, c.vy, c.wz};
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
  }
  EXPECT_EQ(lo[0], 0.5);
  EXPECT_EQ(hi[0], 4.75);
  EXPECT_EQ(lo[1], -0.5);
  EXPECT_EQ(hi[1], 0.5);
  EXPECT_EQ(lo[2], -1);
  EXPECT_EQ(hi[2], 1);
  EXPECT_TRUE(wantsCycle(p));
  EXPECT_EQ(p.constraints.maxMultiplier, 1);
  // The straight chain the others warm-start from gets its straight_budget; the rest the optimizer's budget.
  for (int k = 0; k < p.stageCount(); ++k) {
    const bool straight = p.envelope[k].vy == 0 && p.envelope[k].wz == 0;
    EXPECT_EQ(p.stageBudget(k), p.optimizer.maxEvaluations * (straight ? p.straightBudget : 1)) << k;
  }
  EXPECT_GT(p.straightBudget, 1);
}

// docs/throughput.md measures the MPI farm on it as "64 runs per evaluation": 4 speeds x 4 disturbances x 4 seeds.
TEST(Problem, FarmProblemHasSixtyFourRunsPerEvaluation) {
  const Problem p = loadProblem(kSrc + "/problems/farm-64.yaml");
  ASSERT_EQ(p.stageCount(), 1);
  size_t runs = 0, pushed = 0;
  std::set<double> speeds;
  for (const Scenario& sc : p.stageScenarios(0)) {
    runs += sc.seeds.size();
    pushed += sc.pushes.empty() ? 0 : 1;
    speeds.insert(sc.speed);
  }
  EXPECT_EQ(runs, 64u);
  EXPECT_EQ(speeds.size(), 4u);
  EXPECT_EQ(pushed, 12u);  // three pushed scenarios per speed, one calm
}

// An envelope's stages: every point of the grid once; the straight points (v_y, omega_z nearest zero) first, in
// rising v_x, each from the one below; then each v_x's other points, each from that v_x's straight point, nearer
// ones first; each stage's scenarios commanded at its point.
TEST(Problem, AnEnvelopeTunesEveryGridPointOnceFromItsStraightNeighbour) {
  const Problem p = parseProblem(
      tinyProblemText(
          {{"    speed_m_s: 1.0\n", ""},
           {"scenarios:", "envelope: {vx_m_s: [1, 2], vy_m_s: [-0.3, 0, 0.3], wz_rad_s: [0, 0.5]}\nscenarios:"}}),
      "/tmp/x/tiny.yaml");
  ASSERT_EQ(p.stageCount(), 12);
  ASSERT_EQ(p.warmFrom.size(), 12u);
  std::set<std::vector<double>> seen;
  for (int k = 0; k < 12; ++k) {
    const CommandPoint& c = p.envelope[k];
    EXPECT_TRUE(seen.insert({c.vx, c.vy, c.wz}).second) << k;
    const std::vector<Scenario> sc = p.stageScenarios(k);
    EXPECT_EQ(sc[0].speed, c.vx);
    EXPECT_EQ(sc[0].lateralSpeed, c.vy);
    EXPECT_EQ(sc[0].yawRate, c.wz);
    EXPECT_EQ(p.stageSpeed(k), c.vx);
  }
  EXPECT_EQ(seen.size(), 12u);
  // The straight points first, rising, each from the one below.
  EXPECT_EQ(p.envelope[0].vx, 1);
  EXPECT_EQ(p.envelope[1].vx, 2);
  EXPECT_EQ(p.warmFrom[0], std::vector<int>{});
  EXPECT_EQ(p.warmFrom[1], std::vector<int>{0});
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(p.envelope[k].vy == 0 && p.envelope[k].wz == 0) << k;
  // The rest from their speed's straight point, one axis away before two; at 2 m/s, else from their own steering
  // command at 1 m/s, tuned before.
  double lastDistance[2] = {0, 0};
  for (int k = 2; k < 12; ++k) {
    const CommandPoint& c = p.envelope[k];
    const std::vector<int>& from = p.warmFrom[k];
    ASSERT_EQ(from.size(), c.vx == 1 ? 1u : 2u) << k;
    ASSERT_TRUE(from[0] == 0 || from[0] == 1) << k;
    EXPECT_EQ(p.envelope[from[0]].vx, c.vx) << k;
    if (from.size() == 2) {
      ASSERT_LT(from[1], k);
      EXPECT_EQ(p.envelope[from[1]], (CommandPoint{1, c.vy, c.wz})) << k;
    }
    const double d = std::abs(c.vy) / 0.3 + std::abs(c.wz) / 0.5;
    EXPECT_GE(d, lastDistance[from[0]]) << k;
    lastDistance[from[0]] = d;
  }
}

TEST(Problem, TinyFieldsAsWritten) {
  const Problem p = parseProblem(tinyProblemText(), "/tmp/x/tiny.yaml");
  EXPECT_EQ(p.name, "tiny");
  ASSERT_EQ(p.params.size(), 2u);
  EXPECT_EQ(p.params[0].name, "stance.k_roll");
  EXPECT_EQ(p.params[0].scale, Scale::Log);
  EXPECT_EQ(p.params[0].initial, ControllerParams::load(kSrc + "/problems/params/hand.yaml").kRoll);  // the base file
  EXPECT_EQ(p.params[1].initial, 0.1);
  ASSERT_EQ(p.scenarios.size(), 1u);
  EXPECT_EQ(p.scenarios[0].seeds, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(p.optimizer.maxEvaluations, 6);
  EXPECT_EQ(p.weights.speedError, 10);
  EXPECT_EQ(p.weights.yaw, 0) << "terms not listed under objective are off";
}

struct Bad {
  const char* what;
  std::string from, to;
  std::string field, expected;  // substrings of the message
};

class Malformed : public ::testing::TestWithParam<Bad> {};

TEST_P(Malformed, NamesFileFieldAndExpectation) {
  const Bad& b = GetParam();
  const std::string text = tinyProblemText({{b.from, b.to}});
  ASSERT_NE(text, tinyProblemText()) << "the substitution must change the file";
  try {
    parseProblem(text, "/tmp/bad/problem.yaml");
    FAIL() << "accepted: " << b.what;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.file(), "/tmp/bad/problem.yaml");
    EXPECT_NE(m.find(b.field), std::string::npos) << m;
    EXPECT_NE(m.find(b.expected), std::string::npos) << m;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fields, Malformed,
    ::testing::Values(
        Bad{"unknown top-level key", "name: tiny", "name: tiny\nbudget: 3", "budget", "a known key"},
        Bad{"unknown parameter", "name: step.k_vx", "name: step.k_vz", "parameters[1].name",
            "controller parameter name"},
        Bad{"bounds outside the parameter's own", "bounds: [0.0, 0.3]", "bounds: [0.0, 0.9]", "parameters[1].bounds[1]",
            "[0, 0.5]"},
        Bad{"bad scale", "scale: log", "scale: logarithmic", "parameters[0].scale", "linear or log"},
        Bad{"log with a zero bound", "bounds: [0.0, 0.3]\n", "bounds: [0.0, 0.3]\n    scale: log\n",
            "parameters[1].bounds", "> 0 for scale: log"},
        Bad{"initial outside bounds", "initial: 0.1", "initial: 0.5", "parameters[1].initial", "within bounds"},
        Bad{"missing duration", "    duration_s: 1.5\n", "", "scenarios[0].duration_s", "duration"},
        Bad{"warm-up not shorter than the run", "warmup_s: 0.5", "warmup_s: 2", "scenarios[0].warmup_s",
            "shorter than duration_s"},
        Bad{"not a number", "speed_m_s: 1.0", "speed_m_s: fast", "scenarios[0].speed_m_s", "a number"},
        Bad{"unknown scenario key", "duration_s: 1.5", "duration_s: 1.5\n    gravity: 3", "scenarios[0].gravity",
            "a known key"},
        Bad{"lateral command out of range", "speed_m_s: 1.0", "speed_m_s: 1.0\n    lateral_speed_m_s: 3",
            "scenarios[0].lateral_speed_m_s", "[-2, 2]"},
        Bad{"course beside a speed", "speed_m_s: 1.0", "speed_m_s: 1.0\n    commands: course.yaml",
            "scenarios[0].speed_m_s", "the course gives the speeds"},
        Bad{"missing course", "speed_m_s: 1.0", "commands: no-such-course.yaml", "scenarios[0].commands",
            "a course file"},
        Bad{"bad terrain", "speed_m_s: 1.0", "speed_m_s: 1.0\n    terrain: lava", "scenarios[0].terrain", "flat"},
        Bad{"unknown objective term", "tof_height: 1", "tof_height: 1\n  elegance: 3", "objective.elegance",
            "survival"},
        Bad{"negative weight", "roll_pitch: 1", "roll_pitch: -1", "objective.roll_pitch", "a weight >= 0"},
        Bad{"unknown algorithm", "algorithm: LN_SBPLX", "algorithm: LN_MAGIC", "optimizer.algorithm", "GN_CRS2_LM"},
        Bad{"zero budget", "max_evaluations: 6", "max_evaluations: 0", "optimizer.max_evaluations", "[1, 1000000]"},
        Bad{"more starts than evaluations", "seed: 3", "seed: 3\n  starts: 7", "optimizer.starts",
            "at most max_evaluations (6) starts"},
        Bad{"zero starts", "seed: 3", "seed: 3\n  starts: 0", "optimizer.starts", "[1, 1000]"},
        Bad{"start spread beyond the box", "seed: 3", "seed: 3\n  start_spread: 1.5", "optimizer.start_spread",
            "half-width"},
        Bad{"budget split mismatch", "algorithm: LN_SBPLX", "algorithm: [GN_CRS2_LM, LN_SBPLX]\n  budget_split: [1.0]",
            "optimizer.budget_split", "one fraction per algorithm"},
        Bad{"controller without parameters", "controller: osc-closed", "controller: stand", "controller",
            "osc-closed, osc-open or hip-torque"},
        Bad{"missing model", "quadruped.urdf", "nothing.urdf", "model", "an existing URDF"},
        Bad{"bad aggregation", "name: tiny", "name: tiny\naggregation: median", "aggregation", "mean or worst"},
        Bad{"speed with a schedule", "name: tiny", "name: tiny\nspeeds: [1.0, 2.0]", "scenarios[0].speed_m_s",
            "gain schedule"},
        Bad{"climb without a schedule", "name: tiny", "name: tiny\nstop_at_infeasible: true", "stop_at_infeasible",
            "speeds:"},
        Bad{"zero straight budget", "name: tiny", "name: tiny\nenvelope: {vx_m_s: [1, 2], straight_budget: 0}",
            "envelope.straight_budget", "[1, 20]"},
        Bad{"not YAML", "name: tiny", "name: [tiny", "", "valid YAML"}),
    [](const auto& i) {
      std::string n = i.param.what;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(Problem, BaseParameterFileErrorsNameThatFile) {
  const std::string d = freshDir("badbase");
  writeText(d + "/base.yaml", "step:\n  k_vx: 7\n");
  const std::string text = tinyProblemText({{kSrc + "/problems/params/hand.yaml", d + "/base.yaml"}});
  try {
    parseProblem(text, d + "/p.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), d + "/base.yaml");
    EXPECT_EQ(e.field(), "step.k_vx");
  }
}

// Issue 14: a problem file copied elsewhere without its model must say where the model path led and that it is
// relative to the problem file; with the model put where that says, the same file loads (from any working
// directory: the path is never relative to the current one).
TEST(Problem, CopiedProblemNamesTheResolvedModelPathRelativeToTheProblemFile) {
  namespace fs = std::filesystem;
  const std::string d = freshDir("copied");
  fs::create_directories(d + "/work/params");
  fs::copy_file(kSrc + "/problems/tiny.yaml", d + "/work/tiny.yaml");
  fs::copy_file(kSrc + "/problems/params/hand.yaml", d + "/work/params/hand.yaml");
  const std::string resolved = d + "/models/quadruped.urdf";  // tiny.yaml says ../models/quadruped.urdf
  try {
    loadProblem(d + "/work/tiny.yaml");
    FAIL() << "a problem whose model is missing loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), d + "/work/tiny.yaml");
    EXPECT_EQ(e.field(), "model");
    const std::string what = e.what();
    EXPECT_NE(what.find("'../models/quadruped.urdf'"), std::string::npos) << what;
    EXPECT_NE(what.find("relative to the problem file's folder " + d + "/work"), std::string::npos) << what;
    EXPECT_NE(what.find(resolved), std::string::npos) << what;
  }
  fs::create_directories(d + "/models");
  fs::copy_file(kSrc + "/models/quadruped.urdf", resolved);
  fs::copy_file(kSrc + "/models/quadruped.yaml", d + "/models/quadruped.yaml");
  const Problem p = loadProblem(d + "/work/tiny.yaml");
  EXPECT_EQ(p.model, resolved);
  EXPECT_EQ(p.baseParamsFile, d + "/work/params/hand.yaml");
}

TEST(Problem, HashChangesWithTheText) {
  EXPECT_EQ(textHash("abc"), textHash("abc"));
  EXPECT_NE(textHash("abc"), textHash("abd"));
  EXPECT_EQ(textHash(""), "cbf29ce484222325");  // the FNV-1a 64 offset basis: nothing hashed
}

// The docs describe the committed problems by their figures (problems/README.md's file table and "Robust by
// default" table, README.md's main job): the test holds the files to those figures, so that editing a problem
// without its documentation fails here instead of leaving the docs behind.
TEST(Problem, CommittedProblemsAreWhatTheDocsSay) {
  auto runs = [](const Problem& p) {
    size_t n = 0;
    for (const Scenario& sc : p.stageScenarios(0)) n += sc.seeds.size();
    return n;
  };
  {
    const Problem p = loadProblem(kSrc + "/problems/trot-2.yaml");
    EXPECT_EQ(p.params.size(), 25u);
    EXPECT_EQ(p.optimizer.algorithms, std::vector<std::string>{"ES_ONE_PLUS_ONE"});
    EXPECT_EQ(p.optimizer.maxEvaluations, 300);
    EXPECT_EQ(std::filesystem::path(p.baseParamsFile).filename(), "trot-3.6.yaml");
    EXPECT_EQ(runs(p), 4u);
    ASSERT_EQ(p.scenarios.size(), 1u);
    EXPECT_EQ(p.scenarios[0].speed, 2.0);
  }
  {
    const Problem p = loadProblem(kSrc + "/problems/tiny.yaml");
    EXPECT_EQ(p.params.size(), 2u);
    EXPECT_EQ(runs(p), 2u);
    EXPECT_EQ(p.scenarios[0].duration, 1.5);
    EXPECT_EQ(p.optimizer.maxEvaluations, 6);
  }
  {
    const Problem p = loadProblem(kSrc + "/problems/schedule.yaml");
    EXPECT_EQ(p.speeds, (std::vector<double>{1.0, 2.0, 3.0}));
  }
  // README: "every default problem scores the cycle (limit_cycle, max_multiplier: 1)".
  for (const char* f : {"trot-2.yaml", "trot-3.6.yaml", "trot-3.6-hip.yaml", "schedule.yaml"}) {
    SCOPED_TRACE(f);
    const Problem p = loadProblem(kSrc + "/problems/" + f);
    EXPECT_GT(p.weights.limitCycle, 0);
    EXPECT_EQ(p.constraints.maxMultiplier, 1);
    EXPECT_TRUE(p.constraints.mustNotFall);
  }
  // trot-3.6 and its hip-torque twin: 25 parameters and 300 evaluations of the (1+1)-ES, four perturbed cruise
  // runs and the ten disturbances of problems/README.md "Robust by default", each after a 6 s warm-up: 14 runs.
  for (const char* f : {"trot-3.6.yaml", "trot-3.6-hip.yaml"}) {
    SCOPED_TRACE(f);
    const Problem p = loadProblem(kSrc + "/problems/" + f);
    EXPECT_EQ(p.optimizer.algorithms, std::vector<std::string>{"ES_ONE_PLUS_ONE"});
    EXPECT_EQ(p.params.size(), 25u);
    EXPECT_EQ(p.optimizer.maxEvaluations, 300);
    EXPECT_EQ(runs(p), 14u);
    std::map<std::string, const Scenario*> by;
    for (const Scenario& sc : p.scenarios) {
      by[sc.name] = &sc;
      EXPECT_EQ(sc.speed, 3.6);
      EXPECT_EQ(sc.warmup, 6);
    }
    ASSERT_EQ(by.size(), 11u);
    EXPECT_EQ(by.at("cruise")->seeds.size(), 4u);
    const std::map<std::string, std::pair<double, Vec3>> pushes{{"push-left", {8, Vec3(0, 150, 0)}},
                                                                {"push-right", {8.13, Vec3(0, -150, 0)}},
                                                                {"push-back", {8, Vec3(-150, 0, 0)}},
                                                                {"push-forward", {8.13, Vec3(150, 0, 0)}}};
    for (const auto& [name, push] : pushes) {
      SCOPED_TRACE(name);
      ASSERT_EQ(by.at(name)->pushes.size(), 1u);
      const sim::Push& u = by.at(name)->pushes[0];
      EXPECT_EQ(u.time, push.first);
      EXPECT_EQ(u.duration, 0.1);
      EXPECT_EQ(u.force_W, push.second);
    }
    EXPECT_EQ(by.at("payload")->massScale, 1.15);
    EXPECT_EQ(by.at("lighter")->massScale, 0.9);
    EXPECT_EQ(by.at("wet")->frictionScale, 0.7);
    EXPECT_EQ(by.at("uphill")->terrain, "slope:0.01");
    EXPECT_EQ(by.at("downhill")->terrain, "slope:-0.01");
    EXPECT_EQ(by.at("rough")->terrain, "noise:0.01:0.3:7");
  }
  // trot-3.6 and its twin land the feet at rest (the defaults), weigh the speed 300 and the tracking 20
  // (problems/README.md "The default search").
  for (const char* f : {"trot-3.6.yaml", "trot-3.6-hip.yaml"}) {
    SCOPED_TRACE(f);
    const Problem p = loadProblem(kSrc + "/problems/" + f);
    EXPECT_EQ(p.base.retraction, 1);
    EXPECT_EQ(p.base.iVxMax, 1.2);
    EXPECT_EQ(p.weights.speedError, 300);
    EXPECT_EQ(p.weights.rollPitch, 20);
    bool split = false, clamp = false;
    for (const auto& t : p.params) split |= t.name == "step.td_length_split", clamp |= t.name == "step.i_vx_max";
    EXPECT_TRUE(split);
    EXPECT_FALSE(clamp);
  }
  EXPECT_EQ(loadProblem(kSrc + "/problems/trot-3.6.yaml").controller, "osc-closed");
  EXPECT_EQ(loadProblem(kSrc + "/problems/trot-3.6-hip.yaml").controller, "hip-torque");
  // farm-64: "64 runs of 6 s per evaluation" (the count is FarmProblemHasSixtyFourRunsPerEvaluation's).
  for (const Scenario& sc : loadProblem(kSrc + "/problems/farm-64.yaml").scenarios) EXPECT_EQ(sc.duration, 6);
}

// problems/README.md's schema: warmup_s "default min(3, duration/3)"; the simulation block's defaults (dt 1 ms, 30
// solver iterations, soft contact 3e5 N/m and 5e3 N s/m, friction 0.75 / 0.6; also docs/simulation.md "Contact").
TEST(Problem, DocumentedDefaults) {
  const std::string cut = "    duration_s: 1.5\n    warmup_s: 0.5\n";
  for (const auto& [duration, warmup] : {std::pair{"12", 3.0}, std::pair{"6", 2.0}}) {
    const std::string text = tinyProblemText({{cut, std::string("    duration_s: ") + duration + "\n"}});
    ASSERT_NE(text, tinyProblemText()) << "the substitution must change the file";
    EXPECT_EQ(parseProblem(text, "/tmp/x/tiny.yaml").scenarios[0].warmup, warmup) << duration << " s";
  }
  const Problem p = parseProblem(tinyProblemText(), "/tmp/x/tiny.yaml");
  EXPECT_EQ(p.controlRate, 1000);
  EXPECT_EQ(p.simOptions.dt, 0.001);
  EXPECT_EQ(p.simOptions.solverIterations, 30);
  EXPECT_EQ(p.simOptions.contactStiffness, 3e5);
  EXPECT_EQ(p.simOptions.contactDamping, 5e3);
  EXPECT_EQ(p.simOptions.frictionStatic, 0.75);
  EXPECT_EQ(p.simOptions.frictionKinetic, 0.6);
}

}  // namespace
}  // namespace gaittune::tune
