// gaittune tune: search controller parameters for a problem file (NLopt), every evaluation committed to the
// study store; --resume continues a killed run. Ctrl-C stops gracefully with everything saved (exit 130).

#include <tbb/global_control.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include "code_hash.hpp"
#include "command.hpp"
#include "cycle_scorer.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/mpi/launch.hpp"
#if GAITTUNE_HAVE_MPI
#include "gaittune/mpi/mpi_farm.hpp"
#endif
#include "gaittune/tune/results.hpp"
#include "gaittune/tune/study_rules.hpp"
#include "gaittune/tune/study_store.hpp"
#include "gaittune/tune/tuner.hpp"
#include "report_hook.hpp"

namespace gaittune::cli {

namespace {

std::atomic<bool> gStop{false};
std::atomic<int> gSignal{0};  // the signal that stopped the run (SIGINT: Ctrl-C, SIGTERM: kill, a service manager)
extern "C" void onSignal(int sig) {
  if (gStop.load()) {  // a second signal: leave now (the store is consistent after every commit)
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  gSignal.store(sig);
  gStop.store(true);
}

struct Options {
  std::string problem, out;
  bool resume = false, fresh = false, quiet = false;
  int threads = 0;
  bool threadsGiven = false;
  // --budget / --seed / --starts / --start-spread as typed: checked here so errors name the option
  std::string budget, seed, starts, startSpread;
};

// A number typed for option, else InputError naming the option and what it takes (exit 2).
template <class T>
T numberOption(const std::string& text, const std::string& option, T lo, T hi, const std::string& what) {
  const std::optional<T> v = tune::parseNumber(text, lo, hi);
  if (!v) throw InputError("", option, what + " (got '" + text + "')");
  return *v;
}

// --budget, --seed, --starts, --start-spread as the user typed them.
tune::SearchOverrides searchOverrides(const Options& o) {
  tune::SearchOverrides g;
  if (!o.budget.empty())
    g.budget = static_cast<int>(numberOption<long long>(o.budget, "--budget", 1, tune::kMaxBudget,
                                                        "a number of evaluations per stage in [1, 1000000]"));
  if (!o.seed.empty())
    g.seed =
        static_cast<std::uint64_t>(numberOption<long long>(o.seed, "--seed", 0, tune::kMaxSeed, "a seed in [0, 2^62]"));
  if (!o.starts.empty())
    g.starts = static_cast<int>(numberOption<long long>(o.starts, "--starts", 1, tune::kMaxStarts,
                                                        "a number of independent searches in [1, 1000]"));
  if (!o.startSpread.empty())
    g.startSpread = numberOption(o.startSpread, "--start-spread", tune::kMinStartSpread, tune::kMaxStartSpread,
                                 "a half-width around the start in the unit box, in [0.001, 1]");
  return g;
}

// The first unused numbered backup name (study.sqlite.1, .2, ...): an older backup is never overwritten.
std::string backupName(const std::string& store) {
  for (int k = 1;; ++k) {
    const std::string b = store + "." + std::to_string(k);
    if (!std::filesystem::exists(b)) return b;
  }
}

// What a user must type to continue this run: every option that decides where and how it runs.
std::string continueCommand(const Options& o, const std::string& out) {
  std::string c = "gaittune tune " + o.problem + " --resume --out " + out;
  if (o.threadsGiven) c += " --threads " + std::to_string(o.threads);
  return c;
}

std::string clock(double s) {
  if (!std::isfinite(s)) return "--:--";
  const long t = std::lround(s);
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%02ld:%02ld", t / 60, t % 60);
  return b;
}

// What the cycle score of each stage's best says, in words: the search's goal is a stable period-1 cycle, and a
// user must not have to read a term of the objective to learn that none was found.
void printCycleVerdict(const tune::TuneSummary& sum, const std::string& out) {
  for (const auto& st : sum.stages) {
    if (!st.hasBest) continue;
    const double v = st.best.terms[tune::kLimitCycle];
    std::cout << "  cycle" << (sum.stages.size() > 1 ? " (stage " + std::to_string(st.stage) + ")" : std::string())
              << ": ";
    const std::string b = io::significant(v, 4);
    if (v < 1)
      std::cout << "stable period-1 cycle, max |lambda| " << b << " (quick analysis; the full one: gaittune cycle "
                << out << "/best.yaml)\n";
    else
      std::cout << "NO stable cycle found: the best's cycle score is " << b
                << (std::isfinite(v) ? " (> 1: its strides do not settle on a period-1 cycle)" : " (no cycle)")
                << "; try more evaluations (tune --resume --budget N, N above this run's budget), a lower speed, or "
                   "gaittune cycle "
                << out << "/best.yaml for the multipliers\n";
  }
}

// Exit 3 when a stage's best is infeasible (a run fell, or its cycle score broke constraints.max_multiplier: not the
// stable cycle the problem asks for), with the next step to take; 0 otherwise.
int infeasibleVerdict(const tune::Problem& problem, const tune::TuneSummary& sum, const Options& o,
                      const std::string& out) {
  bool infeasible = false;
  for (const auto& st : sum.stages) infeasible = infeasible || !st.hasBest || !st.best.feasible;
  if (!infeasible) return 0;
  if (sum.stages.size() > 1) {
    // A schedule (the top-speed mode): which speeds made it; on an envelope, which grid points.
    const bool grid = sum.stages.front().onGrid;
    const std::string unit = grid ? " (v_x m/s, v_y m/s, omega_z rad/s)" : " m/s";
    std::string ok, bad;
    for (const auto& st : sum.stages) {
      std::string& list = st.hasBest && st.best.feasible ? ok : bad;
      list +=
          (list.empty() ? "" : ", ") + (grid ? "(" + io::significant(st.speed) + ", " + io::significant(st.lateral) +
                                                   ", " + io::significant(st.yawRate) + ")"
                                             : io::significant(st.speed));
    }
    std::cerr << "tune: feasible at " << (ok.empty() ? std::string("no stage") : ok + unit) << "; INFEASIBLE at " << bad
              << unit;
    if (!sum.untunedSpeeds.empty())
      std::cerr << "; not tuned: " << sum.untunedText()
                << " (stop_at_infeasible: the stages above start from a failing trot)";
    std::cerr << ": ";
  } else {
    std::cerr << "tune: the best is INFEASIBLE: ";
  }
  bool fell = false, cycle = false;
  for (const auto& st : sum.stages)
    for (const auto& r : st.best.runs) {
      fell = fell || r.fell();
      cycle = cycle || (problem.constraints.maxMultiplier > 0 &&
                        !(r.terms[tune::kLimitCycle] < problem.constraints.maxMultiplier));
    }
  if (fell) std::cerr << "a run falls (summary.md says which and how); ";
  if (cycle) std::cerr << "it is not the stable limit cycle the problem asks for (constraints.max_multiplier); ";
  std::cerr << "next: more evaluations (" << continueCommand(o, out)
            << " --budget N, N above this run's), a lower speed, or gaittune replay " << out
            << "/best.yaml to watch it\n";
  return 3;
}

// What every rank checks before anything else (an MPI worker: the same checks, rank 0 reports them).
tune::Problem checkAndLoad(const Options& o) {
  if (o.threads < 0 || o.threads > kMaxThreads)
    throw InputError("", "--threads", std::string(kThreadsExpected) + " (got " + std::to_string(o.threads) + ")");
  if (o.resume && o.fresh) throw InputError("", "--fresh", "either --resume or --fresh, not both");
  requireInputFile(o.problem, "problem", "a problem file (problems/README.md)");
  return tune::loadProblem(o.problem);
}

// session: an MPI job's (rank 0 here), null for a single process.
// A study is never replaced or moved aside silently: --resume needs one, a new run needs none (or --fresh).
void refuseStudyMisuse(const Options& o, const std::string& store) {
  if (o.resume && !std::filesystem::exists(store))
    throw InputError(store, "--resume",
                     "an existing study store to continue (none there: check --out, or run without --resume to start "
                     "a new study)");
  if (!o.resume && std::filesystem::exists(store) && !o.fresh)
    throw InputError(store, "--resume",
                     "no study here for a new run: pass --resume to continue it, --out DIR for a new study "
                     "elsewhere, or --fresh to move it to a numbered backup and start again");
}

// --fresh: the previous study to a numbered backup, with its WAL files.
void moveStudyAside(const std::string& store) {
  const std::string backup = backupName(store);
  std::filesystem::rename(store, backup);
  for (const char* ext : {"-wal", "-shm"})
    if (std::filesystem::exists(store + ext)) std::filesystem::rename(store + ext, backup + ext);
  std::cerr << "tune: --fresh: moved the previous study " << store << " to " << backup << "\n";
}

// The progress line: rewritten in place on a terminal, one line per update otherwise.
std::function<void(const tune::Progress&)> progressLine(bool tty) {
  return [tty](const tune::Progress& p) {
    char b[256];
    std::snprintf(
        b, sizeof b, "tune%s: %d/%d evals | best %s%s | current %s | %s elapsed, ~%s left | %s",
        p.stages > 1 ? (" [stage " + std::to_string(p.stage + 1) + "/" + std::to_string(p.stages) + "]").c_str() : "",
        p.calls, p.budget, io::significant(p.best).c_str(), p.bestFeasible ? "" : " (infeasible)",
        io::significant(p.current).c_str(), clock(p.elapsed).c_str(), clock(p.remaining).c_str(), p.algorithm.c_str());
    if (tty)
      std::fprintf(stderr, "\r%s\033[K", b);
    else
      std::fprintf(stderr, "%s\n", b);
    std::fflush(stderr);
  };
}

// After the search: the outputs, the verdict and the exit code (interrupted, infeasible, an error).
int finishTune(const Options& o, const tune::Problem& problem, const tune::TuneSummary& sum,
               const tune::TuneOptions& to, const std::string& out) {
  const std::string store = to.studyPath;
  if (!sum.storeError.empty()) {
    // Outputs from an unfinished search would look like a result (and on a full disk they fail too).
    std::cerr << "gaittune: error: cannot commit evaluation " << sum.simulated + sum.cached + 1 << ": "
              << sum.storeError << "\ntune: the search stopped there; every evaluation before it is committed to "
              << store << " and the outputs in " << out
              << " are as they were. Once there is room, continue with: " << continueCommand(o, out) << "\n";
    return 1;
  }
  const tune::BestFile best = tune::makeBest(problem, sum, GAITTUNE_VERSION);
  try {
    tune::writeTuneOutputs(problem, sum, best, out, to.cycle);
  } catch (const std::exception& e) {
    // Every evaluation is already committed: say so, and how to get the outputs once the folder is fixed.
    std::cerr << "gaittune: error: cannot write the outputs in " << out << ": " << e.what()
              << "\ntune: the study store " << store << " is intact (every evaluation committed); once " << out
              << " can be written, write the outputs without simulating again: " << continueCommand(o, out) << "\n";
    return 1;
  }
  std::cout << sum.briefReport() << "\n";
  if (problem.weights.limitCycle > 0 || problem.constraints.maxMultiplier > 0) printCycleVerdict(sum, out);
  std::cout << "-> " << out << "/best.yaml, summary.md, convergence.csv\n";
  if (!best.stages.empty()) writeReportOrWarn(out);
  if (sum.interrupted) {
    const int sig = gSignal.load();
    std::cerr << "tune: interrupted"
              << (sig == SIGTERM  ? " (SIGTERM)"
                  : sig == SIGINT ? " (Ctrl-C)"
                                  : "")
              << "; everything so far is saved. Continue with: " << continueCommand(o, out) << "\n";
    return 128 + (sig > 0 ? sig : SIGINT);  // 130 for Ctrl-C, 143 for SIGTERM
  }
  if (!sum.error.empty()) throw std::runtime_error("an evaluation failed: " + sum.error);
  return infeasibleVerdict(problem, sum, o, out);
}

int runTune(const Options& o, const mpi::Session* session) {
  tune::Problem problem = checkAndLoad(o);
  for (const std::string& n : problem.notes) std::cerr << "tune: note: " << n << "\n";
#if GAITTUNE_HAVE_MPI
  // Right after the problem, before any check that only rank 0 makes: the workers wait for this handshake, and
  // the farm's destructor releases them however this function ends.
  std::unique_ptr<mpi::Farm> farm;
  if (session && session->size() > 1)
    farm = std::make_unique<mpi::Farm>(*session, problem, mpi::Identity{tune::problemHash(problem), GAITTUNE_CODE_HASH},
                                       cycleScorerFor(problem));
#endif
  // --budget / --seed / --starts / --start-spread override the problem's optimizer (problems/README.md
  // "Command-line overrides").
  const tune::SearchOverrides given = searchOverrides(o);
  // Outputs belong where the user works, not in the installation or the source tree.
  const std::string out = o.out.empty() ? "outputs/" + problem.name : o.out;
  requireOutputFolder(out, "--out");
  const std::string store = out + "/study.sqlite";
  // One tune per study (tune::StudyLock): a study in use is refused before anything else is looked at.
  tune::StudyLock::refuseIfInUse(store);
  // A study is never replaced or moved aside silently: --resume needs one, a new run needs none (or --fresh).
  refuseStudyMisuse(o, store);
  // A resumed search is the one that was started (tune/study_rules.hpp). The study's keys are read before the lock
  // is taken (a refusal writes nothing, not even the lock file's pid).
  std::optional<std::map<std::string, std::string>> keys;
  if (o.resume) keys = tune::StudyStore::check(store);
  problem.optimizer = tune::studySearch(problem.optimizer, given, keys ? &*keys : nullptr, store, problem.file);
#if GAITTUNE_HAVE_MPI
  // The groups of ranks of the independent searches, and with them the rank-count check (exit 2 for ranks that
  // would idle), before anything is written. The tuner asks again and gets the same answer.
  const int farmGroups = farm ? farm->useGroups(problem.optimizer.starts) : 1;
#endif
  // Held until this process ends, however it ends; taken before --fresh moves anything. A tune that started
  // between the check above and here makes this throw the same "in use" error.
  const tune::StudyLock lock(store);
  if (!o.resume && o.fresh && std::filesystem::exists(store)) moveStudyAside(store);
  gStop.store(false);
  gSignal.store(0);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  const bool tty = isatty(STDERR_FILENO);
  tune::TuneOptions to;
  to.studyPath = store;
  to.resume = o.resume;
  to.threads = o.threads;
#if GAITTUNE_HAVE_MPI
  if (session) to.threads = session->threadsPerRank(o.threads);
  to.farm = farm.get();
  to.cycle = farm ? farm->cycleScorer() : cycleScorerFor(problem);
  if (farm) std::cerr << "tune: " << session->size() << " MPI ranks x " << to.threads << " thread(s) each\n";
  if (farm && problem.optimizer.starts > 1) {
    if (farmGroups > 1)
      std::cerr << "tune: " << problem.optimizer.starts << " independent searches, " << farmGroups << " at a time on "
                << farmGroups << " groups of ranks\n";
    else
      std::cerr << "tune: " << problem.optimizer.starts
                << " independent searches one after the other on all ranks (this MPI has no MPI_THREAD_SERIALIZED)\n";
  }
#else
  (void)session;
#endif
  // Every parallel part of the command within the thread count (the evaluations' arenas, and the Jacobian of the
  // best's limit-cycle check after the search, which runs outside them).
  std::optional<tbb::global_control> threadLimit;
  if (to.threads > 0) threadLimit.emplace(tbb::global_control::max_allowed_parallelism, to.threads);
  to.projectVersion = GAITTUNE_VERSION;
  to.codeHash = GAITTUNE_CODE_HASH;
  to.cancel = &gStop;
  if (!o.quiet) to.onProgress = progressLine(tty);
  std::cerr << "tune: " << problem.name << " (" << problem.controller << ", " << problem.params.size()
            << " parameters, " << problem.stageCount() << " stage(s)) -> " << out << (o.resume ? " (resume)" : "")
            << "\n";
  const tune::TuneSummary sum = tune::tune(problem, to);
  if (sum.threadHandOvers > 0)
    std::cerr << "tune: " << sum.threadHandOvers
              << " time(s) the threads of a finished search joined a search still running\n";
#if GAITTUNE_HAVE_MPI
  if (farm && farm->ranksHandedOver() > 0)
    std::cerr << "tune: " << farm->ranksHandedOver()
              << " time(s) the ranks of a finished search joined a search still running\n";
#endif
  if (tty && !o.quiet) std::fprintf(stderr, "\n");
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return finishTune(o, problem, sum, to, out);
}

int run(const Options& o) {
  const int ranks = mpi::launchedSize();
#if GAITTUNE_HAVE_MPI
  if (ranks > 0) {
    const mpi::Session session;  // MPI_Finalize when this returns, however it returns
    if (session.rank() > 0)
      return mpi::serve(
          session, [&] { return checkAndLoad(o); }, cycleScorerFor, GAITTUNE_CODE_HASH,
          session.threadsPerRank(o.threads));
    return runTune(o, &session);
  }
#else
  if (ranks > 1)
    throw InputError("", "mpirun -np " + std::to_string(ranks),
                     "a gaittune built with Open MPI (cmake -DGAITTUNE_MPI=ON, libopenmpi-dev): this one has no MPI, "
                     "so each of the " +
                         std::to_string(ranks) + " copies would run the whole study");
#endif
  return runTune(o, nullptr);
}

const Registrar reg(
    "tune", "Tune controller parameters for a problem file (NLopt; crash-safe study store)", [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("problem", o->problem, "problem file (problems/*.yaml)")->required();
      app.add_flag("--resume", o->resume, "continue the study in <out>/study.sqlite (must exist)");
      app.add_flag("--fresh", o->fresh, "start a new study where one exists, moving the old store to study.sqlite.N");
      app.add_option("--out", o->out, "output folder (default ./outputs/<problem name>, in the current directory)");
      auto* th =
          app.add_option("--threads", o->threads, "threads for the runs of one evaluation (0: all cores, at most 1024)")
              ->capture_default_str();
      app.add_flag("--quiet", o->quiet, "no progress line");
      app.add_option("--budget", o->budget,
                     "evaluations per stage, instead of optimizer.max_evaluations (on --resume: raise it to go on)");
      app.add_option("--seed", o->seed, "optimizer seed, instead of optimizer.seed (a resumed study keeps its own)");
      app.add_option("--starts", o->starts,
                     "independent searches per stage, instead of optimizer.starts (a resumed study keeps its own)");
      app.add_option("--start-spread", o->startSpread,
                     "half-width of the box the other searches' first points are drawn from, instead of "
                     "optimizer.start_spread (a resumed study keeps its own)");
      return [o, th]() {
        o->threadsGiven = th->count() > 0;
        return run(*o);
      };
    });

}  // namespace

}  // namespace gaittune::cli
