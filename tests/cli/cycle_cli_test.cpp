// gaittune cycle end to end: a trot gives its multipliers, JSON and plots, exit 0 when they are inside the unit
// circle and 3 otherwise; a parameter set that falls says clearly that there is no stable cycle (exit 3); bad
// input exits 2; --quick reports the tuning's cycle score.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"

using gaittune::testing::freshTempDir;
using gaittune::testing::runCli;
namespace fs = std::filesystem;
const std::string kSrc = GAITTUNE_SOURCE_DIR;

TEST(CliCycle, TrotReportsMultipliersAndTheVerdictDecidesTheExitCode) {
  const std::string d = freshTempDir("cycle_stable");
  const auto r = runCli("cycle --params " + kSrc + "/problems/params/hand.yaml --model " + kSrc +
                            "/models/quadruped.urdf --speed 1.5 --json --out " + d,
                        false);
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["cycle"].get<bool>()) << j["verdict"];
  EXPECT_EQ(r.code, j["stable"].get<bool>() ? 0 : 3);
  // The hand-set trot with the default phase logic is a stable cycle (tests/cycle: the analysis in detail).
  EXPECT_EQ(r.code, 0) << j["verdict"];
  const double m = j["max_multiplier_magnitude"].get<double>();
  EXPECT_GT(m, 0.0);
  EXPECT_EQ(j["stable"].get<bool>(), m < 1);
  EXPECT_DOUBLE_EQ(j["multipliers"][0]["magnitude"].get<double>(), m);
  EXPECT_LT(j["jacobian_step_check"]["relative_difference"].get<double>(), 0.05);
  if (j["reproduces"].get<bool>()) {
    EXPECT_TRUE(j["stable"].get<bool>());
  }
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(d + "/cycle.json")), j);
  for (const char* f : {"multipliers.csv", "decay.csv", "orbit.csv", "jacobian_scaled.csv"})
    EXPECT_TRUE(fs::exists(d + "/" + f)) << f;
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    for (const char* f : {"multipliers.png", "decay.png", "orbit.png"}) EXPECT_TRUE(fs::exists(d + "/" + f)) << f;
  }
  // The plain first line, and the multiplier plot's axes holding every multiplier and the unit circle.
  const std::string headline = j["headline"].get<std::string>();
  EXPECT_EQ(headline.rfind("stable: a push that changes the stride dies out by a factor ", 0), 0u) << headline;
  EXPECT_EQ(headline.find("nan"), std::string::npos) << headline;
  std::ifstream script(d + "/multipliers.png.gnuplot");
  double h = NAN;
  for (std::string line; std::getline(script, line);)
    if (line.rfind("set xrange [", 0) == 0) h = std::stod(line.substr(line.find(':') + 1));
  EXPECT_GE(h, 1.2);
  for (const auto& x : j["multipliers"]) EXPECT_GT(h, x["magnitude"].get<double>());
}

TEST(CliCycle, FallingParametersHaveNoStableCycle) {
  const std::string d = freshTempDir("cycle_fall");
  const auto r = runCli("cycle --params " + kSrc + "/problems/params/hand.yaml --model " + kSrc +
                        "/models/quadruped.urdf --speed 3.6 --out " + d);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("no stable cycle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fell"), std::string::npos) << r.out;
  // The plain first line says it, and what to try; nothing unmeasured is printed as nan.
  EXPECT_NE(r.out.find("cycle: not a stable cycle: the trot fell"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; try a lower speed"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(std::ifstream(d + "/cycle.json"));
  EXPECT_FALSE(j["cycle"].get<bool>());
  EXPECT_TRUE(j["max_multiplier_magnitude"].is_null());
}

TEST(CliCycle, BadInputNamesTheFile) {
  const auto r = runCli("cycle --params /nonexistent/params.yaml --speed 1 --out " + freshTempDir("cycle_bad"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/params.yaml"), std::string::npos) << r.out;
  const auto r2 = runCli("cycle --params " + kSrc + "/problems/params/hand.yaml --speed 1");
  EXPECT_EQ(r2.code, 2) << r2.out;
  EXPECT_NE(r2.out.find("--out"), std::string::npos) << r2.out;
}

// --quick is the tuning's quick analysis: rho_first / rho over the first / last window of strides from the settled
// point, the cycle score (max |lambda| if converging, else the band formula of rho, > 1), exit 0 iff converging
// with max |lambda| < 1.
TEST(CliCycle, QuickReportsTheCycleScoreAndRho) {
  const std::string d = freshTempDir("cycle_quick");
  const auto r = runCli("cycle --quick --params " + kSrc + "/problems/params/hand.yaml --model " + kSrc +
                            "/models/quadruped.urdf --speed 1.5 --json --out " + d,
                        false);
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["cycle"].get<bool>()) << j["verdict"];
  EXPECT_TRUE(j["quick"].get<bool>());
  const auto& si = j["settled_iterates"];
  EXPECT_GT(si["strides"].get<int>(), si["window"].get<int>());
  const double rho = si["rho"].get<double>(), rhoFirst = si["rho_first"].get<double>();
  const double rhoMid = si["rho_mid"].get<double>(), half = std::sqrt(si["contraction"].get<double>());
  const bool converging = si["converging"].get<bool>();
  EXPECT_EQ(converging, rho <= si["periodic_tolerance_scaled"].get<double>() ||
                            (rhoMid <= half * rhoFirst && rho <= half * rhoMid));
  const double m = j["max_multiplier_magnitude"].get<double>(), score = j["cycle_score"].get<double>();
  if (converging) {
    EXPECT_EQ(score, m);
  } else {
    EXPECT_NEAR(score, 1 + 0.25 * std::log10(1 + rho / 0.01), 1e-12);
    EXPECT_GT(score, 1.0);
  }
  EXPECT_EQ(j["stable"].get<bool>(), converging && m < 1);
  EXPECT_EQ(r.code, j["stable"].get<bool>() ? 0 : 3);
  EXPECT_FALSE(j.contains("jacobian_step_check"));  // quick: nothing else
}

// docs/cycle.md: the Floquet Jacobian's step is h_i = 1e-3 s_i by default (`--step-fraction`); the help shows the
// default in force.
TEST(CliCycle, DefaultStepFractionIsOneThousandth) {
  const auto r = runCli("cycle --help");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("--step-fraction FLOAT=0.001 "), std::string::npos) << r.out;
}
