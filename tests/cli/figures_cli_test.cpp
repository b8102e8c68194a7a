// gaittune figures end to end on the hand-set trot at 1.5 m/s (short runs): the paper's Fig. 11 claim that the
// closed-chain OSC without force sensing produces nearly the same forward and vertical ground reaction forces as
// the open-chain OSC with sensed forces (both replicate the passive dynamics), and Fig. 10's direction: the
// lateral weights [2, 2, 1, 1, 3, 1] track roll worse than [10, 10, 1, 1, 1, 1]. Bad input exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli.hpp"
#include "tune/tune_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using gaittune::testing::freshTempDir;
using gaittune::testing::runCli;
using gaittune::tune::testing::kSrc;
using gaittune::tune::testing::readText;

TEST(FiguresCli, ClosedAndOpenChainForcesAgreeAndLateralWeightsTrackRollWorse) {
  const std::string out = freshTempDir("figures") + "/out";
  const auto r = runCli("figures --params " + kSrc + "/problems/params/hand.yaml --speed 1.5 --duration 8 " +
                        "--score-after 4 --no-plots --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"figures.md", "figures.json", "fig10.csv", "fig11.csv"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const auto j = nlohmann::json::parse(readText(out + "/figures.json"));
  // Fig. 11: x and z within 10 % RMS of their peak (the paper: "nearly indistinguishable").
  for (const char* axis : {"x", "z"}) {
    SCOPED_TRACE(axis);
    const double peak = j["fig11"][axis]["peak_n"], rms = j["fig11"][axis]["rms_difference_n"];
    EXPECT_GT(peak, 50) << "a real stance force";
    EXPECT_LT(rms, 0.1 * peak);
  }
  EXPECT_GT(j["fig11"]["stance_steps"].get<int>(), 50) << "a stance of 50 ms or more at 1 kHz";
  // Fig. 10: less weight on roll, larger stance roll errors (the paper: errors of up to 1 deg, against 0.1).
  ASSERT_EQ(j["fig10"].size(), 2u);
  EXPECT_FALSE(j["fig10"][0]["fell"].get<bool>());
  EXPECT_FALSE(j["fig10"][1]["fell"].get<bool>());
  EXPECT_LT(j["fig10"][0]["stance_roll_err_max_deg"].get<double>(), 0.1);
  EXPECT_GT(j["fig10"][1]["stance_roll_err_max_deg"].get<double>(),
            2.2 * j["fig10"][0]["stance_roll_err_max_deg"].get<double>());
}

TEST(FiguresCli, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = freshTempDir("figures_bad");
  auto r = runCli("figures --params " + kSrc + "/problems/params/hand.yaml --out " + dir + "/a");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--speed"), std::string::npos) << r.out;
  r = runCli("figures --params " + kSrc + "/problems/params/hand.yaml --speed 1.5 --duration nan --out " + dir +
             "/b");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--duration"), std::string::npos) << r.out;
  r = runCli("figures " + dir + "/missing/best.yaml");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/a") || fs::exists(dir + "/b") || fs::exists(dir + "/missing/figures"));
}

// README's command table: "exit 3 when a run falls". hand.yaml falls at 3.6 m/s (tests/cli/cycle_cli_test
// uses it as the falling trot); the outputs are still written, with the fall said.
TEST(FiguresCli, AFallingRunExitsThree) {
  const std::string out = freshTempDir("figures_fall") + "/out";
  const auto r = runCli("figures --params " + kSrc + "/problems/params/hand.yaml --speed 3.6 --duration 6 " +
                        "--score-after 3 --no-plots --out " + out);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("fell"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out + "/figures.json"));
}

// docs/control.md "Paper figures": 20 s each, scored after 10 s. The help shows the defaults in force (CLI11 prints
// the option's value), so this fails if either changes without the doc.
TEST(FiguresCli, DefaultsAreTwentySecondsScoredAfterTen) {
  const auto r = runCli("figures --help");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("--duration FLOAT=20 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--score-after FLOAT=10 "), std::string::npos) << r.out;
}

}  // namespace

namespace {
// A one-speed best.yaml records no stage speed (null): figures runs at the speed its problem commands, and measures
// (every cell of Fig. 10 read "not measured" when the runs went at no speed).
TEST(FiguresCli, AOneSpeedBestYamlRunsAtItsProblemsSpeed) {
  const std::string d = freshTempDir("figures_best");
  std::string text = readText(kSrc + "/problems/tiny.yaml");
  for (const auto& [a, b] : {std::pair<std::string, std::string>{"../models/", kSrc + "/models/"},
                             {"params/hand.yaml", kSrc + "/problems/params/hand.yaml"}})
    text.replace(text.find(a), a.size(), b);
  std::ofstream(d + "/tiny.yaml") << text;
  ASSERT_EQ(runCli("tune " + d + "/tiny.yaml --budget 2 --quiet --out " + d + "/study").code, 0);
  const auto r = runCli("figures " + d + "/study/best.yaml --duration 6 --score-after 3 --no-plots");
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.out;  // 3: a run fell (the osc-open one may, on these gains)
  const auto j = nlohmann::json::parse(readText(d + "/study/figures/figures.json"));
  EXPECT_EQ(j["speed_m_s"].get<double>(), 1.0) << "tiny.yaml's walk scenario";
  ASSERT_FALSE(j["fig10"][0]["fell"].get<bool>());
  EXPECT_GT(j["fig10"][0]["vy_peak_to_peak_m_s"].get<double>(), 0);
}
}  // namespace
