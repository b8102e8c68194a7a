// The tune / replay verbs as a user runs them (the binary as a child process): a small problem tunes end to end;
// kill -9 during a tune, then --resume, loses nothing and ends with the uninterrupted result; Ctrl-C stops with
// everything saved (exit 130); replay reproduces the stored objective bit for bit.
#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "gaittune/io/files.hpp"
#include "support/cli.hpp"
#include "tune_test_support.hpp"

namespace gaittune::tune {
namespace {

using namespace gaittune::tune::testing;

long long storedEvaluations(const std::string& db) {
  if (!std::filesystem::exists(db)) return 0;
  try {
    SQLite::Database d(db, SQLite::OPEN_READONLY);
    SQLite::Statement q(d, "SELECT count(*) FROM evaluations");
    return q.executeStep() ? q.getColumn(0).getInt64() : 0;
  } catch (const std::exception&) {
    return 0;  // not created yet
  }
}

// Starts `gaittune tune problem --out out --quiet [extra...]` as a child (stderr in out.log); returns its pid.
// fileSizeLimit > 0: no file the child writes may grow past that many bytes (RLIMIT_FSIZE, with SIGXFSZ ignored so
// that a write past it fails with EFBIG, as a write to a full disk fails with ENOSPC).
pid_t startTune(const std::string& problem, const std::string& out, std::vector<std::string> extra = {},
                rlim_t fileSizeLimit = 0) {
  std::vector<std::string> args{kBin, "tune", problem, "--out", out, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string log = out + ".log";
    freopen(log.c_str(), "w", stderr);
    freopen("/dev/null", "w", stdout);
    if (fileSizeLimit > 0) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{fileSizeLimit, fileSizeLimit};
      setrlimit(RLIMIT_FSIZE, &limit);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(kBin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int waitExit(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : (WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1);
}

// Waits until the store holds at least n evaluations (or the child ended).
bool waitForEvaluations(pid_t pid, const std::string& db, long long n) {
  for (int i = 0; i < 3000; ++i) {
    if (storedEvaluations(db) >= n) return true;
    int st;
    if (waitpid(pid, &st, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

struct Best {
  double objective;
  bool feasible;
  std::vector<double> tuned;
  int call;
};
Best readBest(const std::string& path) {
  const YAML::Node n = YAML::LoadFile(path)["stages"][0];
  Best b{n["objective"].as<double>(), n["feasible"].as<bool>(), {}, n["call"].as<int>()};
  for (const auto& kv : n["tuned"]) b.tuned.push_back(kv.second.as<double>());
  return b;
}

// Calls that were simulated (not taken from the store).
long long simulatedCalls(const std::string& path) {
  const io::CsvTable t = io::readCsv(path);
  const int c = t.column("cached");
  long long n = 0;
  for (const auto& r : t.rows) n += r[c] == 0;
  return n;
}

// The convergence columns that do not depend on the wall clock or on what came from the store.
std::vector<std::vector<double>> convergence(const std::string& path) {
  const io::CsvTable t = io::readCsv(path);
  std::vector<int> c;
  for (const char* name : {"evaluation", "call", "objective", "best_so_far", "feasible"}) {
    c.push_back(t.column(name));
    EXPECT_GE(c.back(), 0) << path << " has no column " << name;
  }
  std::vector<std::vector<double>> rows;
  for (const auto& r : t.rows) rows.push_back({r.at(c[0]), r.at(c[1]), r.at(c[2]), r.at(c[3]), r.at(c[4])});
  return rows;
}

TEST(TuneCli, SmallProblemTunesEndToEndAndReplaysBitForBit) {
  const std::string d = freshDir("e2e");
  writeText(d + "/tiny.yaml", tinyProblemText());
  ASSERT_EQ(run(kBin + " tune " + d + "/tiny.yaml --out " + d + "/out --quiet > " + d + "/log 2>&1"), 0)
      << readText(d + "/log");
  for (const char* f : {"best.yaml", "summary.md", "convergence.csv", "convergence.png", "study.sqlite",
                        "best_replay/trajectory.csv", "best_replay/summary.json", "best_replay/fig9.png"})
    EXPECT_TRUE(std::filesystem::exists(d + "/out/" + f)) << f;
  const Best b = readBest(d + "/out/best.yaml");
  EXPECT_TRUE(b.feasible);
  // The best is the minimum of everything evaluated (the convergence log is independent of best.yaml's writer).
  const auto conv = convergence(d + "/out/convergence.csv");
  ASSERT_EQ(conv.size(), 6u) << "the budget: 6 calls";
  double lo = 1e300;
  for (const auto& r : conv) lo = std::min(lo, r[2]);
  EXPECT_EQ(b.objective, lo);
  EXPECT_LE(b.objective, conv[0][2]) << "no worse than the initial point";
  EXPECT_EQ(storedEvaluations(d + "/out/study.sqlite"), simulatedCalls(d + "/out/convergence.csv"))
      << "every simulated call stored, no point twice";
  {
    // Issue 14: one speed, so no speed column (it was all NaN); each tuned parameter has its column, and the best
    // call's row holds exactly best.yaml's values; no "nan" anywhere.
    const io::CsvTable t = io::readCsv(d + "/out/convergence.csv");
    EXPECT_EQ(t.column("speed_m_s"), -1);
    const int kr = t.column("stance.k_roll"), kv = t.column("step.k_vx"), call = t.column("call");
    ASSERT_GE(kr, 0);
    ASSERT_GE(kv, 0);
    ASSERT_EQ(b.tuned.size(), 2u);
    for (const auto& r : t.rows) {
      EXPECT_TRUE(r[kr] >= 100 && r[kr] <= 5000) << r[kr];
      EXPECT_TRUE(r[kv] >= 0 && r[kv] <= 0.3) << r[kv];
      if (r[call] == b.call) {
        EXPECT_EQ((std::vector<double>{r[kr], r[kv]}), b.tuned);
      }
    }
    EXPECT_EQ(t.rows.at(0)[kv], 0.1) << "the initial point first";
    EXPECT_EQ(readText(d + "/out/convergence.csv").find("nan"), std::string::npos);
    // Numbers for people: shortest exact text in best.yaml (hand.yaml's spline_min is 0.05, not 0.0500000000000003),
    // 4 significant digits in summary.md (the bounds as the problem wrote them).
    const std::string by = readText(d + "/out/best.yaml");
    EXPECT_NE(by.find("\n        spline_min: 0.05\n"), std::string::npos) << by.substr(0, 2000);
    EXPECT_NE(by.find("\n        td_preload: 0.3313\n"), std::string::npos);
    const std::string md = readText(d + "/out/summary.md");
    EXPECT_NE(md.find("| [100, 5000] | log |"), std::string::npos) << md;
    EXPECT_NE(md.find("| [0, 0.3] | linear |"), std::string::npos) << md;
    EXPECT_EQ(md.find("nan"), std::string::npos) << md;
    // Every number in the parameter table has at most 4 significant digits.
    std::istringstream lines(md);
    int rows = 0;
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("| stance.k_roll |", 0) == 0 || line.rfind("| step.k_vx |", 0) == 0) {
        ++rows;
        std::istringstream cells(line);
        std::vector<std::string> c;
        for (std::string x; std::getline(cells, x, '|');) c.push_back(x);
        for (int i : {3, 4}) {
          std::string digits;
          for (char ch : c.at(i)) {
            if (ch == 'e') break;
            if (std::isdigit(static_cast<unsigned char>(ch))) digits += ch;
          }
          const auto nz = digits.find_first_not_of('0');
          const auto last = digits.find_last_not_of('0');
          EXPECT_LE(nz == std::string::npos ? 0 : last - nz + 1, 4u) << line;
        }
      }
    EXPECT_EQ(rows, 2);
  }
  {
    // Every stored row has its metrics and one runs row per (scenario, seed).
    SQLite::Database db(d + "/out/study.sqlite", SQLite::OPEN_READONLY);
    SQLite::Statement q(db,
                        "SELECT (SELECT count(*) FROM runs) , (SELECT count(*) FROM evaluations), "
                        "(SELECT count(DISTINCT name) FROM metrics WHERE run = 0)");
    ASSERT_TRUE(q.executeStep());
    EXPECT_EQ(q.getColumn(0).getInt(), 2 * q.getColumn(1).getInt());
    EXPECT_GT(q.getColumn(2).getInt(), 30);
  }

  {
    // gaittune study (README's command table): every stored evaluation, feasible first and then by objective, with
    // exact numbers in JSON and CSV. The reference is the convergence log, which tune writes apart from the store.
    ASSERT_EQ(run(kBin + " study " + d + "/out --top 100 --json > " + d + "/study.json 2> " + d + "/study.err"), 0)
        << readText(d + "/study.err");
    const auto sj = nlohmann::json::parse(readText(d + "/study.json"));
    const auto& ev = sj["evaluations"];
    ASSERT_EQ(static_cast<long long>(ev.size()), storedEvaluations(d + "/out/study.sqlite"));
    std::multiset<double> fromStudy, fromLog;
    for (size_t k = 0; k < ev.size(); ++k) {
      fromStudy.insert(ev[k]["objective"].get<double>());
      if (k == 0) continue;
      const bool before = ev[k - 1]["feasible"].get<bool>(), here = ev[k]["feasible"].get<bool>();
      EXPECT_TRUE(before || !here) << "feasible first, rank " << k + 1;
      if (before == here) {  // braces: gtest's macro is an if/else (GCC's -Wdangling-else)
        EXPECT_LE(ev[k - 1]["objective"].get<double>(), ev[k]["objective"].get<double>()) << "rank " << k + 1;
      }
    }
    const io::CsvTable log = io::readCsv(d + "/out/convergence.csv");
    for (const auto& r : log.rows)
      if (r.at(log.column("cached")) == 0) fromLog.insert(r.at(log.column("objective")));
    EXPECT_EQ(fromStudy, fromLog) << "the same doubles, bit for bit";
    // problems/README.md: the reported best is the best feasible point (this one is feasible), the lowest objective.
    EXPECT_EQ(ev[0]["objective"].get<double>(), b.objective);
    ASSERT_EQ(run(kBin + " study " + d + "/out --top 2 --csv > " + d + "/study.csv 2> " + d + "/study.err"), 0)
        << readText(d + "/study.err");
    const io::CsvTable csv = io::readCsv(d + "/study.csv");
    ASSERT_EQ(csv.rows.size(), 2u) << "--top 2";
    for (size_t k = 0; k < 2; ++k)
      EXPECT_EQ(csv.rows[k].at(csv.column("objective")), ev[k]["objective"].get<double>()) << "rank " << k + 1;
  }

  // Replay: every run re-simulated, the objective identical to the stored one.
  ASSERT_EQ(run(kBin + " replay " + d + "/out/best.yaml --out " + d + "/replay > " + d + "/rlog 2>&1"), 0)
      << readText(d + "/rlog");
  const auto j = nlohmann::json::parse(readText(d + "/replay/summary.json"));
  EXPECT_TRUE(j["reproduced"].get<bool>());
  EXPECT_EQ(j["objective_replayed"].get<double>(), b.objective);
  // simulate's summary keys are all there.
  for (const char* k : {"fell", "survived_s", "mean_speed_x", "stance_roll_err_rms_deg", "cost_of_transport"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(std::filesystem::exists(d + "/replay/trajectory.csv"));

  // A perturbed, longer replay runs and is not checked against the store.
  ASSERT_EQ(run(kBin + " replay " + d + "/out/best.yaml --perturb-seed 7 --duration 2 --no-plots --out " + d +
                "/replay7 > " + d + "/rlog7 2>&1"),
            0)
      << readText(d + "/rlog7");
  const auto j7 = nlohmann::json::parse(readText(d + "/replay7/summary.json"));
  EXPECT_EQ(j7["perturb_seed"].get<int>(), 7);
  EXPECT_FALSE(j7.contains("reproduced"));
  EXPECT_NE(j7["mean_speed_x"], j["mean_speed_x"]);
}

TEST(TuneCli, KillNineThenResumeLosesNothingAndReproduces) {
  const std::string d = freshDir("resume");
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 14"}}));
  // The uninterrupted reference.
  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/ref")), 0) << readText(d + "/ref.log");
  const long long total = storedEvaluations(d + "/ref/study.sqlite");
  ASSERT_GT(total, 6);

  // Killed mid-run, hard.
  const pid_t pid = startTune(d + "/p.yaml", d + "/run");
  ASSERT_TRUE(waitForEvaluations(pid, d + "/run/study.sqlite", 4)) << "the child ended before 4 evaluations";
  kill(pid, SIGKILL);
  EXPECT_EQ(waitExit(pid), 128 + SIGKILL);
  const long long before = storedEvaluations(d + "/run/study.sqlite");
  EXPECT_GE(before, 4);
  EXPECT_LT(before, total) << "killed too late to test anything";

  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/run", {"--resume"})), 0) << readText(d + "/run.log");
  // Nothing was simulated twice: the stored points are exactly those of the uninterrupted run, and the resumed
  // run simulated only the points the killed one had not stored (the others are `cached` in its log).
  EXPECT_EQ(storedEvaluations(d + "/run/study.sqlite"), total);
  EXPECT_EQ(simulatedCalls(d + "/ref/convergence.csv"), total);
  EXPECT_EQ(simulatedCalls(d + "/run/convergence.csv"), total - before);
  {
    SQLite::Database a(d + "/ref/study.sqlite", SQLite::OPEN_READONLY),
        b(d + "/run/study.sqlite", SQLite::OPEN_READONLY);
    SQLite::Statement qa(a, "SELECT x_key, objective FROM evaluations ORDER BY id"),
        qb(b, "SELECT x_key, objective FROM evaluations ORDER BY id");
    while (qa.executeStep()) {
      ASSERT_TRUE(qb.executeStep());
      EXPECT_EQ(qa.getColumn(0).getString(), qb.getColumn(0).getString());
      EXPECT_EQ(qa.getColumn(1).getDouble(), qb.getColumn(1).getDouble());
    }
  }
  const Best ra = readBest(d + "/ref/best.yaml"), rb = readBest(d + "/run/best.yaml");
  EXPECT_EQ(ra.objective, rb.objective);
  EXPECT_EQ(ra.call, rb.call);
  EXPECT_EQ(ra.tuned, rb.tuned);
  EXPECT_EQ(convergence(d + "/ref/convergence.csv"), convergence(d + "/run/convergence.csv"));

  // A changed problem is refused on resume (its points would be another problem's).
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 15"}}));
  EXPECT_EQ(waitExit(startTune(d + "/p.yaml", d + "/run", {"--resume"})), 2);
  EXPECT_NE(readText(d + "/run.log").find("problem_hash"), std::string::npos) << readText(d + "/run.log");
}

// The robot is part of the study: after an edit of the URDF or of the robot YAML, --resume is refused (exit 2,
// problem_hash), where before the stored points of the old robot answered the new one's calls. Restored, the
// study resumes with every call from the store.
TEST(TuneCli, ResumingAfterTheRobotFilesChangedIsRefused) {
  const std::string d = freshDir("robot_changed");
  const std::string urdf = readText(kSrc + "/models/quadruped.urdf"), yaml = readText(kSrc + "/models/quadruped.yaml");
  writeText(d + "/quadruped.urdf", urdf);
  writeText(d + "/quadruped.yaml", yaml);
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 2"},
                                            {kSrc + "/models/quadruped.urdf", d + "/quadruped.urdf"}}));
  const std::string tune = kBin + " tune " + d + "/p.yaml --threads 1 --quiet --out " + d + "/out";
  ASSERT_EQ(run(tune + " > " + d + "/log 2>&1"), 0) << readText(d + "/log");
  const auto edited = [&](const std::string& file, const std::string& from, const std::string& to) {
    std::string t = readText(d + "/" + file);
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  for (const auto& [file, text] : std::vector<std::pair<std::string, std::string>>{
           {"quadruped.urdf", edited("quadruped.urdf", "<robot", "<!-- edited -->\n<robot")},
           {"quadruped.yaml", edited("quadruped.yaml", "urdf:", "# edited\nurdf:")}}) {
    writeText(d + "/" + file, text);
    EXPECT_EQ(run(tune + " --resume > " + d + "/log 2>&1"), 2) << file;
    EXPECT_NE(readText(d + "/log").find("study.sqlite: problem_hash: a study of the same problem"), std::string::npos)
        << readText(d + "/log");
    writeText(d + "/" + file, file == "quadruped.urdf" ? urdf : yaml);
  }
  ASSERT_EQ(run(tune + " --resume > " + d + "/log 2>&1"), 0) << readText(d + "/log");
  EXPECT_NE(readText(d + "/log").find("2 calls (0 simulated, 2 from the store)"), std::string::npos)
      << readText(d + "/log");
}

TEST(TuneCli, InterruptStopsGracefullyWithEverythingSaved) {
  const std::string d = freshDir("sigint");
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 40"}}));
  const pid_t pid = startTune(d + "/p.yaml", d + "/out", {"--threads", "1"});
  ASSERT_TRUE(waitForEvaluations(pid, d + "/out/study.sqlite", 2));
  kill(pid, SIGINT);
  EXPECT_EQ(waitExit(pid), 130) << readText(d + "/out.log");
  const long long n = storedEvaluations(d + "/out/study.sqlite");
  EXPECT_GE(n, 2);
  EXPECT_TRUE(std::filesystem::exists(d + "/out/best.yaml"));
  EXPECT_EQ(simulatedCalls(d + "/out/convergence.csv"), n) << "every finished evaluation logged and stored";
  // The hint is the exact command that continues this study: --out and the --threads that was given.
  const std::string hint = "Continue with: gaittune tune " + d + "/p.yaml --resume --out " + d + "/out --threads 1\n";
  EXPECT_NE(readText(d + "/out.log").find(hint), std::string::npos) << readText(d + "/out.log");
}

std::string fileBytes(const std::string& path) { return readText(path); }

TEST(TuneCli, ResumeWithoutAStoreIsAnInputErrorAndWritesNothing) {
  const std::string d = freshDir("noresume");
  writeText(d + "/p.yaml", tinyProblemText());
  const pid_t pid = startTune(d + "/p.yaml", d + "/elsewhere", {"--resume"});
  EXPECT_EQ(waitExit(pid), 2);
  const std::string log = readText(d + "/elsewhere.log");
  EXPECT_NE(log.find(d + "/elsewhere/study.sqlite: --resume: an existing study store"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(d + "/elsewhere")) << "nothing created";
}

TEST(TuneCli, ExistingStudyIsRefusedWithoutResumeAndFreshKeepsNumberedBackups) {
  const std::string d = freshDir("refuse");
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 2"}}));
  // Any file at the store's path counts as a study (it is never opened on this path).
  std::filesystem::create_directories(d + "/out");
  writeText(d + "/out/study.sqlite", "an older study\n");
  EXPECT_EQ(waitExit(startTune(d + "/p.yaml", d + "/out")), 2);
  const std::string log = readText(d + "/out.log");
  EXPECT_NE(log.find(d + "/out/study.sqlite: --resume:"), std::string::npos) << log;
  for (const char* w : {"--resume", "--out", "--fresh"}) EXPECT_NE(log.find(w), std::string::npos) << w << ": " << log;
  EXPECT_EQ(fileBytes(d + "/out/study.sqlite"), "an older study\n") << "untouched";
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(d + "/out"), {}), 1) << "nothing else written";
  EXPECT_EQ(waitExit(startTune(d + "/p.yaml", d + "/out", {"--resume", "--fresh"})), 2) << "one or the other";

  // --fresh moves it to the first free number and says so; a second --fresh never overwrites that backup.
  writeText(d + "/out/study.sqlite.1", "the oldest study\n");
  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/out", {"--fresh", "--threads", "1"})), 0)
      << readText(d + "/out.log");
  EXPECT_NE(readText(d + "/out.log")
                .find("moved the previous study " + d + "/out/study.sqlite to " + d + "/out/study.sqlite.2"),
            std::string::npos)
      << readText(d + "/out.log");
  EXPECT_EQ(fileBytes(d + "/out/study.sqlite.1"), "the oldest study\n");
  EXPECT_EQ(fileBytes(d + "/out/study.sqlite.2"), "an older study\n");
  const long long fresh = storedEvaluations(d + "/out/study.sqlite");
  EXPECT_GE(fresh, 1);
  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/out", {"--fresh", "--threads", "1"})), 0)
      << readText(d + "/out.log");
  EXPECT_EQ(storedEvaluations(d + "/out/study.sqlite.3"), fresh) << "the tuned study became backup 3";
  EXPECT_EQ(fileBytes(d + "/out/study.sqlite.2"), "an older study\n");
}

TEST(TuneCli, MalformedProblemExitsTwoWithTheField) {
  const std::string d = freshDir("badcli");
  writeText(d + "/p.yaml", tinyProblemText({{"scale: log", "scale: cubic"}}));
  EXPECT_EQ(run(kBin + " tune " + d + "/p.yaml --out " + d + "/out > " + d + "/log 2>&1"), 2);
  const std::string log = readText(d + "/log");
  EXPECT_NE(log.find(d + "/p.yaml: parameters[0].scale: linear or log"), std::string::npos) << log;
}

// Independent searches from the command line (--starts, as --budget and --seed): more searches than evaluations is
// refused before anything is written; the study records its searches, and --resume keeps them (another count is
// another study: refused).
TEST(TuneCli, StartsFromTheCommandLineAreKeptByTheStudyAndCheckedBeforeAnythingIsWritten) {
  const std::string d = freshDir("clistarts");
  writeText(d + "/p.yaml", tinyProblemText({{"seed: 3", "seed: 3\n  starts: 3"}}));
  EXPECT_EQ(run(kBin + " tune " + d + "/p.yaml --budget 2 --out " + d + "/out > " + d + "/log 2>&1"), 2);
  std::string log = readText(d + "/log");
  EXPECT_NE(log.find("--budget: at least as many evaluations per stage (2) as independent searches (3)"),
            std::string::npos)
      << log;
  EXPECT_EQ(run(kBin + " tune " + d + "/p.yaml --starts 0 --out " + d + "/out > " + d + "/log 2>&1"), 2);
  log = readText(d + "/log");
  EXPECT_NE(log.find("--starts: a number of independent searches in [1, 1000] (got '0')"), std::string::npos) << log;
  for (const char* bad : {"nan", "0", "1.5", "0.3x"}) {
    EXPECT_EQ(run(kBin + " tune " + d + "/p.yaml --start-spread " + bad + " --out " + d + "/out > " + d + "/log 2>&1"),
              2)
        << bad;
    log = readText(d + "/log");
    EXPECT_NE(log.find("--start-spread: a half-width around the start in the unit box, in [0.001, 1] (got '" +
                       std::string(bad) + "')"),
              std::string::npos)
        << log;
  }
  EXPECT_FALSE(std::filesystem::exists(d + "/out")) << "nothing created";

  // The second search's first point is drawn within --start-spread: the study keeps it for --resume.
  ASSERT_EQ(run(kBin + " tune " + d + "/p.yaml --starts 2 --start-spread 0.5 --budget 4 --threads 2 --quiet --out " +
                d + "/out > " + d + "/log 2>&1"),
            0)
      << readText(d + "/log");
  const std::string csv = readText(d + "/out/convergence.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')).find("evaluation,stage,start,call,"), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << "a header and 4 calls: " << csv;
  // summary.md says which search did what: 2 calls each.
  const std::string md = readText(d + "/out/summary.md");
  EXPECT_NE(md.find("| search | calls | first objective | best objective | feasible | at stage call |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("\n| 1 | 2 | "), std::string::npos) << md;
  EXPECT_NE(md.find("\n| 2 | 2 | "), std::string::npos) << md;
  const std::string studyBytes = readText(d + "/out/study.sqlite");
  EXPECT_EQ(run(kBin + " tune " + d + "/p.yaml --resume --starts 3 --out " + d + "/out > " + d + "/log 2>&1"), 2);
  log = readText(d + "/log");
  EXPECT_NE(log.find("--starts: the study's own 2 independent searches on --resume"), std::string::npos) << log;
  EXPECT_EQ(readText(d + "/out/study.sqlite"), studyBytes) << "untouched";
  EXPECT_EQ(run(kBin + " tune " + d + "/p.yaml --resume --start-spread 0.25 --out " + d + "/out > " + d + "/log 2>&1"),
            2);
  log = readText(d + "/log");
  EXPECT_NE(log.find("--start-spread: the study's own start spread 0.5 on --resume"), std::string::npos) << log;
  EXPECT_EQ(readText(d + "/out/study.sqlite"), studyBytes) << "untouched";
  // Resumed without --starts or --start-spread: the study's 2 searches from the same first points (the problem's
  // own spread of 0.25 would draw the second elsewhere), every call answered by the store.
  ASSERT_EQ(run(kBin + " tune " + d + "/p.yaml --resume --threads 1 --out " + d + "/out > " + d + "/log 2>&1"), 0)
      << readText(d + "/log");
  EXPECT_NE(readText(d + "/log").find("4 calls (0 simulated, 4 from the store)"), std::string::npos)
      << readText(d + "/log");
}

// A damaged study on --resume (a key or a row that is not what tune writes: edited by hand, rewritten by another
// tool, cut short) is refused before the lock is taken, naming the store, the key or the row and column, with exit
// 2 and every file of the folder as it was, the lock file included. Before, a start_spread of 'abc' ended in
// "error: stod" (exit 1), and an objective of 'abc' was resumed as 0.
TEST(TuneCli, ResumingADamagedStudyIsRefusedNamingTheKeyOrTheRowAndChangesNothing) {
  const std::string d = freshDir("damaged");
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 2"}}));
  ASSERT_EQ(run(kBin + " tune " + d + "/p.yaml --threads 1 --quiet --out " + d + "/good > " + d + "/log 2>&1"), 0)
      << readText(d + "/log");
  const struct {
    const char* sql;  // empty: the store cut short
    const char* message;
  } cases[] = {
      {"UPDATE study SET value = 'abc' WHERE key = 'start_spread'",
       "study.sqlite: study key start_spread: a half-width around the start in the unit box, in [0.001, 1], as "
       "gaittune tune records it (got 'abc'): the store is damaged"},
      {"UPDATE study SET value = '12x' WHERE key = 'seed'", "study.sqlite: study key seed: a seed in [0, 2^62]"},
      {"UPDATE study SET value = 'nan' WHERE key = 'starts'", "study.sqlite: study key starts: a number of"},
      {"UPDATE evaluations SET objective = 'abc' WHERE id = 1",
       "study.sqlite: evaluations row 1, column objective: a number, as gaittune tune writes it (got 'abc'): the store "
       "is damaged"},
      {"UPDATE runs SET terms = '{' WHERE evaluation = 1 AND run = 1",
       "study.sqlite: runs row (evaluation 1, run 1), column terms: a JSON object"},
      {"", "study.sqlite: study: a study store written by gaittune tune"},
  };
  for (const auto& c : cases) {
    const std::string out = d + "/bad";
    std::filesystem::remove_all(out);
    std::filesystem::copy(d + "/good", out, std::filesystem::copy_options::recursive);
    if (*c.sql) {
      SQLite::Database(out + "/study.sqlite", SQLite::OPEN_READWRITE).exec(c.sql);
    } else {
      const std::string bytes = readText(out + "/study.sqlite");
      writeText(out + "/study.sqlite", bytes.substr(0, bytes.size() / 3));
    }
    const auto before = gaittune::testing::snapshot(out);
    EXPECT_EQ(run(kBin + " tune " + d + "/p.yaml --resume --budget 3 --quiet --out " + out + " > " + d + "/log 2>&1"),
              2)
        << c.sql;
    const std::string log = readText(d + "/log");
    EXPECT_NE(log.find(out + "/" + c.message), std::string::npos) << log;
    EXPECT_TRUE(gaittune::testing::snapshot(out) == before) << c.sql << ": the folder changed";
  }
}

// A second tune on a study in use is refused (exit 2, "in use", the holder's pid) without touching it: neither
// --resume nor --fresh (which would move the store) gets past the lock; the first run completes undisturbed.
TEST(TuneCli, SecondTuneOnAStudyInUseIsRefusedAndTheFirstCompletes) {
  const std::string d = freshDir("lock");
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 14"}}));
  const pid_t first = startTune(d + "/p.yaml", d + "/out", {"--threads", "1"});
  ASSERT_TRUE(waitForEvaluations(first, d + "/out/study.sqlite", 1)) << readText(d + "/out.log");
  for (const char* mode : {"--resume", "--fresh"}) {
    const std::string log = d + "/second.log";
    const auto t0 = std::chrono::steady_clock::now();
    const int code = run(kBin + " tune " + d + "/p.yaml --out " + d + "/out " + mode + " --quiet > " + log + " 2>&1");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int st = 0;
    ASSERT_EQ(waitpid(first, &st, WNOHANG), 0) << "the first tune ended before the second was tried: test nothing";
    EXPECT_EQ(code, 2) << mode << ": " << readText(log);
    EXPECT_NE(readText(log).find(d + "/out/study.sqlite: --out: a study no other tune is using (it is in use"),
              std::string::npos)
        << readText(log);
    EXPECT_NE(readText(log).find("pid " + std::to_string(first)), std::string::npos) << readText(log);
    EXPECT_LT(s, 5) << "refused at once";
  }
  EXPECT_FALSE(std::filesystem::exists(d + "/out/study.sqlite.1")) << "--fresh moved the study in use";
  EXPECT_EQ(waitExit(first), 0) << readText(d + "/out.log");
  // Undisturbed: every evaluation simulated once by the first tune and stored once.
  const long long n = storedEvaluations(d + "/out/study.sqlite");
  EXPECT_GT(n, 6);
  EXPECT_EQ(simulatedCalls(d + "/out/convergence.csv"), n);
  // The lock dies with its holder: once the first has ended, a resume is accepted (and simulates nothing).
  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/out", {"--resume", "--threads", "1"})), 0)
      << readText(d + "/out.log");
  EXPECT_EQ(simulatedCalls(d + "/out/convergence.csv"), 0);
}

// best.yaml from "stages:" on (the header has the creation time) without the lines of the four wall-clock timings of
// each run's summary (real_time_factor, wall_s, bullet/controller_us_per_step): what was simulated, not how fast.
std::string stagesWithoutTimings(const std::string& path) {
  const std::string t = fileBytes(path);
  std::istringstream in(t.substr(std::min(t.size(), t.find("stages:"))));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const auto k = line.find_first_not_of(' ');
    bool timing = false;
    for (const char* key : {"real_time_factor:", "wall_s:", "bullet_us_per_step:", "controller_us_per_step:"})
      timing |= k != std::string::npos && line.compare(k, std::strlen(key), key) == 0;
    if (!timing) out += line + "\n";
  }
  return out;
}

// SIGTERM (kill, a service manager, a CI timeout) is Ctrl-C: the evaluation in progress finishes, everything is saved,
// the hint to continue is printed, exit 143 (128 + SIGTERM); --resume then ends on the uninterrupted run's best.
TEST(TuneCli, SigtermSavesPrintsTheHintAndResumesToTheSameBest) {
  const std::string d = freshDir("sigterm");
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 14"}}));
  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/ref", {"--threads", "1"})), 0) << readText(d + "/ref.log");
  const long long total = storedEvaluations(d + "/ref/study.sqlite");

  const pid_t pid = startTune(d + "/p.yaml", d + "/run", {"--threads", "1"});
  ASSERT_TRUE(waitForEvaluations(pid, d + "/run/study.sqlite", 3)) << readText(d + "/run.log");
  kill(pid, SIGTERM);
  EXPECT_EQ(waitExit(pid), 143) << readText(d + "/run.log");
  const std::string log = readText(d + "/run.log");
  EXPECT_NE(log.find("interrupted (SIGTERM); everything so far is saved. Continue with: gaittune tune " + d +
                     "/p.yaml --resume --out " + d + "/run --threads 1\n"),
            std::string::npos)
      << log;
  const long long before = storedEvaluations(d + "/run/study.sqlite");
  EXPECT_GE(before, 3);
  EXPECT_LT(before, total) << "terminated too late to test anything";
  EXPECT_EQ(simulatedCalls(d + "/run/convergence.csv"), before) << "every finished evaluation logged and stored";

  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/run", {"--resume", "--threads", "1"})), 0)
      << readText(d + "/run.log");
  EXPECT_EQ(storedEvaluations(d + "/run/study.sqlite"), total);
  EXPECT_EQ(simulatedCalls(d + "/run/convergence.csv"), total - before) << "nothing simulated twice";
  const Best ra = readBest(d + "/ref/best.yaml"), rb = readBest(d + "/run/best.yaml");
  EXPECT_EQ(ra.objective, rb.objective);
  EXPECT_EQ(ra.call, rb.call);
  EXPECT_EQ(ra.tuned, rb.tuned);
  EXPECT_EQ(stagesWithoutTimings(d + "/ref/best.yaml"), stagesWithoutTimings(d + "/run/best.yaml"))
      << "best.yaml's stages are bit-identical (but for the wall-clock timings of each run)";
}

// An output folder that cannot be made is refused before anything runs; outputs that cannot be written after the
// search leave the store intact, say so, and the hinted --resume writes them without simulating anything again.
TEST(TuneCli, UnwritableOutputsLeaveTheStoreIntact) {
  const std::string d = freshDir("unwritable");
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 4"}}));
  writeText(d + "/file", "a regular file\n");
  // Tests run as root, which ignores a read-only mode: a folder under a regular file cannot be made by anyone.
  EXPECT_EQ(run(kBin + " tune " + d + "/p.yaml --out " + d + "/file/out > " + d + "/log 2>&1"), 2);
  EXPECT_NE(readText(d + "/log").find(d + "/file/out: --out: an output folder that can be created"), std::string::npos)
      << readText(d + "/log");
  EXPECT_EQ(fileBytes(d + "/file"), "a regular file\n");

  // best.yaml's temporary is a folder: the search runs, every evaluation is committed, writing best.yaml fails.
  std::filesystem::create_directories(d + "/out/best.yaml.tmp");
  EXPECT_EQ(waitExit(startTune(d + "/p.yaml", d + "/out", {"--threads", "1"})), 1) << readText(d + "/out.log");
  const std::string log = readText(d + "/out.log");
  EXPECT_NE(log.find("cannot write the outputs in " + d + "/out"), std::string::npos) << log;
  EXPECT_NE(log.find("the study store " + d + "/out/study.sqlite is intact"), std::string::npos) << log;
  EXPECT_NE(log.find("gaittune tune " + d + "/p.yaml --resume --out " + d + "/out --threads 1"), std::string::npos)
      << log;
  const long long n = storedEvaluations(d + "/out/study.sqlite");
  EXPECT_GE(n, 3);
  {
    SQLite::Database db(d + "/out/study.sqlite", SQLite::OPEN_READONLY);
    SQLite::Statement q(db, "PRAGMA integrity_check");
    ASSERT_TRUE(q.executeStep());
    EXPECT_EQ(q.getColumn(0).getString(), "ok");
  }
  EXPECT_FALSE(std::filesystem::exists(d + "/out/best.yaml"));
  std::filesystem::remove(d + "/out/best.yaml.tmp");
  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/out", {"--resume", "--threads", "1"})), 0)
      << readText(d + "/out.log");
  EXPECT_TRUE(std::filesystem::exists(d + "/out/best.yaml"));
  EXPECT_EQ(simulatedCalls(d + "/out/convergence.csv"), 0) << "the outputs came from the store alone";
  EXPECT_EQ(storedEvaluations(d + "/out/study.sqlite"), n);
}

// A disk that fills up mid-search (here a file-size limit: the store's write-ahead log cannot grow) stops the search
// with an error naming the store, leaves every evaluation committed before it intact and the outputs unwritten; the
// hinted --resume, with room again, ends on the uninterrupted run's best bit for bit.
TEST(TuneCli, FullDiskStopsTheSearchWithTheStoreIntactAndResumeFinishesIt) {
  const std::string d = freshDir("full");
  writeText(d + "/p.yaml", tinyProblemText({{"max_evaluations: 6", "max_evaluations: 12"}}));
  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/ref", {"--threads", "1"})), 0) << readText(d + "/ref.log");
  const long long total = storedEvaluations(d + "/ref/study.sqlite");

  // 120 kB: the store takes a few evaluations (each writes some 30 kB of WAL with its runs' metrics), not twelve.
  EXPECT_EQ(waitExit(startTune(d + "/p.yaml", d + "/run", {"--threads", "1"}, 120 * 1024)), 1)
      << readText(d + "/run.log");
  const std::string log = readText(d + "/run.log");
  EXPECT_NE(log.find("cannot commit evaluation"), std::string::npos) << log;
  EXPECT_NE(log.find("the study store " + d + "/run/study.sqlite: "), std::string::npos) << log;
  EXPECT_NE(log.find("gaittune tune " + d + "/p.yaml --resume --out " + d + "/run --threads 1"), std::string::npos)
      << log;
  EXPECT_FALSE(std::filesystem::exists(d + "/run/best.yaml")) << "no outputs from an unfinished search";
  const long long before = storedEvaluations(d + "/run/study.sqlite");
  EXPECT_GE(before, 1);
  EXPECT_LT(before, total) << "the limit did not bite";
  {
    SQLite::Database db(d + "/run/study.sqlite", SQLite::OPEN_READONLY);
    SQLite::Statement q(db, "PRAGMA integrity_check");
    ASSERT_TRUE(q.executeStep());
    EXPECT_EQ(q.getColumn(0).getString(), "ok");
  }

  ASSERT_EQ(waitExit(startTune(d + "/p.yaml", d + "/run", {"--resume", "--threads", "1"})), 0)
      << readText(d + "/run.log");
  EXPECT_EQ(storedEvaluations(d + "/run/study.sqlite"), total);
  EXPECT_EQ(simulatedCalls(d + "/run/convergence.csv"), total - before) << "nothing committed was simulated again";
  EXPECT_EQ(convergence(d + "/ref/convergence.csv"), convergence(d + "/run/convergence.csv"));
  EXPECT_EQ(stagesWithoutTimings(d + "/ref/best.yaml"), stagesWithoutTimings(d + "/run/best.yaml"));
}

}  // namespace
}  // namespace gaittune::tune
