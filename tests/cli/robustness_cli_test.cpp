// gaittune robustness end to end: the hand-set trot's limits with --params (exit 0, robustness.json / .md / probe
// CSVs written, every bracket survived below and fell above in the probes themselves), a tuned best.yaml with the
// default folder beside it, and a trot whose nominal falls (exit 3, said plainly). Short runs: 2 s warm-up + 2 s.
// Bad input is in bad_numbers_cli_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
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

TEST(RobustnessCli, HandSetTrotLimitsAreWrittenWithTheirBrackets) {
  const std::string out = freshTempDir("robustness") + "/out";
  const auto r = runCli("robustness --params " + kSrc + "/problems/params/hand.yaml --speed 1.5 --warmup 2 " +
                        "--duration 2 --tolerance 0.2 --kinds rough,uphill --threads 2 --no-plots --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("robustness: rough: limit"), std::string::npos) << "progress per kind\n" << r.out;
  EXPECT_NE(r.out.find("| uphill |"), std::string::npos) << r.out;
  for (const char* f : {"robustness.json", "robustness.md", "probes_rough.csv", "probes_uphill.csv"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const auto j = nlohmann::json::parse(readText(out + "/robustness.json"));
  EXPECT_FALSE(j["nominal_fell"].get<bool>());
  ASSERT_EQ(j["kinds"].size(), 2u);
  EXPECT_EQ(j["kinds"][0]["kind"], "rough");
  EXPECT_EQ(j["kinds"][1]["kind"], "uphill");
  EXPECT_EQ(j["kinds"][1]["unit"], "rad");
  EXPECT_NEAR(j["kinds"][1]["limit_deg"].get<double>(), j["kinds"][1]["limit"].get<double>() * 180 / M_PI, 1e-9);
  for (const auto& k : j["kinds"]) {
    SCOPED_TRACE(k["kind"].get<std::string>());
    EXPECT_GT(k["evaluations"].get<int>(), 2);
    ASSERT_FALSE(k["survived_max"].get<bool>()) << "neither maximum (0.2 m rough ground, 0.5 rad) is survivable";
    const double lo = k["bracket"][0], hi = k["bracket"][1];
    EXPECT_EQ(k["limit"].get<double>(), lo);
    bool survivedLo = false, fellHi = false;
    for (const auto& p : k["sides"][0]["probes"]) {
      if (p["value"].get<double>() == lo && p["survived"].get<bool>()) survivedLo = true;
      if (p["value"].get<double>() == hi && !p["survived"].get<bool>()) fellHi = true;
    }
    EXPECT_TRUE(survivedLo && fellHi) << k.dump();
  }
}

TEST(RobustnessCli, BestYamlDefaultsBesideItAndANominalThatFallsExitsThree) {
  const std::string dir = freshTempDir("robustness_best");
  // The tiny problem tuned for two evaluations (1 m/s, 0.5 s warm-up).
  gaittune::tune::testing::writeText(
      dir + "/tiny.yaml", gaittune::tune::testing::tinyProblemText({{"max_evaluations: 6", "max_evaluations: 2"}}));
  ASSERT_EQ(runCli("tune " + dir + "/tiny.yaml --out " + dir + "/study --quiet --threads 1").code, 0);
  const auto r =
      runCli("robustness " + dir + "/study/best.yaml --duration 1 --tolerance 0.5 --kinds heavier " + "--no-plots");
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.out;
  EXPECT_TRUE(fs::exists(dir + "/study/robustness/robustness.json")) << r.out;

  const std::string out = dir + "/lateral";
  // The 3.6 m/s tuning problems' start, the hand-set trot, falls at 3.6 m/s within about 4 s.
  const auto f = runCli("robustness --params " + kSrc + "/problems/params/hand.yaml --speed 3.6 " +
                        "--warmup 2 --duration 4 --out " + out);
  EXPECT_EQ(f.code, 3) << f.out;
  EXPECT_NE(f.out.find("the nominal trot (no disturbance) falls"), std::string::npos) << f.out;
  const auto j = nlohmann::json::parse(readText(out + "/robustness.json"));
  EXPECT_TRUE(j["nominal_fell"].get<bool>());
}

}  // namespace
