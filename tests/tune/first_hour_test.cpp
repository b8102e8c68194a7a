// Issue 14, "a first hour without surprises": a tune result feeds back as a parameter file (simulate --params
// best.yaml, base_params: best.yaml); simulate with --speed or --params runs a trot, not the standing controller;
// --budget / --seed override the problem's optimizer and a resumed study keeps them; `gaittune study` lists the
// top evaluations with their parameters.
#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/tune/results.hpp"
#include "tune_test_support.hpp"

namespace gaittune::tune {
namespace {

using namespace gaittune::tune::testing;

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// A best file with every parameter at an awkward value (17 significant digits), one stage per speed.
BestFile awkwardBest(std::initializer_list<double> speeds, const std::string& controller = "osc-closed") {
  BestFile b;
  b.problemName = "feedback";
  b.problemFile = "/tmp/p.yaml";
  b.problemText = tinyProblemText();
  b.problemHash = textHash(b.problemText);
  b.projectVersion = "0.1.0";
  b.controller = controller;
  b.algorithm = "LN_SBPLX";
  b.seed = 3;
  for (double v : speeds) {
    BestStage s;
    s.speed = speeds.size() > 1 ? v : NAN;
    int k = 0;
    for (const auto& spec : ControllerParams::specs()) {
      double x = spec.lo + (spec.hi - spec.lo) * std::fmod(0.3183098861837907 * (++k) + v / 11, 1.0);
      if (spec.isFlag()) x = 1;  // on, as the hand-set trot
      s.params.set(spec.name, x);
    }
    s.names = {"stance.k_roll"};
    s.values = {s.params.kRoll};
    b.stages.push_back(s);
  }
  return b;
}

void expectSameParams(const ControllerParams& a, const ControllerParams& b) {
  for (const auto& s : ControllerParams::specs()) EXPECT_TRUE(sameBits(a.value(s), b.value(s))) << s.name;
}

TEST(FirstHour, BestYamlLoadsAsAParameterFileExactly) {
  const std::string d = freshDir("feedback");
  BestFile one = awkwardBest({1.0});
  one.stages[0].params.kRoll = 1234.5678901234567;  // inside tiny.yaml's bounds: it is its start
  one.stages[0].params.kVx = 0.1;
  io::writeFileAtomic(d + "/best.yaml", bestToYaml(one));
  expectSameParams(ControllerParams::load(d + "/best.yaml"), one.stages[0].params);

  // A gain schedule: the stage nearest to the speed, and without a speed an error that names the choice.
  const BestFile sched = awkwardBest({1.0, 2.0, 3.0});
  io::writeFileAtomic(d + "/sched.yaml", bestToYaml(sched));
  expectSameParams(ControllerParams::load(d + "/sched.yaml", 2.2), sched.stages[1].params);
  expectSameParams(ControllerParams::load(d + "/sched.yaml", 9), sched.stages[2].params);
  try {
    ControllerParams::load(d + "/sched.yaml");
    FAIL() << "a schedule without a speed";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(d + "/sched.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("stages"), std::string::npos) << m;
    EXPECT_NE(m.find("--speed"), std::string::npos) << m;
  }

  // base_params: best.yaml in a problem.
  const std::string problem = tinyProblemText({{kSrc + "/problems/params/hand.yaml", d + "/best.yaml"}});
  ASSERT_NE(problem.find(d + "/best.yaml"), std::string::npos);
  writeText(d + "/p.yaml", problem);
  const Problem p = loadProblem(d + "/p.yaml");
  expectSameParams(p.base, one.stages[0].params);
  EXPECT_TRUE(sameBits(p.initialValues().at(0), 1234.5678901234567)) << "stance.k_roll starts from best.yaml's";
}

TEST(FirstHour, SimulateTakesBestYamlAndRunsItsTrot) {
  const std::string d = freshDir("simbest");
  // osc-open in the best file: simulate without --controller must run that trot, not osc-closed, not stand.
  BestFile b = awkwardBest({1.0}, "osc-open");
  b.stages[0].params = ControllerParams::load(kSrc + "/problems/params/hand.yaml");
  io::writeFileAtomic(d + "/best.yaml", bestToYaml(b));
  ASSERT_EQ(run(kBin + " simulate --params " + d + "/best.yaml --speed 1 --duration 0.3 --no-plots --out " + d +
                "/sim > " + d + "/log 2>&1"),
            0)
      << readText(d + "/log");
  const auto j = nlohmann::json::parse(readText(d + "/sim/summary.json"));
  EXPECT_EQ(j["controller"], "osc-open");
  EXPECT_NE(readText(d + "/log").find("no --controller: running osc-open"), std::string::npos) << readText(d + "/log");
}

TEST(FirstHour, SimulateWithASpeedTrotsAndStandRefusesASpeed) {
  const std::string d = freshDir("simspeed");
  ASSERT_EQ(run(kBin + " simulate --params " + kSrc + "/problems/params/hand.yaml --speed 2.5 --duration 0.3 " +
                "--no-plots --out " + d + "/sim > " + d + "/log 2>&1"),
            0)
      << readText(d + "/log");
  const auto j = nlohmann::json::parse(readText(d + "/sim/summary.json"));
  EXPECT_EQ(j["controller"], "osc-closed") << "the trot default, not the standing controller";
  EXPECT_NE(readText(d + "/log").find("no --controller: running osc-closed"), std::string::npos);
  // --speed alone (the defaults' trot) too.
  ASSERT_EQ(run(kBin + " simulate --speed 1 --duration 0.2 --no-plots --out " + d + "/sim2 > " + d + "/log2 2>&1"), 0)
      << readText(d + "/log2");
  EXPECT_EQ(nlohmann::json::parse(readText(d + "/sim2/summary.json"))["controller"], "osc-closed");
  // Asking the standing controller to walk is refused, naming the option, and writes nothing.
  EXPECT_EQ(run(kBin + " simulate --controller stand --speed 2.5 --out " + d + "/stand > " + d + "/log3 2>&1"), 2);
  EXPECT_NE(readText(d + "/log3").find("--speed"), std::string::npos) << readText(d + "/log3");
  EXPECT_FALSE(std::filesystem::exists(d + "/stand"));
}

// The test's own reads of a finished store leave no -wal / -shm beside it (immutable: nothing is writing it), so
// that the study verb's reads can be checked for that.
SQLite::Database readOnly(const std::string& db) {
  return SQLite::Database("file:" + db + "?immutable=1", SQLite::OPEN_READONLY | SQLite::OPEN_URI);
}

std::map<std::string, std::string> studyMeta(const std::string& db) {
  std::map<std::string, std::string> m;
  SQLite::Database d = readOnly(db);
  SQLite::Statement q(d, "SELECT key, value FROM study");
  while (q.executeStep()) m[q.getColumn(0).getString()] = q.getColumn(1).getString();
  return m;
}

// (call, objective) of every row of a convergence.csv.
std::vector<std::pair<double, double>> calls(const std::string& csv) {
  const io::CsvTable t = io::readCsv(csv);
  std::vector<std::pair<double, double>> v;
  for (const auto& r : t.rows) v.emplace_back(r.at(t.column("call")), r.at(t.column("objective")));
  return v;
}

TEST(FirstHour, BudgetAndSeedOverridesAreKeptByTheStudy) {
  const std::string d = freshDir("budget");
  writeText(d + "/p.yaml", tinyProblemText());  // max_evaluations 6, seed 3
  auto tune = [&](const std::string& args, const std::string& log) {
    return run(kBin + " tune " + d + "/p.yaml --quiet --threads 1 " + args + " > " + d + "/" + log + " 2>&1");
  };
  ASSERT_EQ(tune("--out " + d + "/run --budget 3 --seed 11", "l1"), 0) << readText(d + "/l1");
  EXPECT_EQ(calls(d + "/run/convergence.csv").size(), 3u);
  auto meta = studyMeta(d + "/run/study.sqlite");
  EXPECT_EQ(meta["seed"], "11");
  EXPECT_EQ(meta["max_evaluations"], "3");
  const std::string md = readText(d + "/run/summary.md");
  EXPECT_NE(md.find("budget 3 evaluations per stage, seed 11"), std::string::npos) << md;
  EXPECT_NE(readText(d + "/run/best.yaml").find("\nseed: 11\n"), std::string::npos);

  // Another seed on --resume would be another search: refused, naming the option, the study untouched.
  const std::string before = readText(d + "/run/convergence.csv");
  EXPECT_EQ(tune("--out " + d + "/run --resume --seed 12", "l2"), 2);
  EXPECT_NE(readText(d + "/l2").find("--seed"), std::string::npos) << readText(d + "/l2");
  EXPECT_EQ(readText(d + "/run/convergence.csv"), before);

  // --resume --budget 5 continues the seed-11 search: the same calls as one run of 5 with seed 11.
  ASSERT_EQ(tune("--out " + d + "/run --resume --budget 5", "l3"), 0) << readText(d + "/l3");
  ASSERT_EQ(tune("--out " + d + "/ref --budget 5 --seed 11", "l4"), 0) << readText(d + "/l4");
  EXPECT_EQ(calls(d + "/run/convergence.csv"), calls(d + "/ref/convergence.csv"));
  EXPECT_EQ(calls(d + "/run/convergence.csv").size(), 5u);
  EXPECT_EQ(studyMeta(d + "/run/study.sqlite")["max_evaluations"], "5");
  // And a resume without --budget keeps the recorded 5 (the problem file says 6): nothing more to simulate.
  ASSERT_EQ(tune("--out " + d + "/run --resume", "l5"), 0) << readText(d + "/l5");
  EXPECT_EQ(calls(d + "/run/convergence.csv").size(), 5u);

  // `gaittune study`: the table (best first, 4 significant digits), --json (exact), --csv (exact).
  const YAML::Node best = YAML::LoadFile(d + "/run/best.yaml")["stages"][0];
  const double bestObjective = best["objective"].as<double>();
  // The study holds each distinct point once (a call the store answered is no new evaluation).
  long long stored = 0;
  {
    SQLite::Database db = readOnly(d + "/run/study.sqlite");
    SQLite::Statement q(db, "SELECT count(*) FROM evaluations");
    ASSERT_TRUE(q.executeStep());
    stored = q.getColumn(0).getInt64();
  }
  ASSERT_GE(stored, 3);
  ASSERT_FALSE(std::filesystem::exists(d + "/run/study.sqlite-wal")) << "tune's last close checkpoints the WAL";
  ASSERT_EQ(run(kBin + " study " + d + "/run --top 3 > " + d + "/table 2>&1"), 0) << readText(d + "/table");
  const std::string table = readText(d + "/table");
  EXPECT_NE(table.find("top 3 of " + std::to_string(stored) + " evaluations"), std::string::npos) << table;
  EXPECT_NE(table.find("stance.k_roll"), std::string::npos) << table;
  EXPECT_NE(table.find("| 1    |"), std::string::npos) << table;
  EXPECT_NE(table.find(" " + io::significant(bestObjective) + " "), std::string::npos) << table;
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 2 + 2 + 3) << table;  // title, blank, head, rule, 3

  ASSERT_EQ(run(kBin + " study " + d + "/run --top 3 --json > " + d + "/json"), 0);
  const auto j = nlohmann::json::parse(readText(d + "/json"));
  ASSERT_EQ(j["evaluations"].size(), 3u);
  EXPECT_EQ(j["evaluations"][0]["objective"].get<double>(), bestObjective);
  EXPECT_EQ(j["evaluations"][0]["params"]["stance.k_roll"].get<double>(), best["tuned"]["stance.k_roll"].as<double>());
  EXPECT_EQ(j["evaluations"][0]["params"]["step.k_vx"].get<double>(), best["tuned"]["step.k_vx"].as<double>());
  for (size_t k = 1; k < 3; ++k)
    EXPECT_LE(j["evaluations"][k - 1]["objective"].get<double>(), j["evaluations"][k]["objective"].get<double>());

  ASSERT_EQ(run(kBin + " study " + d + "/run/study.sqlite --csv > " + d + "/all.csv"), 0);
  const io::CsvTable t = io::readCsv(d + "/all.csv");
  ASSERT_EQ(static_cast<long long>(t.rows.size()), stored) << "--csv without --top: the default 10, here all";
  EXPECT_EQ(t.rows[0][t.column("objective")], bestObjective);
  EXPECT_EQ(t.rows[0][t.column("step.k_vx")], best["tuned"]["step.k_vx"].as<double>());
  EXPECT_EQ(t.column("speed_m_s"), -1) << "one speed";

  // Reading a study leaves its folder as it was (no -wal / -shm beside a finished store).
  for (const char* side : {"-wal", "-shm"})
    EXPECT_FALSE(std::filesystem::exists(d + "/run/study.sqlite" + side)) << side;
  EXPECT_EQ(run(kBin + " study " + d + "/run --top 0 > " + d + "/bad 2>&1"), 2);
  EXPECT_NE(readText(d + "/bad").find("--top"), std::string::npos);
  EXPECT_EQ(run(kBin + " study " + d + " > " + d + "/bad2 2>&1"), 2) << "no study.sqlite in the folder";
  EXPECT_NE(readText(d + "/bad2").find("study.sqlite"), std::string::npos) << readText(d + "/bad2");
}

}  // namespace
}  // namespace gaittune::tune
