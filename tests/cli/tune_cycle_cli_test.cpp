// The limit-cycle multiplier as a tuning objective term and constraint through the CLI, which hands the tuner
// the cycle layer's scorer: the term lands in best.yaml (finite, positive; below the largest allowed bound, 10, the
// point stays feasible), and an unreachable bound on the multiplier makes every point infeasible.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "support/cli.hpp"

using gaittune::testing::freshTempDir;
using gaittune::testing::runCli;
const std::string kSrc = GAITTUNE_SOURCE_DIR;

namespace {
// The hand-set trot (the defaults) tuned at `speed`, its forward-speed feedback the one value tuned.
std::string problem(const std::string& name, double maxMultiplier, const std::string& speed = "1.5") {
  return "name: " + name + "\nmodel: " + kSrc + "/models/quadruped.urdf\ncontroller: osc-closed\nbase_params: " + kSrc +
         "/problems/params/hand.yaml"
         "\nparameters:\n  - {name: step.k_vx, bounds: [0.0, 0.3]}\n"
         "scenarios:\n  - {name: walk, speed_m_s: " + speed + ", duration_s: 5, warmup_s: 2, perturb_seeds: [0]}\n"
         "objective: {survival: 100, speed_error: 10, limit_cycle: 1}\nconstraints: {max_multiplier: " +
         std::to_string(maxMultiplier) + "}\noptimizer: {algorithm: LN_SBPLX, max_evaluations: 2, initial_step: 0.1}\n";
}
}  // namespace

TEST(CliTuneCycle, MultiplierIsAnObjectiveTermAndAConstraint) {
  const std::string d = freshTempDir("tune_cycle");
  std::ofstream(d + "/ok.yaml") << problem("cyc-ok", 10.0);
  const auto r = runCli("tune --quiet " + d + "/ok.yaml --out " + d + "/ok --threads 1");
  ASSERT_EQ(r.code, 0) << r.out;
  const YAML::Node best = YAML::LoadFile(d + "/ok/best.yaml");
  const double m = best["stages"][0]["terms"]["limit_cycle"].as<double>();
  EXPECT_TRUE(std::isfinite(m));
  EXPECT_GT(m, 0.0);
  EXPECT_TRUE(best["stages"][0]["feasible"].as<bool>());
  // hand.yaml at 1.5 m/s is a stable cycle (tests/cycle), and tune says so in words.
  EXPECT_LT(m, 1.0);
  EXPECT_NE(r.out.find("cycle: stable period-1 cycle, max |lambda| "), std::string::npos) << r.out;

  std::ofstream(d + "/strict.yaml") << problem("cyc-strict", 0.01);
  const auto r2 = runCli("tune --quiet " + d + "/strict.yaml --out " + d + "/strict --threads 1");
  ASSERT_EQ(r2.code, 3) << "an infeasible best is a negative verdict\n" << r2.out;
  EXPECT_NE(r2.out.find("the best is INFEASIBLE"), std::string::npos) << r2.out;
  EXPECT_NE(r2.out.find("not the stable limit cycle the problem asks for"), std::string::npos) << r2.out;
  const YAML::Node b2 = YAML::LoadFile(d + "/strict/best.yaml");
  EXPECT_FALSE(b2["stages"][0]["feasible"].as<bool>());
}

// The hand-set trot at 2 m/s wanders in a band (its strides do not settle, docs/cycle.md): tune's last words say no
// stable cycle was found and what to try, and it exits 3.
TEST(CliTuneCycle, NoStableCycleIsSaidInWords) {
  const std::string d = freshTempDir("tune_cycle_none");
  std::ofstream(d + "/grid.yaml") << problem("cyc-grid", 1.0, "2.0");
  const auto r = runCli("tune --quiet " + d + "/grid.yaml --out " + d + "/grid --threads 1");
  ASSERT_EQ(r.code, 3) << r.out;
  const YAML::Node best = YAML::LoadFile(d + "/grid/best.yaml");
  EXPECT_GT(best["stages"][0]["terms"]["limit_cycle"].as<double>(), 1.0);
  EXPECT_FALSE(best["stages"][0]["feasible"].as<bool>());
  EXPECT_NE(r.out.find("cycle: NO stable cycle found"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gaittune cycle " + d + "/grid/best.yaml"), std::string::npos) << r.out;
}

// A schedule whose lower stage is a stable cycle and whose upper one is not (the hand-set trot at 1.5 and 2 m/s):
// tune says which speeds made it, exits 3, and best.yaml marks each stage. With stop_at_infeasible the climb ends
// there: the 2.5 m/s stage above is not tuned, and best.yaml holds the two stages that were.
TEST(CliTuneCycle, AScheduleSaysWhichStagesAreFeasible) {
  const std::string d = freshTempDir("tune_cycle_schedule");
  std::string p = problem("cyc-schedule", 1.0);
  p.replace(p.find("speed_m_s: 1.5, "), std::string("speed_m_s: 1.5, ").size(), "");
  p.replace(p.find("scenarios:"), std::string("scenarios:").size(), "speeds: [1.5, 2.0, 2.5]\nstop_at_infeasible: true\nscenarios:");
  std::ofstream(d + "/schedule.yaml") << p;
  const auto r = runCli("tune --quiet " + d + "/schedule.yaml --out " + d + "/schedule --threads 1");
  ASSERT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("feasible at 1.5 m/s; INFEASIBLE at 2 m/s; not tuned: 2.5 m/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not tuned (stop_at_infeasible: stage 1 ended infeasible): 2.5 m/s"), std::string::npos) << r.out;
  std::ifstream sm(d + "/schedule/summary.md");
  const std::string summary((std::istreambuf_iterator<char>(sm)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("**not tuned**: 2.5 m/s"), std::string::npos) << summary;
  const YAML::Node best = YAML::LoadFile(d + "/schedule/best.yaml");
  EXPECT_TRUE(best["stages"][0]["feasible"].as<bool>());
  EXPECT_FALSE(best["stages"][1]["feasible"].as<bool>());
  EXPECT_EQ(best["stages"].size(), 2u);
}
