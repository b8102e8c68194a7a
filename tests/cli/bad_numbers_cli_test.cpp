// Bad numbers on the command line and in a best.yaml, as a user would type or edit them: every numeric option of
// every verb refuses NaN, infinities, negative and out-of-range values with exit code 2 naming the option, before
// anything is read, simulated or written; a best.yaml with a non-finite or tampered field exits 2 naming the file
// and the field. Every file that existed before is unchanged afterwards, and no output folder appears.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "support/cli.hpp"
#include "tune/tune_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using gaittune::testing::freshTempDir;
using gaittune::testing::runCli;
using gaittune::testing::snapshot;

// A small tuned best.yaml (two evaluations of the tiny problem), made once for the whole suite.
class BadNumbers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(freshTempDir("bad_numbers"));
    gaittune::tune::testing::writeText(
        *dir_ + "/tiny.yaml", gaittune::tune::testing::tinyProblemText({{"max_evaluations: 6", "max_evaluations: 2"}}));
    const auto r = runCli("tune " + *dir_ + "/tiny.yaml --out " + *dir_ + "/study --quiet --threads 1");
    ASSERT_EQ(r.code, 0) << r.out;
    ASSERT_TRUE(fs::exists(*dir_ + "/study/best.yaml"));
  }
  static void TearDownTestSuite() { delete dir_; }
  static const std::string& dir() { return *dir_; }
  static std::string best() { return dir() + "/study/best.yaml"; }

  // Runs args, expects exit 2 with `expected` in the output, no change to any file and no `out` folder.
  void expectRefused(const std::string& args, const std::string& expected, const std::string& out = "") {
    const auto before = snapshot(dir());
    const auto r = runCli(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << args << "\n" << r.out;
    EXPECT_TRUE(snapshot(dir()) == before) << args << ": files changed";
    if (!out.empty()) {
      EXPECT_FALSE(fs::exists(out)) << args << ": " << out << " written";
    }
  }

 private:
  static std::string* dir_;
};
std::string* BadNumbers::dir_ = nullptr;

const char* const kBadPositive[] = {"-3", "0", "nan", "inf", "-inf"};

TEST_F(BadNumbers, ReplayDurationAndOtherNumbersExitTwoAndWriteNothing) {
  const std::string out = dir() + "/replay_out";
  for (const char* v : kBadPositive)
    expectRefused("replay " + best() + " --duration " + v + " --out " + out, "--duration: a duration in (0, 1e6] s",
                  out);
  // Without --out the default folder beside best.yaml must not appear either.
  expectRefused("replay " + best() + " --duration -3", "--duration", dir() + "/study/replay");
  for (const char* v : {"nan", "inf", "1e9"})
    expectRefused("replay " + best() + " --speed " + v + " --out " + out, "--speed: a speed in [-20, 20] m/s", out);
  expectRefused("replay " + best() + " --run -1 --out " + out, "--run: a run index >= 0", out);
  expectRefused("replay " + best() + " --stage -2 --out " + out, "--stage: a stage index >= 0", out);
  expectRefused("replay " + best() + " --threads -1 --out " + out, "--threads", out);
  expectRefused("replay " + best() + " --perturb-seed -5 --out " + out, "--perturb-seed", out);
}

TEST_F(BadNumbers, CycleRefusesBadNumbersBeforeAnyAnalysis) {
  const std::string out = dir() + "/cycle_out";
  for (const char* v : {"nan", "inf", "-1e3"})
    expectRefused("cycle " + best() + " --speed " + v + " --out " + out, "--speed: a speed in [-20, 20] m/s", out);
  for (const char* v : kBadPositive)
    expectRefused("cycle " + best() + " --settle " + v + " --out " + out, "--settle", out);
  for (const char* opt : {"--step-fraction", "--perturbation"})
    for (const char* v : {"0", "-1", "nan", "inf"})
      expectRefused("cycle " + best() + " " + opt + " " + v + " --out " + out, std::string(opt) + ":", out);
  expectRefused("cycle " + best() + " --iterations 0 --out " + out, "--iterations: at least 1", out);
  expectRefused("cycle " + best() + " --pairs -1 --out " + out, "--pairs", out);
  expectRefused("cycle " + best() + " --stage -3 --out " + out, "--stage", out);
}

TEST_F(BadNumbers, RobustnessRefusesBadNumbersAndFilesBeforeAnySimulation) {
  const std::string out = dir() + "/robustness_out";
  const std::string base = "robustness " + best() + " --out " + out + " ";
  for (const char* v : kBadPositive)
    expectRefused(base + "--duration " + v, "--duration: a duration after the warm-up in (0, 1e4] s", out);
  for (const char* v : {"0", "1", "-0.1", "nan", "inf"})
    expectRefused(base + "--tolerance " + v, "--tolerance: a relative tolerance in (0, 1)", out);
  for (const char* v : {"-1", "nan", "inf"}) expectRefused(base + "--warmup " + v, "--warmup: a warm-up", out);
  for (const char* v : {"nan", "inf", "1e9"}) expectRefused(base + "--speed " + v, "--speed: a speed", out);
  expectRefused(base + "--seeds 0,-2", "--seeds: seeds >= 0", out);
  expectRefused(base + "--threads -1", "--threads", out);
  expectRefused(base + "--stage -1", "--stage", out);
  expectRefused(base + "--stage 5", best() + ": stages", out);
  expectRefused(base + "--kinds lateral_push,sideways", "--kinds: a comma-separated list of lateral_push", out);
  expectRefused(base + "--kinds friction,friction", "--kinds: each kind at most once", out);
  // Without --out the default folder beside best.yaml must not appear either.
  expectRefused("robustness " + best() + " --duration -1", "--duration", dir() + "/study/robustness");
  // Files: a missing best.yaml, a parameter set without its speed or folder, a missing parameter file.
  expectRefused("robustness " + dir() + "/none/best.yaml --out " + out, dir() + "/none/best.yaml", out);
  const std::string hand = gaittune::tune::testing::kSrc + "/problems/params/hand.yaml";
  expectRefused("robustness --params " + hand + " --out " + out, "--speed: a commanded speed with --params", out);
  expectRefused("robustness --params " + hand + " --speed 1.5", "--out: an output folder with --params");
  expectRefused("robustness --params " + dir() + "/none.yaml --speed 1.5 --out " + out, dir() + "/none.yaml", out);
  expectRefused("robustness --params " + hand + " --speed 1.5 --controller stand --out " + out, "--controller", out);
  expectRefused("robustness " + best() + " --params " + hand + " --out " + out, "--params: either", out);
  expectRefused("robustness --out " + out, "best: a best.yaml", out);
}

// --threads past 1024 is refused by every verb that takes it: TBB aborted the process asked for 100000 (exit 134,
// "terminate called recursively", after the study was created).
TEST_F(BadNumbers, ThreadsPastTheLimitAreRefusedByEveryVerb) {
  const std::string expected = "--threads: 0 (all cores) or a number of threads up to 1024 (got 100000)";
  expectRefused("tune " + dir() + "/tiny.yaml --threads 100000 --out " + dir() + "/tune_out", expected,
                dir() + "/tune_out");
  expectRefused("replay " + best() + " --threads 100000 --out " + dir() + "/replay_out", expected,
                dir() + "/replay_out");
  expectRefused("cycle " + best() + " --threads 100000 --out " + dir() + "/cycle_out", expected, dir() + "/cycle_out");
  expectRefused("robustness " + best() + " --threads 100000 --out " + dir() + "/robustness_out", expected,
                dir() + "/robustness_out");
}

TEST_F(BadNumbers, SimulateRefusesEveryBadNumber) {
  const std::string out = dir() + "/sim_out";
  const std::string base = "simulate --controller stand --out " + out + " ";
  for (const char* v : kBadPositive) {
    expectRefused(base + "--duration " + v, "--duration: a duration in (0, 1e6] s", out);
    expectRefused(base + "--dt " + v, "--dt: a time step in (0, 0.1] s", out);
    expectRefused(base + "--rate " + v, "--rate: a control rate", out);
  }
  expectRefused(base + "--dt 1", "--dt", out);
  for (const char* v : {"-0.1", "nan", "inf", "11"}) expectRefused(base + "--drop " + v, "--drop: a height", out);
  for (const char* v : {"nan", "inf", "-inf", "25"}) expectRefused(base + "--speed " + v, "--speed", out);
  expectRefused(base + "--solver-iterations 0", "--solver-iterations: at least 1", out);
}

TEST_F(BadNumbers, OtherVerbsRefuseBadNumbers) {
  const std::string out = dir() + "/other_out";
  expectRefused("verify --points 3 --out " + out, "--points: at least 25", out);
  expectRefused("verify --configs 0 --out " + out, "--configs: at least 1", out);
  expectRefused("verify --per-decade 0 --out " + out, "--per-decade: at least 1", out);
  for (const char* v : {"0", "-1", "nan", "inf"})
    expectRefused("dynamics --state " + dir() + "/none.json --contacts lf_foot --ground-mass " + v, "--ground-mass");
  for (const char* v : {"0", "-1", "nan", "inf"})
    expectRefused("bench --seconds " + std::string(v) + " --out " + out, "--seconds", out);
  expectRefused("tune " + dir() + "/tiny.yaml --threads -1 --out " + out, "--threads", out);
  // Not a number at all: the parser's own exit 2.
  expectRefused("simulate --controller stand --duration abc --out " + out, "--duration", out);
}

// best.yaml with one field replaced (regex on its text).
std::string tampered(const std::string& text, const std::string& pattern, const std::string& replacement) {
  const std::string t =
      std::regex_replace(text, std::regex(pattern), replacement, std::regex_constants::format_first_only);
  EXPECT_NE(t, text) << pattern << " not found in best.yaml";
  return t;
}

TEST_F(BadNumbers, TamperedBestYamlExitsTwoNamingTheFileAndField) {
  const std::string text = gaittune::tune::testing::readText(best());
  const std::string bad = dir() + "/bad_best";
  fs::create_directories(bad);
  struct Case {
    const char* pattern;
    const char* replacement;
    const char* field;
  };
  for (const Case& c : {Case{"objective: [^\\n]+", "objective: .nan", "stages[0].objective: a finite number"},
                        Case{"objective: [^\\n]+", "objective: .inf", "stages[0].objective: a finite number"},
                        Case{"objective: [^\\n]+", "objective: lots", "stages[0].objective: a number"},
                        Case{"\\n    score: [^\\n]+", "\n    score: -.inf", "stages[0].score: a finite number"},
                        Case{"call: [^\\n]+", "call: -4", "stages[0].call: at least 0"},
                        Case{"call: [^\\n]+", "call: 99999", "stages[0].call: at most calls"},
                        Case{"calls: [^\\n]+", "calls: x", "stages[0].calls: a whole number"},
                        Case{"(tuned:\\n\\s+stance.k_roll: )[^\\n]+", "$1.nan", "stages[0].tuned.stance.k_roll"}}) {
    const std::string path = bad + "/best.yaml";
    gaittune::tune::testing::writeText(path, tampered(text, c.pattern, c.replacement));
    const std::string out = bad + "/out";
    expectRefused("replay " + path + " --out " + out, path + ": " + c.field, out);
    expectRefused("cycle " + path + " --out " + out, path + ": " + c.field, out);
    expectRefused("export " + path + " --format yaml -o " + out, path + ": " + c.field, out);
    expectRefused("robustness " + path + " --out " + out, path + ": " + c.field, out);
  }
}

}  // namespace
