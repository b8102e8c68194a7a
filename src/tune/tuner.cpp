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

std::string stageCommandText(const StageResult& st) {
  if (!std::isfinite(st.speed)) return "";
  std::string t = io::significant(st.speed) + " m/s";
  if (st.onGrid)
    t += ", lateral " + io::significant(st.lateral) + " m/s, yaw " + io::significant(st.yawRate) + " rad/s";
  return t;
}

std::string TuneSummary::untunedText() const {
  std::string t;
  for (double v : untunedSpeeds) t += (t.empty() ? "" : ", ") + io::significant(v);
  return t.empty() ? t : t + " m/s";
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
    if (std::isfinite(st.speed)) s << " (" << stageCommandText(st) << ")";
    if (st.hasBest)
      s << ": best " << io::significant(st.best.objective) << (st.best.feasible ? " (feasible)" : " (INFEASIBLE)")
        << " at call " << st.bestCall << " of " << st.calls << ", initial " << io::significant(st.initial.objective);
    else
      s << ": no evaluation";
  }
  if (!untunedSpeeds.empty())
    s << "\n  not tuned (stop_at_infeasible: stage " << stages.back().stage << " ended infeasible): " << untunedText();
  return s.str();
}

namespace {

// What every stage of a tune shares: the problem, the options, the store and the summary being filled.
struct TuneRun {
  TuneRun(const Problem& p, const TuneOptions& o, StudyStore& st, TuneSummary& s)
      : problem(p), options(o), store(st), sum(s), wall0(Clock::now()) {}
  const Problem& problem;
  const TuneOptions& options;
  StudyStore& store;
  TuneSummary& sum;
  std::vector<std::string> names;  // the tuned parameters, problem order
  Clock::time_point wall0;
  int threads = 1, concurrent = 1;  // the tune's threads; searches of a stage at once
  bool sharing = false;             // searches at once on threads (not on a farm), each with its share of them
  double simulatedWall = 0;         // for the time estimate
  std::mutex storeMutex;            // the store is one SQLite connection
  std::mutex progressMutex;         // sum's counters, the stage's running best and onProgress
};

// One stage (one speed of a gain schedule, or the single stage): its independent searches (optimizer.starts), run
// at once on the threads or the farm's groups of ranks, or one after the other, and gathered into its result.
class StageRun {
 public:
  // candidates: the points the stage may start from (an envelope's, Problem::warmFrom); with more than one, each is
  // evaluated at the stage's command first, and the searches start from the best of them.
  StageRun(TuneRun& t, int stage, std::vector<std::vector<double>> candidates);
  StageResult run();

 private:
  // One call of a search: the store's value, the look-ahead's or a fresh evaluation, committed and logged.
  double call(Search& s, const Evaluator& ev, Lookahead* ahead, const std::vector<double>& u, double cutoff,
              const std::string& algorithm);
  void startAt(size_t candidate);
  void chooseStart();
  void runSearch(Search& s, int group);
  void runEs(Search& s, Evaluator& ev, const std::string& algorithm, int share, std::vector<double> x,
             std::uint64_t seed);
  void runNlopt(Search& s, const std::string& name, const std::string& algorithm, int share, std::vector<double> x,
                std::uint64_t seed, const std::function<double(const std::vector<double>&, double)>& f);
  void runAtOnce();
  int takeNext(int done, int mine);
  void giveThreads(int spare);
  void progress(double current, const std::string& algorithm);
  [[noreturn]] void stopAll(Search& s, Stop why);
  StageResult gather();
  // The prefix naming search s in progress lines where there are several ("start 2: ").
  std::string searchLabel(const Search& s) const {
    return os_.starts > 1 ? "start " + std::to_string(s.start + 1) + ": " : "";
  }
  // A candidate start with its exact values (the unit-box round trip may move a log value by an ulp).
  std::vector<double> valuesAt(const std::vector<double>& x) const {
    for (size_t k = 0; k < candidateUnits_.size(); ++k)
      if (x == candidateUnits_[k]) return candidates_[k];
    return space_.fromUnit(x);
  }

  TuneRun& t_;
  const OptimizerSpec& os_;
  const int stage_, budget_;
  StageResult st_;
  ParamSpace space_;
  std::vector<std::vector<double>> candidates_, candidateUnits_;  // clamped to the bounds
  std::vector<Search> searches_;
  std::atomic<bool> halt_{false};  // a search stopped by an interrupt, an error or the time limit stops the others
  int stageCalls_ = 0;
  Evaluation stageBest_;
  bool stageHasBest_ = false;
  std::mutex shareMutex_;  // the searches' threads
  int nextSearch_ = 0;
};

StageRun::StageRun(TuneRun& t, int stage, std::vector<std::vector<double>> candidates)
    : t_(t),
      os_(t.problem.optimizer),
      stage_(stage),
      budget_(t.problem.stageBudget(stage)),
      space_(t.problem.params),
      searches_(t.problem.optimizer.starts) {
  st_.stage = stage;
  st_.speed = t.problem.stageSpeed(stage);
  if (!t.problem.envelope.empty()) {
    st_.onGrid = true;
    st_.lateral = t.problem.envelope[stage].vy;
    st_.yawRate = t.problem.envelope[stage].wz;
  }
  const std::vector<TunedParam>& tp = t.problem.params;
  for (std::vector<double>& c : candidates) {
    for (size_t i = 0; i < tp.size(); ++i) c[i] = std::clamp(c[i], tp[i].lo, tp[i].hi);
    std::vector<double> u = space_.toUnit(c);
    for (double& v : u) v = std::clamp(v, 0.0, 1.0);
    candidateUnits_.push_back(std::move(u));
  }
  candidates_ = std::move(candidates);
  const int starts = os_.starts;
  for (int k = 0; k < starts; ++k) {
    Search& s = searches_[k];
    s.start = k;
    s.budget = budget_ / starts + (k < budget_ % starts ? 1 : 0);
  }
  startAt(0);
}

// Search k's budget (the stage's split evenly, the first ones taking the remainder) and first point: the stage's
// start for the first, else a point drawn uniformly in the box of half-width start_spread around it.
void StageRun::startAt(size_t candidate) {
  st_.initialValues = candidates_[candidate];
  for (int k = 0; k < os_.starts; ++k) {
    Search& s = searches_[k];
    s.uFirst = candidateUnits_[candidate];
    if (k == 0) continue;
    SplitMix64 draw{os_.seed * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL * static_cast<std::uint64_t>(stage_) +
                    static_cast<std::uint64_t>(k)};
    for (double& v : s.uFirst) {
      const double lo = std::max(0.0, v - os_.startSpread), hi = std::min(1.0, v + os_.startSpread);
      v = lo + (hi - lo) * draw.unit();
    }
  }
}

// Each candidate start evaluated at the stage's command, as the first calls of the first search (its budget pays
// for them); the searches then start from the best, its evaluation the stage's initial one.
void StageRun::chooseStart() {
  const TuneOptions& o = t_.options;
  Search& s = searches_[0];
  Evaluator ev(t_.problem, stage_, o.threads, o.cycle);
  ev.useFarm(o.farm, 0);
  try {
    for (size_t k = 0; k < candidates_.size(); ++k)
      call(s, ev, nullptr, candidateUnits_[k], std::numeric_limits<double>::infinity(),
           searchLabel(s) + "start candidate " + std::to_string(k + 1));
  } catch (const nlopt::forced_stop&) {
  }
  if (!s.r.hasBest) return;
  s.r.initial = s.r.best;
  for (size_t k = 0; k < candidates_.size(); ++k)
    if (candidateUnits_[k] == s.r.best.unit) startAt(k);
}

void StageRun::stopAll(Search& s, Stop why) {
  s.stop = why;
  halt_.store(true);
  throw nlopt::forced_stop();
}

// cutoff: the ES's current value (racing, Evaluator::evaluate); +inf for NLopt, which needs every value.
double StageRun::call(Search& s, const Evaluator& ev, Lookahead* ahead, const std::vector<double>& u, double cutoff,
                      const std::string& algorithm) {
  const TuneOptions& o = t_.options;
  StageResult& r = s.r;
  if (o.cancel && o.cancel->load()) stopAll(s, Stop::Interrupted);
  if (halt_.load()) {
    s.stop = Stop::Halted;
    throw nlopt::forced_stop();
  }
  if (r.calls >= s.budget) {
    s.stop = Stop::Budget;
    throw nlopt::forced_stop();
  }
  if (os_.maxTime > 0 && std::chrono::duration<double>(Clock::now() - t_.wall0).count() > os_.maxTime)
    stopAll(s, Stop::Time);
  std::vector<double> x(u);
  for (double& v : x) v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.5;
  if (!os_.race) cutoff = std::numeric_limits<double>::infinity();
  Evaluation e;
  std::optional<Evaluation> hit;
  {
    std::lock_guard<std::mutex> lock(t_.storeMutex);
    hit = t_.store.find(stage_, x);
  }
  // A stored cut only answers a call it also decides (its bound above this cutoff); else it is re-run in full.
  const bool replace = hit && hit->cut && !(hit->objective > cutoff);
  const bool stored = hit && !replace;
  if (stored) {
    e = std::move(*hit);
  } else {
    try {
      // The start point with its exact values (the unit-box round trip may move a log value by an ulp).
      if (!(ahead && ahead->take(x, cutoff, o.cancel, e))) e = ev.evaluate(valuesAt(x), o.cancel, cutoff);
    } catch (const Interrupted&) {
      stopAll(s, Stop::Interrupted);
    } catch (const std::exception& ex) {
      s.error = ex.what();
      stopAll(s, Stop::Error);
    }
    e.unit = x;
    try {
      std::lock_guard<std::mutex> lock(t_.storeMutex);
      if (replace) t_.store.remove(stage_, x);
      t_.store.add(stage_, st_.speed, e, t_.names, ev.scenarios());
    } catch (const std::exception& ex) {
      s.storeError = ex.what();
      stopAll(s, Stop::Error);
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
  CallRecord rec{r.calls,    stage_,   algorithm,     e.objective, r.best.objective,
                 e.feasible, e.cached, e.wallSeconds, e.values,    e.cut};
  rec.start = s.start;
  r.log.push_back(rec);
  std::lock_guard<std::mutex> lock(t_.progressMutex);
  ++t_.sum.calls;
  if (stored) {
    ++t_.sum.cached;
  } else {
    ++t_.sum.simulated;
    t_.simulatedWall += e.wallSeconds;
  }
  ++stageCalls_;
  if (!stageHasBest_ || better(e, stageBest_)) {
    stageBest_ = e;
    stageHasBest_ = true;
  }
  progress(e.objective, algorithm);
  return e.objective;
}

void StageRun::progress(double current, const std::string& algorithm) {  // under progressMutex
  if (!t_.options.onProgress) return;
  const TuneSummary& sum = t_.sum;
  Progress p;
  p.stage = stage_;
  p.stages = t_.problem.stageCount();
  p.calls = stageCalls_;
  p.budget = budget_;
  p.simulated = sum.simulated;
  p.cached = sum.cached;
  p.current = current;
  p.best = stageBest_.objective;
  p.bestFeasible = stageBest_.feasible;
  p.elapsed = std::chrono::duration<double>(Clock::now() - t_.wall0).count();
  const double perCall = sum.simulated ? t_.simulatedWall / sum.simulated : NAN;
  int left = budget_ - stageCalls_;
  for (int k = stage_ + 1; k < t_.problem.stageCount(); ++k) left += t_.problem.stageBudget(k);
  p.remaining = perCall * left / t_.concurrent;
  p.algorithm = algorithm;
  t_.options.onProgress(p);
}

// The first point, then the chain, then restarts of its last algorithm. group: the farm's group of ranks this
// search's runs go to (one per search running at once). Search k's seeds are the first search's shifted by k.
void StageRun::runSearch(Search& s, int group) {
  const TuneOptions& o = t_.options;
  StageResult& r = s.r;
  Evaluator ev(t_.problem, stage_, o.threads, o.cycle);
  if (t_.sharing) ev.followThreads(&s.threads);
  ev.useFarm(o.farm, group);
  const std::string label = searchLabel(s);
  try {
    if (r.calls == 0) call(s, ev, nullptr, s.uFirst, std::numeric_limits<double>::infinity(), label + "initial");
  } catch (const nlopt::forced_stop&) {
  }
  const auto k = static_cast<std::uint64_t>(s.start);
  SplitMix64 rng{os_.seed * 0x2545f4914f6cdd1dULL + static_cast<std::uint64_t>(stage_) + 0xbf58476d1ce4e5b9ULL * k};
  const int chain = static_cast<int>(os_.algorithms.size());
  double cumulative = 0;
  for (int run = 0; run < chain + os_.restarts && s.stop == Stop::None; ++run) {
    const bool restart = run >= chain;
    const std::string name = os_.algorithms[std::min(run, chain - 1)];
    const std::uint64_t seed = os_.seed + 7919ULL * stage_ + 104729ULL * run + 1299709ULL * k;
    int share;
    if (!restart) {
      cumulative += os_.budgetSplit[run];
      // With restarts the last algorithm's share is split between its first run and the restarts.
      const int upTo = run == chain - 1 && os_.restarts == 0 ? s.budget
                       : run == chain - 1 ? static_cast<int>(std::lround(cumulative * s.budget / (1.0 + os_.restarts)))
                                          : static_cast<int>(std::lround(cumulative * s.budget));
      share = upTo - r.calls;
    } else {
      share = (s.budget - r.calls) / (chain + os_.restarts - run);
    }
    if (share < 1) continue;
    std::vector<double> x = r.best.unit.empty() ? s.uFirst : r.best.unit;
    if (restart)
      for (double& v : x) v = std::clamp(v + os_.initialStep * (2 * rng.unit() - 1), 0.0, 1.0);
    const std::string algorithm = label + (restart ? name + " restart " + std::to_string(run - chain + 1) : name);
    const int before = r.calls;
    if (name == kOnePlusOneEs) {
      runEs(s, ev, algorithm, share, x, seed);
    } else {
      runNlopt(s, name, algorithm, share, x, seed,
               [&](const std::vector<double>& u, double cutoff) { return call(s, ev, nullptr, u, cutoff, algorithm); });
    }
    r.algorithmResults.back() += " (" + std::to_string(r.calls - before) + " calls)";
  }
}

// gaittune's own search (one_plus_one_es.hpp): the same call, budget and seed scheme as NLopt's. With 2 or more
// threads and no farm, the calls of the reject path ahead are evaluated in parallel (EsLookahead), on an evaluator
// as wide as the search.
void StageRun::runEs(Search& s, Evaluator& ev, const std::string& algorithm, int share, std::vector<double> x,
                     std::uint64_t seed) {
  const TuneOptions& o = t_.options;
  EsOptions eo;
  eo.maxCalls = share;
  eo.initialStep = os_.initialStep;
  eo.seed = seed;
  std::unique_ptr<Evaluator> aheadEv;
  std::unique_ptr<Lookahead> ahead;
  EsLookahead look;
  if (o.esLookahead && !o.farm && ev.threads() > 1) {
    aheadEv = std::make_unique<Evaluator>(t_.problem, stage_, ev.threads(), o.cycle);
    if (t_.sharing) aheadEv->followThreads(&s.threads);
    ahead = std::make_unique<Lookahead>(*aheadEv, ev.threads());
    // One call ahead per thread: deeper look-aheads measured no faster and waste more of the calls an accepted one
    // discards.
    look.depth = ev.threads();
    look.prefetch = [&](const std::vector<std::vector<double>>& calls, double cutoff) {
      if (!os_.race) cutoff = std::numeric_limits<double>::infinity();
      for (std::vector<double> c : calls) {
        for (double& v : c) v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.5;  // as call() does
        // call() answers a stored call from the store (a stored cut that does not decide it is re-run).
        std::optional<Evaluation> hit;
        {
          std::lock_guard<std::mutex> lock(t_.storeMutex);
          hit = t_.store.find(stage_, c);
        }
        if (hit && !(hit->cut && !(hit->objective > cutoff))) continue;
        ahead->add(c, cutoff, valuesAt(c));
      }
    };
    look.discard = [&] { ahead->discard(); };
  }
  std::string result = "MAXEVAL_REACHED";
  try {
    const EsSummary es = minimiseOnePlusOneEs(
        [&](const std::vector<double>& u, double cutoff) { return call(s, ev, ahead.get(), u, cutoff, algorithm); }, x,
        eo, look);
    result += " (" + std::to_string(es.successes) + " accepted, final step " + io::shortest(es.finalStep) + ")";
  } catch (const nlopt::forced_stop&) {
    result = s.stop == Stop::Budget ? "MAXEVAL_REACHED (own budget)" : "FORCED_STOP";
    if (s.stop == Stop::Budget) s.stop = Stop::None;
  }
  ahead.reset();  // stops and joins the look-ahead's calls beyond the end
  s.r.algorithmResults.push_back(algorithm + ": " + result);
}

void StageRun::runNlopt(Search& s, const std::string& name, const std::string& algorithm, int share,
                        std::vector<double> x, std::uint64_t seed,
                        const std::function<double(const std::vector<double>&, double)>& f) {
  const int n = static_cast<int>(x.size());
  nlopt::opt opt(static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(name.c_str())), static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  auto objective = [](unsigned nn, const double* u, double*, void* d) {
    const auto& fn = *static_cast<const std::function<double(const std::vector<double>&, double)>*>(d);
    return fn(std::vector<double>(u, u + nn), std::numeric_limits<double>::infinity());
  };
  std::function<double(const std::vector<double>&, double)> fn = f;  // NLopt's data pointer is not const
  opt.set_min_objective(objective, &fn);
  opt.set_maxeval(share);
  if (os_.maxTime > 0) {
    const double left = os_.maxTime - std::chrono::duration<double>(Clock::now() - t_.wall0).count();
    if (left <= 0) {
      s.stop = Stop::Time;
      halt_.store(true);
      s.r.algorithmResults.push_back(algorithm + ": MAXTIME_REACHED");
      return;
    }
    opt.set_maxtime(left);
  }
  if (os_.xtolRel > 0) opt.set_xtol_rel(os_.xtolRel);
  if (os_.ftolRel > 0) opt.set_ftol_rel(os_.ftolRel);
  if (os_.ftolAbs > 0) opt.set_ftol_abs(os_.ftolAbs);
  if (os_.population > 0) opt.set_population(static_cast<unsigned>(os_.population));
  if (name.rfind("LN_", 0) == 0) {
    // Steps that stay inside the box (BOBYQA refuses a step beyond half a range).
    opt.set_initial_step(std::vector<double>(n, std::min(os_.initialStep, 0.5)));
  }
  nlopt::srand(static_cast<unsigned long>(seed));  // NLopt's generator is thread-local
  std::string result;
  try {
    double fx = 0;
    result = resultName(opt.optimize(x, fx));
  } catch (const nlopt::forced_stop&) {
    result = s.stop == Stop::Budget ? "MAXEVAL_REACHED (own budget)" : "FORCED_STOP";
    if (s.stop == Stop::Budget) s.stop = Stop::None;
  } catch (const nlopt::roundoff_limited&) {
    result = "ROUNDOFF_LIMITED";
  } catch (const std::invalid_argument& e) {
    throw InputError(t_.problem.file, "optimizer",
                     std::string("arguments NLopt accepts for ") + name + " (" + e.what() + ")");
  } catch (const std::runtime_error& e) {
    result = std::string("FAILURE: ") + e.what();
  }
  s.r.algorithmResults.push_back(algorithm + ": " + result);
  if (opt.last_optimize_result() == nlopt::MAXTIME_REACHED) {
    s.stop = Stop::Time;
    halt_.store(true);
  }
}

// The searches' threads (sharing): a pool thread with no search left to start gives its threads, and any it was
// given, to the running searches with the fewest, one at a time, from their next evaluation on.
void StageRun::giveThreads(int spare) {  // under shareMutex_
  bool given = false;
  for (; spare > 0; --spare) {
    Search* to = nullptr;
    for (Search& o : searches_)
      if (o.threads > 0 && (!to || o.threads < to->threads)) to = &o;
    if (!to) break;
    ++to->threads;
    given = true;
  }
  if (given) ++t_.sum.threadHandOvers;
}

// Pool thread (share `mine`) ends search `done` (-1: none yet) and takes the next one (-1: none left), in one step,
// so that a search still to start or still running always holds the threads it will be given.
int StageRun::takeNext(int done, int mine) {
  std::lock_guard<std::mutex> lock(shareMutex_);
  int spare = 0;
  if (done >= 0) {
    spare = searches_[done].threads - mine;  // the threads it was given
    searches_[done].threads = 0;
  }
  const int k = nextSearch_ < static_cast<int>(searches_.size()) ? nextSearch_++ : -1;
  if (k >= 0)
    searches_[k].threads = mine;
  else
    spare += mine;
  if (spare > 0) giveThreads(spare);
  return k;
}

// The searches at once, one per pool thread (or farm group). An exception that is not a stop (NLopt refusing the
// problem) ends every search and is rethrown here.
void StageRun::runAtOnce() {
  const TuneOptions& o = t_.options;
  const int concurrent = t_.concurrent, threads = t_.threads;
  auto shareOf = [&](int t) { return threads / concurrent + (t < threads % concurrent ? 1 : 0); };
  std::vector<std::exception_ptr> failed(searches_.size());
  std::vector<std::thread> pool;
  for (int t = 0; t < concurrent; ++t)
    pool.emplace_back([&, t] {
      const int mine = t_.sharing ? shareOf(t) : 0;
      for (int k = takeNext(-1, mine); k >= 0; k = takeNext(k, mine)) {
        try {
          runSearch(searches_[k], t);
        } catch (...) {
          failed[k] = std::current_exception();
          halt_.store(true);
        }
      }
      if (o.farm) o.farm->searchDone(t);  // its ranks may help the searches still running
    });
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

StageResult StageRun::run() {
  const TuneOptions& o = t_.options;
  if (o.farm && stage_ > 0) o.farm->useGroups(os_.starts);  // the groups as they were (searchDone)
  if (candidates_.size() > 1) chooseStart();
  if (halt_.load()) return gather();
  if (t_.concurrent == 1)
    for (Search& s : searches_) runSearch(s, 0);
  else
    runAtOnce();
  return gather();
}

// The stage's result: the searches' calls in start order, numbered through, with the stage's best so far.
StageResult StageRun::gather() {
  TuneSummary& sum = t_.sum;
  StageResult st = std::move(st_);
  for (Search& s : searches_) {
    StageResult& r = s.r;
    if (s.stop == Stop::Error && sum.error.empty()) sum.error = s.error;
    if (!s.storeError.empty() && sum.storeError.empty()) sum.storeError = s.storeError;
    sum.interrupted |= s.stop == Stop::Interrupted;
    sum.timeLimited |= s.stop == Stop::Time;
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
  return st;
}

// The study store of a new or a resumed study (never replaced silently: a new study needs a path without one, the
// command line's --fresh moves an old one to a numbered backup first), its search checked against the study's.
std::unique_ptr<StudyStore> openStudy(const Problem& problem, const TuneOptions& options) {
  if (!options.resume && std::filesystem::exists(options.studyPath))
    throw InputError(options.studyPath, "resume", "no existing study for a new one (resume it or move it away)");
  if (options.resume && !std::filesystem::exists(options.studyPath))
    throw InputError(options.studyPath, "resume", "an existing study store to resume");
  const OptimizerSpec& os = problem.optimizer;
  auto store = std::make_unique<StudyStore>(
      options.studyPath, std::map<std::string, std::string>{{"problem_name", problem.name},
                                                            {"problem_file", problem.file},
                                                            {"problem_hash", problemHash(problem)},
                                                            {"project_version", options.projectVersion},
                                                            {"code_hash", options.codeHash},
                                                            {"seed", std::to_string(os.seed)},
                                                            {"starts", std::to_string(os.starts)},
                                                            {"start_spread", io::shortest(os.startSpread)},
                                                            {"max_evaluations", std::to_string(os.maxEvaluations)}});
  // A resumed search is the one that was started (the same rules as the command line's, study_rules.hpp).
  const auto keys = store->metaTable();
  studySearch(os, SearchOverrides::of(os), options.resume ? &keys : nullptr, options.studyPath, problem.file);
  store->setMeta("max_evaluations", std::to_string(os.maxEvaluations));
  return store;
}

}  // namespace

TuneSummary tune(const Problem& problem, const TuneOptions& options) {
  TuneSummary sum;
  const std::unique_ptr<StudyStore> store = openStudy(problem, options);
  TuneRun t(problem, options, *store, sum);
  for (const auto& p : problem.params) t.names.push_back(p.name);
  // The independent searches of a stage (optimizer.starts) run at once: one per thread with its share of the
  // threads, or on a farm one per group of ranks (as many groups as the farm can make, at most one per search).
  const int starts = problem.optimizer.starts;
  t.threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  t.concurrent = options.farm ? std::clamp(options.farm->useGroups(starts), 1, starts) : std::min(starts, t.threads);
  t.sharing = t.concurrent > 1 && !options.farm;
  std::vector<double> start = problem.initialValues();
  for (int stage = 0; stage < problem.stageCount(); ++stage) {
    std::vector<std::vector<double>> candidates{start};
    if (!problem.envelope.empty()) {
      candidates.clear();
      auto add = [&](const std::vector<double>& c) {
        if (std::find(candidates.begin(), candidates.end(), c) == candidates.end()) candidates.push_back(c);
      };
      for (int from : problem.warmFrom[stage])
        if (sum.stages[from].hasBest && sum.stages[from].best.feasible) add(sum.stages[from].best.values);
      add(problem.initialValues());
    }
    sum.stages.push_back(StageRun(t, stage, std::move(candidates)).run());
    if (sum.interrupted || !sum.error.empty() || !sum.storeError.empty() || sum.timeLimited) break;
    const StageResult& done = sum.stages.back();
    if (problem.stopAtInfeasible && !(done.hasBest && done.best.feasible)) {
      sum.untunedSpeeds.assign(problem.speeds.begin() + stage + 1, problem.speeds.end());
      break;
    }
    if (done.hasBest) start = done.best.values;  // a schedule's next speed starts from this one's best
  }
  sum.wallSeconds = std::chrono::duration<double>(Clock::now() - t.wall0).count();
  return sum;
}

}  // namespace gaittune::tune
