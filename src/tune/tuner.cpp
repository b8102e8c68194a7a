#include "gaittune/tune/tuner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <nlopt.hpp>
#include <sstream>
#include <thread>

#include "gaittune/common/error.hpp"
#include "gaittune/common/splitmix.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/tune/one_plus_one_es.hpp"
#include "gaittune/tune/param_space.hpp"
#include "gaittune/tune/study_rules.hpp"
#include "gaittune/tune/study_store.hpp"

namespace gaittune::tune {

namespace {
using Clock = std::chrono::steady_clock;

const char* resultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED:
      return "FTOL_REACHED";
    case nlopt::XTOL_REACHED:
      return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    case nlopt::FAILURE:
      return "FAILURE";
    case nlopt::INVALID_ARGS:
      return "INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED:
      return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP:
      return "FORCED_STOP";
    default:
      return "UNKNOWN";
  }
}

// Why a call stopped the search (an exception thrown through NLopt is always nlopt::forced_stop).
// Halted: another search of the stage stopped (optimizer.starts).
enum class Stop { None, Budget, Time, Interrupted, Error, Halted };

// One independent search of a stage (optimizer.starts): its own first point, budget, evaluator and best; r holds
// its calls numbered within it. The stage's result gathers the searches in start order.
struct Search {
  int start = 0, budget = 0;
  std::vector<double> uFirst;  // the unit point of its first call
  Stop stop = Stop::None;
  StageResult r;
  std::string error, storeError;
  // Searches at once on threads: its threads (0 when not running), which its evaluators follow and a finished
  // search's threads widen (written under the stage's share lock).
  std::atomic<int> threads{0};
};

// The ES's look-ahead calls (EsLookahead) evaluated on `workers` threads, one call per thread, taken in the order the
// search passed them. Each call's runs and its cycle score's Jacobian are tasks of an arena as wide as the search's
// threads (TBB's workers join whichever call has tasks), so when a call is done and the next wait for the search
// to pass them, the cores go to the call still running: usually an accepted one, which runs every run where the
// rejected ones are cut. A call's evaluation depends on its values and cutoff only, so the one the search later asks
// for is the one it would have computed itself. Only the search's own thread touches the study store; the workers only
// evaluate.
class Lookahead {
 public:
  Lookahead(const Evaluator& ev, int workers) : ev_(ev) {
    for (int t = 0; t < workers; ++t) threads_.emplace_back([this] { work(); });
  }
  ~Lookahead() {
    discard();
    {
      std::lock_guard<std::mutex> lock(m_);
      quit_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  void add(const std::vector<double>& unit, double cutoff, std::vector<double> values) {
    {
      std::lock_guard<std::mutex> lock(m_);
      if (find(unit, cutoff)) return;
      auto j = std::make_unique<Job>();
      j->unit = unit;
      j->cutoff = cutoff;
      j->values = std::move(values);
      jobs_.push_back(std::move(j));
    }
    cv_.notify_all();
  }
  // Waits for the call's evaluation and returns it (rethrows its exception); false if it was never passed. A stop
  // (cancel) reaches every running evaluation.
  bool take(const std::vector<double>& unit, double cutoff, const std::atomic<bool>* cancel, Evaluation& out) {
    std::unique_lock<std::mutex> lock(m_);
    Job* j = find(unit, cutoff);
    if (!j) return false;
    while (!j->done) {
      if (cancel && cancel->load())
        for (auto& x : jobs_) x->cancel.store(true);
      cv_.wait_for(lock, std::chrono::milliseconds(20));
    }
    std::unique_ptr<Job> mine;
    for (auto it = jobs_.begin(); it != jobs_.end(); ++it)
      if (it->get() == j) {
        mine = std::move(*it);
        jobs_.erase(it);
        break;
      }
    lock.unlock();
    if (mine->error) std::rethrow_exception(mine->error);
    out = std::move(mine->result);
    return true;
  }
  // After an accepted call: every passed call is stale. Running ones are stopped and waited for.
  void discard() {
    std::unique_lock<std::mutex> lock(m_);
    for (auto& x : jobs_) x->cancel.store(true);
    cv_.wait(lock, [this] {
      for (auto& x : jobs_)
        if (x->started && !x->done) return false;
      return true;
    });
    jobs_.clear();
  }

 private:
  struct Job {
    std::vector<double> unit, values;
    double cutoff = 0;
    std::atomic<bool> cancel{false};
    bool started = false, done = false;
    Evaluation result;
    std::exception_ptr error;
  };
  Job* find(const std::vector<double>& unit, double cutoff) {  // under the lock; exact bits
    for (auto& j : jobs_)
      if (j->unit == unit && std::memcmp(&j->cutoff, &cutoff, sizeof cutoff) == 0) return j.get();
    return nullptr;
  }
  void work() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      Job* j = nullptr;
      cv_.wait(lock, [&] {
        if (quit_) return true;
        for (auto& x : jobs_)
          if (!x->started) {
            j = x.get();
            return true;
          }
        return false;
      });
      if (!j) return;  // quit
      j->started = true;
      lock.unlock();
      Evaluation e;
      std::exception_ptr err;
      try {
        e = ev_.evaluate(j->values, &j->cancel, j->cutoff);
      } catch (...) {
        err = std::current_exception();
      }
      lock.lock();
      j->result = std::move(e);
      j->error = err;
      j->done = true;
      cv_.notify_all();
    }
  }
  const Evaluator& ev_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::unique_ptr<Job>> jobs_;
  std::vector<std::thread> threads_;
  bool quit_ = false;
};

}  // namespace

namespace {
// The one rule of both better()s: feasible first, then the lower objective.
template <class T>
bool feasibleThenLower(const T& a, const T& b) {
  if (a.feasible != b.feasible) return a.feasible;
  return a.objective < b.objective;
}
}  // namespace

bool better(const Evaluation& a, const Evaluation& b) { return feasibleThenLower(a, b); }
bool better(const CallRecord& a, const CallRecord& b) { return feasibleThenLower(a, b); }

std::string problemHash(const Problem& p) {
  std::string t = p.text;
  if (!p.baseParamsFile.empty()) t += "\n--- base_params ---\n" + io::readFile(p.baseParamsFile);
  // The robot is part of the problem: an edited URDF or robot YAML makes every stored point another robot's.
  if (!p.model.empty()) t += "\n--- model ---\n" + io::readFile(p.model);
  if (!p.robotConfig.empty()) t += "\n--- robot ---\n" + io::readFile(p.robotConfig);
  return textHash(t);
}

std::string TuneSummary::briefReport() const {
  std::ostringstream s;
  int raced = 0;
  for (const auto& st : stages) raced += st.cut;
  s << "tune: " << calls << " calls (" << simulated << " simulated, " << cached << " from the store";
  if (raced > 0) s << "; " << raced << " raced";
  s << ") in " << io::significant(wallSeconds) << " s";
  if (interrupted) s << ", interrupted";
  if (!error.empty()) s << ", stopped by an error: " << error;
  for (const auto& st : stages) {
    s << "\n  stage " << st.stage;
    if (std::isfinite(st.speed)) s << " (" << io::significant(st.speed) << " m/s)";
    if (st.hasBest)
      s << ": best " << io::significant(st.best.objective) << (st.best.feasible ? " (feasible)" : " (INFEASIBLE)")
        << " at call " << st.bestCall << " of " << st.calls << ", initial " << io::significant(st.initial.objective);
    else
      s << ": no evaluation";
  }
  return s.str();
}

TuneSummary tune(const Problem& problem, const TuneOptions& options) {
  const auto wall0 = Clock::now();
  TuneSummary sum;
  const std::string hash = problemHash(problem);
  // A study is never replaced silently: a new study needs a path without one (the command line's --fresh moves an
  // old one to a numbered backup first), a resumed one needs it to exist.
  if (!options.resume && std::filesystem::exists(options.studyPath))
    throw InputError(options.studyPath, "resume", "no existing study for a new one (resume it or move it away)");
  if (options.resume && !std::filesystem::exists(options.studyPath))
    throw InputError(options.studyPath, "resume", "an existing study store to resume");
  StudyStore store(options.studyPath, {{"problem_name", problem.name},
                                       {"problem_file", problem.file},
                                       {"problem_hash", hash},
                                       {"project_version", options.projectVersion},
                                       {"code_hash", options.codeHash},
                                       {"seed", std::to_string(problem.optimizer.seed)},
                                       {"starts", std::to_string(problem.optimizer.starts)},
                                       {"start_spread", io::shortest(problem.optimizer.startSpread)},
                                       {"max_evaluations", std::to_string(problem.optimizer.maxEvaluations)}});
  // A resumed search is the one that was started (the same rules as the command line's, study_rules.hpp).
  {
    const auto keys = store.metaTable();
    studySearch(problem.optimizer, SearchOverrides::of(problem.optimizer), options.resume ? &keys : nullptr,
                options.studyPath, problem.file);
  }
  store.setMeta("max_evaluations", std::to_string(problem.optimizer.maxEvaluations));
  std::vector<std::string> names;
  for (const auto& t : problem.params) names.push_back(t.name);
  const OptimizerSpec& os = problem.optimizer;
  const int n = static_cast<int>(problem.params.size());
  double simulatedWall = 0;  // for the time estimate

  std::vector<double> start = problem.initialValues();
  // The independent searches of a stage (optimizer.starts) run at once: one per thread with its share of the
  // threads, or on a farm one per group of ranks (as many groups as the farm can make, at most one per search).
  const int starts = os.starts;
  const int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int concurrent =
      options.farm ? std::clamp(options.farm->useGroups(starts), 1, starts) : std::min(starts, threads);
  // On threads, pool thread t brings threads / concurrent of them, the first ones the remainder.
  const bool sharing = concurrent > 1 && !options.farm;
  auto shareOf = [&](int t) { return threads / concurrent + (t < threads % concurrent ? 1 : 0); };
  for (int stage = 0; stage < problem.stageCount(); ++stage) {
    StageResult st;
    st.stage = stage;
    st.speed = problem.speeds.empty() ? NAN : problem.speeds[stage];
    st.initialValues = start;
    std::vector<TunedParam> tp = problem.params;
    for (int i = 0; i < n; ++i) tp[i].initial = std::clamp(start[i], tp[i].lo, tp[i].hi);
    const ParamSpace space(tp);
    const int budget = os.maxEvaluations;

    std::vector<double> uStart(n), startValues(n);
    for (int i = 0; i < n; ++i) {
      startValues[i] = tp[i].initial;
      uStart[i] = std::clamp(space.toUnit(i, tp[i].initial), 0.0, 1.0);
    }
    // Search k's budget (the stage's split evenly, the first ones taking the remainder) and first point: the stage's
    // start for the first, else a point drawn uniformly in the box of half-width start_spread around it.
    std::vector<Search> searches(starts);
    for (int k = 0; k < starts; ++k) {
      Search& s = searches[k];
      s.start = k;
      s.budget = budget / starts + (k < budget % starts ? 1 : 0);
      s.uFirst = uStart;
      if (k == 0) continue;
      SplitMix64 draw{os.seed * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL * static_cast<std::uint64_t>(stage) +
                      static_cast<std::uint64_t>(k)};
      for (double& v : s.uFirst) {
        const double lo = std::max(0.0, v - os.startSpread), hi = std::min(1.0, v + os.startSpread);
        v = lo + (hi - lo) * draw.unit();
      }
    }
    std::mutex storeMutex;          // the store is one SQLite connection
    std::mutex progressMutex;       // sum's counters, the stage's running best and onProgress
    std::atomic<bool> halt{false};  // a search stopped by an interrupt, an error or the time limit stops the others
    int stageCalls = 0;
    Evaluation stageBest;
    bool stageHasBest = false;
    // The searches' threads (sharing): a pool thread with no search left to start gives its threads, and any it was
    // given, to the running searches with the fewest, one at a time, from their next evaluation on.
    std::mutex shareMutex;
    int nextSearch = 0;
    auto giveThreads = [&](int spare) {  // under shareMutex
      bool given = false;
      for (; spare > 0; --spare) {
        Search* to = nullptr;
        for (Search& o : searches)
          if (o.threads > 0 && (!to || o.threads < to->threads)) to = &o;
        if (!to) break;
        ++to->threads;
        given = true;
      }
      if (given) ++sum.threadHandOvers;
    };
    // Pool thread (share `mine`) ends search `done` (-1: none yet) and takes the next one (-1: none left), in one
    // step, so that a search still to start or still running always holds the threads it will be given.
    auto takeNext = [&](int done, int mine) {
      std::lock_guard<std::mutex> lock(shareMutex);
      int spare = 0;
      if (done >= 0) {
        spare = searches[done].threads - mine;  // the threads it was given
        searches[done].threads = 0;
      }
      const int k = nextSearch < starts ? nextSearch++ : -1;
      if (k >= 0)
        searches[k].threads = mine;
      else
        spare += mine;
      if (spare > 0) giveThreads(spare);
      return k;
    };

    // group: the farm's group of ranks this search's runs go to (one per search running at once).
    auto runSearch = [&](Search& s, int group) {
      StageResult& r = s.r;
      Stop& stop = s.stop;
      Evaluator ev(problem, stage, options.threads, options.cycle);
      if (sharing) ev.followThreads(&s.threads);
      ev.useFarm(options.farm, group);
      const std::vector<Scenario>& scen = ev.scenarios();
      const std::string label = starts > 1 ? "start " + std::to_string(s.start + 1) + ": " : "";
      std::string algorithm = label + "initial";
      auto stopAll = [&](Stop why) {
        stop = why;
        halt.store(true);
        throw nlopt::forced_stop();
      };
      // The ES's look-ahead (set while the ES runs with 2 or more threads): f takes a passed call's evaluation.
      std::unique_ptr<Evaluator> aheadEv;
      std::unique_ptr<Lookahead> ahead;
      // cutoff: the ES's current value (racing, Evaluator::evaluate); +inf for NLopt, which needs every value.
      auto f = [&](const std::vector<double>& u, double cutoff) -> double {
        if (options.cancel && options.cancel->load()) stopAll(Stop::Interrupted);
        if (halt.load()) {
          stop = Stop::Halted;
          throw nlopt::forced_stop();
        }
        if (r.calls >= s.budget) {
          stop = Stop::Budget;
          throw nlopt::forced_stop();
        }
        if (os.maxTime > 0 && std::chrono::duration<double>(Clock::now() - wall0).count() > os.maxTime)
          stopAll(Stop::Time);
        std::vector<double> x(u);
        for (double& v : x) v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.5;
        if (!os.race) cutoff = std::numeric_limits<double>::infinity();
        Evaluation e;
        std::optional<Evaluation> hit;
        {
          std::lock_guard<std::mutex> lock(storeMutex);
          hit = store.find(stage, x);
        }
        // A stored cut only answers a call it also decides (its bound above this cutoff); else it is re-run in full.
        const bool replace = hit && hit->cut && !(hit->objective > cutoff);
        const bool stored = hit && !replace;
        if (stored) {
          e = std::move(*hit);
        } else {
          try {
            // The start point with its exact values (the unit-box round trip may move a log value by an ulp).
            if (!(ahead && ahead->take(x, cutoff, options.cancel, e)))
              e = ev.evaluate(x == uStart ? startValues : space.fromUnit(x), options.cancel, cutoff);
          } catch (const Interrupted&) {
            stopAll(Stop::Interrupted);
          } catch (const std::exception& ex) {
            s.error = ex.what();
            stopAll(Stop::Error);
          }
          e.unit = x;
          try {
            std::lock_guard<std::mutex> lock(storeMutex);
            if (replace) store.remove(stage, x);
            store.add(stage, st.speed, e, names, scen);
          } catch (const std::exception& ex) {
            s.storeError = ex.what();
            stopAll(Stop::Error);
          }
          ++r.simulated;
        }
        ++r.calls;
        if (e.cut) ++r.cut;
        if (r.calls == 1) r.initial = e;
        if (!r.hasBest || better(e, r.best)) {
          r.best = e;
          r.bestCall = r.calls;
          r.hasBest = true;
        }
        CallRecord rec{r.calls,    stage,    algorithm,     e.objective, r.best.objective,
                       e.feasible, e.cached, e.wallSeconds, e.values,    e.cut};
        rec.start = s.start;
        r.log.push_back(rec);
        std::lock_guard<std::mutex> lock(progressMutex);
        ++sum.calls;
        if (stored) {
          ++sum.cached;
        } else {
          ++sum.simulated;
          simulatedWall += e.wallSeconds;
        }
        ++stageCalls;
        if (!stageHasBest || better(e, stageBest)) {
          stageBest = e;
          stageHasBest = true;
        }
        if (options.onProgress) {
          Progress p;
          p.stage = stage;
          p.stages = problem.stageCount();
          p.calls = stageCalls;
          p.budget = budget;
          p.simulated = sum.simulated;
          p.cached = sum.cached;
          p.current = e.objective;
          p.best = stageBest.objective;
          p.bestFeasible = stageBest.feasible;
          p.elapsed = std::chrono::duration<double>(Clock::now() - wall0).count();
          const double perCall = sum.simulated ? simulatedWall / sum.simulated : NAN;
          const int left = (budget - stageCalls) + (problem.stageCount() - stage - 1) * budget;
          p.remaining = perCall * left / concurrent;
          p.algorithm = algorithm;
          options.onProgress(p);
        }
        return e.objective;
      };

      // 1. The first point, always first: the study shows where the search started.
      try {
        f(s.uFirst, std::numeric_limits<double>::infinity());
      } catch (const nlopt::forced_stop&) {
      }

      // 2. The chain, then 3. restarts of its last algorithm. Search k's seeds are the first search's shifted by k.
      const auto k = static_cast<std::uint64_t>(s.start);
      SplitMix64 rng{os.seed * 0x2545f4914f6cdd1dULL + static_cast<std::uint64_t>(stage) + 0xbf58476d1ce4e5b9ULL * k};
      const int chain = static_cast<int>(os.algorithms.size());
      double cumulative = 0;
      for (int run = 0; run < chain + os.restarts && stop == Stop::None; ++run) {
        const bool restart = run >= chain;
        const std::string name = os.algorithms[std::min(run, chain - 1)];
        const std::uint64_t seed = os.seed + 7919ULL * stage + 104729ULL * run + 1299709ULL * k;
        int share;
        if (!restart) {
          cumulative += os.budgetSplit[run];
          const int upTo = run == chain - 1 && os.restarts == 0 ? s.budget
                           : run == chain - 1
                               ? static_cast<int>(std::lround(cumulative * s.budget / (1.0 + os.restarts)))
                               : static_cast<int>(std::lround(cumulative * s.budget));
          // With restarts the last algorithm's share is split between its first run and the restarts.
          share = upTo - r.calls;
        } else {
          const int left = chain + os.restarts - run;
          share = (s.budget - r.calls) / left;
        }
        if (share < 1) continue;
        std::vector<double> x = r.best.unit.empty() ? s.uFirst : r.best.unit;
        if (restart) {
          for (double& v : x) {
            const double d = rng.unit();
            v = std::clamp(v + os.initialStep * (2 * d - 1), 0.0, 1.0);
          }
        }
        algorithm = label + (restart ? name + " restart " + std::to_string(run - chain + 1) : name);
        const int before = r.calls;
        if (name == kOnePlusOneEs) {
          // gaittune's own search (one_plus_one_es.hpp): the same callback, budget and seed scheme as NLopt's.
          EsOptions eo;
          eo.maxCalls = share;
          eo.initialStep = os.initialStep;
          eo.seed = seed;
          std::string result = "MAXEVAL_REACHED";
          EsLookahead look;
          if (options.esLookahead && !options.farm && ev.threads() > 1) {
            // As wide as the search: an accepted call's runs, on one thread, were 19 s of the default search's 92.
            aheadEv = std::make_unique<Evaluator>(problem, stage, ev.threads(), options.cycle);
            if (sharing) aheadEv->followThreads(&s.threads);
            ahead = std::make_unique<Lookahead>(*aheadEv, ev.threads());
            // One call ahead per thread: deeper look-aheads (8 on 2 threads) measured no faster and waste more of
            // the calls an accepted one discards.
            look.depth = ev.threads();
            look.prefetch = [&](const std::vector<std::vector<double>>& calls, double cutoff) {
              if (!os.race) cutoff = std::numeric_limits<double>::infinity();
              for (std::vector<double> c : calls) {
                for (double& v : c) v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.5;  // as f does
                // f answers a stored call from the store (a stored cut that does not decide it is re-run).
                std::optional<Evaluation> hit;
                {
                  std::lock_guard<std::mutex> lock(storeMutex);
                  hit = store.find(stage, c);
                }
                if (hit && !(hit->cut && !(hit->objective > cutoff))) continue;
                ahead->add(c, cutoff, c == uStart ? startValues : space.fromUnit(c));
              }
            };
            look.discard = [&] { ahead->discard(); };
          }
          try {
            const EsSummary es = minimiseOnePlusOneEs(CutoffObjective(f), x, eo, look);
            result += " (" + std::to_string(es.successes) + " accepted, final step " + io::shortest(es.finalStep) + ")";
          } catch (const nlopt::forced_stop&) {
            result = stop == Stop::Budget ? "MAXEVAL_REACHED (own budget)" : "FORCED_STOP";
            if (stop == Stop::Budget) stop = Stop::None;
          }
          ahead.reset();  // stops and joins the look-ahead's calls beyond the end
          aheadEv.reset();
          r.algorithmResults.push_back(algorithm + ": " + result + " (" + std::to_string(r.calls - before) + " calls)");
          continue;
        }
        nlopt::opt o(static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(name.c_str())),
                     static_cast<unsigned>(n));
        o.set_lower_bounds(std::vector<double>(n, 0.0));
        o.set_upper_bounds(std::vector<double>(n, 1.0));
        o.set_min_objective(
            [](unsigned nn, const double* x, double*, void* d) {
              auto& fn = *static_cast<decltype(f)*>(d);
              return fn(std::vector<double>(x, x + nn), std::numeric_limits<double>::infinity());
            },
            &f);
        o.set_maxeval(share);
        if (os.maxTime > 0) {
          const double left = os.maxTime - std::chrono::duration<double>(Clock::now() - wall0).count();
          if (left <= 0) {
            stop = Stop::Time;
            halt.store(true);
            break;
          }
          o.set_maxtime(left);
        }
        if (os.xtolRel > 0) o.set_xtol_rel(os.xtolRel);
        if (os.ftolRel > 0) o.set_ftol_rel(os.ftolRel);
        if (os.ftolAbs > 0) o.set_ftol_abs(os.ftolAbs);
        if (os.population > 0) o.set_population(static_cast<unsigned>(os.population));
        if (name.rfind("LN_", 0) == 0) {
          // Steps that stay inside the box (BOBYQA refuses a step beyond half a range).
          std::vector<double> dx(n);
          for (int i = 0; i < n; ++i) dx[i] = std::min(os.initialStep, 0.5);
          o.set_initial_step(dx);
        }
        // NLopt's generator is thread-local (each search seeds its own thread's).
        nlopt::srand(static_cast<unsigned long>(seed));
        std::string result;
        try {
          double fx = 0;
          result = resultName(o.optimize(x, fx));
        } catch (const nlopt::forced_stop&) {
          result = stop == Stop::Budget ? "MAXEVAL_REACHED (own budget)" : "FORCED_STOP";
          if (stop == Stop::Budget) stop = Stop::None;
        } catch (const nlopt::roundoff_limited&) {
          result = "ROUNDOFF_LIMITED";
        } catch (const std::invalid_argument& e) {
          throw InputError(problem.file, "optimizer",
                           std::string("arguments NLopt accepts for ") + name + " (" + e.what() + ")");
        } catch (const std::runtime_error& e) {
          result = std::string("FAILURE: ") + e.what();
        }
        r.algorithmResults.push_back(algorithm + ": " + result + " (" + std::to_string(r.calls - before) + " calls)");
        if (o.last_optimize_result() == nlopt::MAXTIME_REACHED) {
          stop = Stop::Time;
          halt.store(true);
        }
      }
    };

    if (options.farm && stage > 0) options.farm->useGroups(starts);  // the groups as they were (searchDone)
    if (concurrent == 1) {
      for (Search& s : searches) runSearch(s, 0);
    } else {
      // An exception that is not a stop (NLopt refusing the problem) ends every search and is rethrown here.
      std::vector<std::exception_ptr> failed(starts);
      std::vector<std::thread> pool;
      for (int t = 0; t < concurrent; ++t)
        pool.emplace_back([&, t] {
          const int mine = sharing ? shareOf(t) : 0;
          for (int k = takeNext(-1, mine); k >= 0; k = takeNext(k, mine)) {
            try {
              runSearch(searches[k], t);
            } catch (...) {
              failed[k] = std::current_exception();
              halt.store(true);
            }
          }
          if (options.farm) options.farm->searchDone(t);  // its ranks may help the searches still running
        });
      for (std::thread& t : pool) t.join();
      for (const std::exception_ptr& e : failed)
        if (e) std::rethrow_exception(e);
    }

    // The stage's result: the searches' calls in start order, numbered through, with the stage's best so far.
    bool halted = false;
    for (Search& s : searches) {
      StageResult& r = s.r;
      if (s.stop == Stop::Error && sum.error.empty()) sum.error = s.error;
      if (!s.storeError.empty() && sum.storeError.empty()) sum.storeError = s.storeError;
      sum.interrupted |= s.stop == Stop::Interrupted;
      sum.timeLimited |= s.stop == Stop::Time;
      halted |= s.stop == Stop::Interrupted || s.stop == Stop::Error || s.stop == Stop::Time;
      if (s.start == 0) st.initial = r.initial;
      if (r.hasBest && (!st.hasBest || better(r.best, st.best))) {
        st.best = r.best;
        st.bestCall = st.calls + r.bestCall;
        st.hasBest = true;
      }
      st.calls += r.calls;
      st.simulated += r.simulated;
      st.cut += r.cut;
      for (CallRecord& c : r.log) st.log.push_back(std::move(c));
      for (std::string& a : r.algorithmResults) st.algorithmResults.push_back(std::move(a));
    }
    const CallRecord* running = nullptr;
    for (size_t i = 0; i < st.log.size(); ++i) {
      CallRecord& c = st.log[i];
      c.call = static_cast<int>(i) + 1;
      if (!running || better(c, *running)) running = &c;
      c.bestSoFar = running->objective;
    }
    sum.stages.push_back(std::move(st));
    if (halted) break;
    // Warm start of the next speed from this one's best.
    if (sum.stages.back().hasBest) start = sum.stages.back().best.values;
  }
  sum.wallSeconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  return sum;
}

}  // namespace gaittune::tune
