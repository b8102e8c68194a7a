#include "gaittune/tune/evaluate.hpp"

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/sim/run_output.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/tune/run_farm.hpp"

namespace gaittune::tune {

struct Evaluator::Worlds {
  std::vector<std::optional<Model>> scaled;  // per scenario: a mass-scaled copy of the robot's model, or none
  std::vector<sim::SimOptions> options;
};

namespace {
// A run's terms and score with the cycle score of its speed (the scorer's value) in them.
void applyCycleScore(RunResult& r, double value, const ObjectiveWeights& weights) {
  r.context.limitCycle = value;
  r.terms = computeTerms(r.summary, r.context);
  r.score = weightedSum(r.terms, weights);
}
}  // namespace

// Racing: the evaluation's values in a fixed order -- first the cycle scores (one per held command), then the runs in
// run order -- summed as they complete, in whatever order the threads finish them. The bound after the cycle scores and
// runs 0..k is (the scores of runs 0..k + the cycle term alone of every later run) / n (for worst: the largest of
// those), plus the penalty once a run fell or a cycle score breaks max_multiplier; every term is >= 0, so it is a lower
// bound of the objective. The cut is decided on the first such prefix whose bound exceeds the cutoff, so it is the same
// on any thread count.
struct Evaluator::Race {
  double cutoff = std::numeric_limits<double>::infinity();
  int n = 0;
  bool mean = true, mustNotFall = true;
  double penalty = 0, maxMultiplier = 0;
  const ObjectiveWeights* weights = nullptr;
  std::vector<int> runGroup;        // per run: its speed's cycle score (index into cycle), -1 for none
  std::vector<double> cycle;        // per speed: the scorer's value, once known
  std::vector<double> cycleWeight;  // per speed: weight x the capped term of that value
  int cyclesPending = 0;
  bool blind = false;  // a cycle score failed: no bound (the runs then report the failure as without racing)
  std::mutex m;
  std::vector<char> done;
  std::vector<RunResult>* results = nullptr;  // the evaluation's result slots, read once done
  int frontier = 0;                           // runs [0, frontier) are done and summed
  double sum = 0, worst = 0;
  bool fell = false, cycleInfeasible = false, checkedCycles = false;
  int cutAt = -2;  // the last run of the prefix that proved the bound (-1: the cycle scores alone); -2 while none
  std::atomic<bool> cut{false};

  bool decided() const { return cutAt > -2; }
  // The run's terms and score with its speed's cycle score (Evaluator::addCycleScore without asking the scorer).
  void withCycle(int i) const {
    if (runGroup[i] >= 0) applyCycleScore((*results)[i], cycle[runGroup[i]], *weights);
  }
  double tailFrom(int k) const {  // the cycle terms of runs k.. (sum, or max for worst)
    double t = 0;
    for (int i = k; i < n; ++i) {
      const double w = runGroup[i] < 0 ? 0.0 : cycleWeight[runGroup[i]];
      t = mean ? t + w : std::max(t, w);
    }
    return t;
  }
  // The score's bound after the cycle scores and runs 0..k (summed so far), and the objective's.
  double scoreAfter(int k) const {
    const double tail = tailFrom(k + 1);
    return mean ? (sum + tail) / n : std::max(worst, tail);
  }
  double objectiveAfter(int k) const {
    return scoreAfter(k) + ((mustNotFall && fell) || cycleInfeasible ? penalty : 0.0);
  }
  void check(int k) {
    const double bound = objectiveAfter(k);
    // The margin keeps a tie (the ES keeps those) from being cut by round-off in the partial sums; NaN never cuts.
    if (bound > cutoff + 1e-9 * std::max(1.0, std::abs(cutoff))) {
      cutAt = k;
      cut.store(true, std::memory_order_relaxed);
    }
  }
  void advance() {  // under the lock
    if (blind || cyclesPending > 0 || decided()) return;
    if (!checkedCycles) {
      checkedCycles = true;
      check(-1);
    }
    for (; !decided() && frontier < n && done[frontier]; ++frontier) {
      withCycle(frontier);
      const RunResult& x = (*results)[frontier];
      sum += x.score;
      worst = std::max(worst, x.score);
      fell = fell || x.fell();
      check(frontier);
    }
  }
  void cycleDone(int g, double value) {
    std::lock_guard<std::mutex> lock(m);
    cycle[g] = value;
    RunResult probe;  // the capped term of this value (it does not depend on the run)
    probe.context.limitCycle = value;
    const double t = computeTerms(probe.summary, probe.context)[kLimitCycle];
    cycleWeight[g] = weights->limitCycle * t;
    if (maxMultiplier > 0 && !(t < maxMultiplier)) cycleInfeasible = true;
    --cyclesPending;
    advance();
  }
  void cycleFailed() {
    std::lock_guard<std::mutex> lock(m);
    blind = true;
  }
  void finished(int i) {
    std::lock_guard<std::mutex> lock(m);
    done[i] = 1;
    advance();
  }
};

namespace {
// Thrown out of a run stopped because its evaluation was cut (racing); never leaves the evaluator.
struct RunCut {};

Model scaledMass(const Model& m, double s) {
  Model out = m;
  for (auto& b : out.bodies) {
    b.inertia.m *= s;
    b.inertia.h *= s;
    b.inertia.Ibar *= s;
  }
  return out;
}
}  // namespace

Evaluator::Evaluator(const Problem& problem, int stage, int threads, CycleScorer cycle)
    : problem_(problem), stage_(stage), cycle_(std::move(cycle)), worlds_(std::make_unique<Worlds>()) {
  if (wantsCycle(problem) && !cycle_)
    throw InputError(problem.file, "objective.limit_cycle",
                     "0: this evaluation has no cycle scorer (cycle/quick_scorer.hpp; the gaittune CLI passes one)");
  threads_ = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  scenarios_ = problem.stageScenarios(stage);
  for (int s = 0; s < static_cast<int>(scenarios_.size()); ++s)
    for (auto seed : scenarios_[s].seeds) runs_.push_back({s, seed});
  Worlds& w = *worlds_;
  for (const Scenario& sc : scenarios_) {
    w.scaled.push_back(sc.massScale == 1 ? std::nullopt
                                         : std::optional<Model>(scaledMass(problem.robot->model, sc.massScale)));
    sim::SimOptions so = problem.simOptions;
    so.terrain = sim::Terrain::parse(sc.terrain);
    if (problem.scaled) {  // heights and cells in the reference robot's metres
      so.terrain.height *= problem.scale.length;
      so.terrain.cellSize *= problem.scale.length;
      so.terrain.flatRadius *= problem.scale.length;
    }
    so.frictionStatic *= sc.frictionScale;
    so.frictionKinetic *= sc.frictionScale;
    w.options.push_back(so);
  }
}

Evaluator::~Evaluator() = default;

RunResult Evaluator::runOne(const ControllerParams& params, const RunSpec& spec, sim::Trajectory* record,
                            const RunOverrides& ov, const std::atomic<bool>* cancel) const {
  RunResult out = runWithoutCycle(params, spec, record, ov, cancel);
  addCycleScore(params, out);
  return out;
}

void Evaluator::addCycleScore(const ControllerParams& params, RunResult& out) const {
  if (!(wantsCycle(problem_) && cycle_)) return;
  applyCycleScore(out, cycle_(params, scenarios_.at(out.spec.scenario).heldCommand()), problem_.weights);
}

RunResult Evaluator::runWithoutCycle(const ControllerParams& params, const RunSpec& spec, sim::Trajectory* record,
                                     const RunOverrides& ov, const std::atomic<bool>* cancel,
                                     const std::atomic<bool>* cut) const {
  const Robot& r = *problem_.robot;
  const Worlds& w = *worlds_;
  const Scenario& sc = scenarios_.at(spec.scenario);
  const double speed = std::isnan(ov.speed) ? sc.speed : ov.speed;
  const double duration = ov.duration > 0 ? ov.duration : sc.duration;
  const std::uint64_t seed = ov.seed >= 0 ? static_cast<std::uint64_t>(ov.seed) : spec.seed;

  const CommandSchedule commands = ov.commands ? *ov.commands : sc.commands(speed);
  ControllerContext ctx{r.model, r.config, problem_.controlRate, "", speed, &commands};
  auto controller = makeController(problem_.controller, ctx, params);
  const std::optional<Model>& scaled = w.scaled[spec.scenario];
  sim::Simulation sim(scaled ? *scaled : r.model, r.config, w.options[spec.scenario]);
  sim::StartOptions start;
  start.dropHeight = sc.dropHeight;
  start.forwardSpeed = sc.initialSpeed;
  start.perturbSeed = seed;
  start.perturbation = sc.perturbation;
  sim::startRun(sim, *controller, sim::startState(sim, start));

  sim::SimulateOptions opt;
  opt.duration = duration;
  opt.controlRate = problem_.controlRate;
  opt.scoreAfter = sc.warmup;
  opt.commandedSpeed = speed;
  opt.record = record != nullptr;
  bool stopped = false, wasCut = false;
  const double t0 = sim.time();
  sim::Simulation* simp = &sim;
  const bool pushes = !sc.pushes.empty();
  auto pushAt = [&](double t) {
    const Vec3 f = sim::pushForceAt(sc.pushes, t);
    if (f.squaredNorm() > 0) sim::applyBaseForce(*simp, f);
  };
  // Forces act on the next step (Bullet clears them after each): apply for [t, t + dt).
  if (pushes) pushAt(0);
  if (pushes || cancel || cut)
    opt.onStep = [&](const sim::Simulation& s) {
      if (cancel && cancel->load(std::memory_order_relaxed)) {
        stopped = true;
        return false;
      }
      if (cut && cut->load(std::memory_order_relaxed)) {
        wasCut = true;
        return false;
      }
      if (pushes) pushAt(s.time() - t0);
      return true;
    };
  RunResult out;
  out.spec = {spec.scenario, seed};
  out.summary = sim::simulate(sim, *controller, opt, record);
  if (stopped) throw Interrupted();
  if (wasCut) throw RunCut();
  out.context.duration = duration;
  out.context.commandedSpeed = speed;
  out.context.steered = sc.steered() || ov.commands;
  out.context.tofTarget = params.heightTof;
  out.context.controlRate = problem_.controlRate;
  out.summaryJson = sim::summaryJson(out.summary, speed);
  out.terms = computeTerms(out.summary, out.context);
  out.score = weightedSum(out.terms, problem_.weights);
  return out;
}

Evaluation Evaluator::combine(std::vector<RunResult> runs) const {
  Evaluation e;
  e.runs = std::move(runs);
  const double n = static_cast<double>(e.runs.size());
  double sum = 0, worst = -1e300;
  e.terms.fill(0);
  for (const RunResult& r : e.runs) {  // fixed (run) order: the result does not depend on the threads
    for (int k = 0; k < kTermCount; ++k) e.terms[k] += r.terms[k] / n;
    sum += r.score;
    worst = std::max(worst, r.score);
    if (problem_.constraints.mustNotFall && r.fell()) e.feasible = false;
    // The term is the scorer's cycle score capped at 10 (NaN, no cycle: the cap); a non-converging trot scores > 1.
    if (problem_.constraints.maxMultiplier > 0 && !(r.terms[kLimitCycle] < problem_.constraints.maxMultiplier))
      e.feasible = false;
  }
  e.score = problem_.aggregation == Aggregation::Mean ? sum / n : worst;
  e.objective = e.score + (e.feasible ? 0.0 : problem_.constraints.penalty);
  if (!std::isfinite(e.objective)) e.objective = 1e12;  // never NaN to NLopt
  return e;
}

Evaluation Evaluator::evaluate(const std::vector<double>& values, const std::atomic<bool>* cancel,
                               double cutoff) const {
  if (!farm_) {
    Evaluation e = evaluateParams(problem_.paramsAt(values), cancel, cutoff);
    e.values = values;
    return e;
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const size_t n = runs_.size();
  std::vector<RunResult> results(n);
  std::vector<std::exception_ptr> errors(n);
  farm_->runAll(*this, values, results, errors, cancel, farmGroup_);
  Evaluation e = finish(std::move(results), errors);
  e.values = values;
  e.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return e;
}

std::vector<int> Evaluator::cycleGroups() const {
  std::vector<int> groups;
  if (!wantsCycle(problem_)) return groups;
  for (const RunSpec& r : runs_) {
    bool seen = false;
    for (int g : groups) seen = seen || scenarios_[g].heldCommand() == scenarios_[r.scenario].heldCommand();
    if (!seen) groups.push_back(r.scenario);
  }
  return groups;
}

void Evaluator::runSubset(const ControllerParams& params, const std::vector<int>& indices,
                          std::vector<RunResult>& results, std::vector<std::exception_ptr>& errors,
                          const std::atomic<bool>* cancel) const {
  runTasks(params, {}, indices, results, errors, cancel);
}

void Evaluator::runTasks(const ControllerParams& params, const std::vector<int>& groups,
                         const std::vector<int>& indices, std::vector<RunResult>& results,
                         std::vector<std::exception_ptr>& errors, const std::atomic<bool>* cancel, Race* race) const {
  const int g = static_cast<int>(groups.size()), tasks = g + static_cast<int>(indices.size());
  std::atomic<int> next{0};
  const std::atomic<bool>* cut = race ? &race->cut : nullptr;
  auto worker = [&]() {
    for (int k; (k = next.fetch_add(1)) < tasks;) {
      if (cut && cut->load(std::memory_order_relaxed)) continue;  // the evaluation is decided: drain the queue
      if (k < g) {
        // The value lands in the scorer's cache; an exception there reaches the runs that ask for it.
        if (!(cancel && cancel->load(std::memory_order_relaxed))) try {
            const double v = cycle_(params, scenarios_[groups[k]].heldCommand());
            if (race) race->cycleDone(k, v);
          } catch (...) {
            if (race) race->cycleFailed();
          }
        continue;
      }
      const int i = indices[k - g];
      try {
        // The runs do not wait for the cycle score in their thread (another thread or rank may still be computing
        // it, and the thread's next run could go on meanwhile): it is added after the join.
        results[i] = runWithoutCycle(params, runs_.at(i), nullptr, {}, cancel, cut);
        if (race) race->finished(i);
      } catch (const RunCut&) {
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  // The workers are tasks of an arena with this evaluator's threads: a thread whose queue is drained stays in the
  // arena and helps with the columns of a limit-cycle score's Jacobian still running on another (mapJacobianSteps
  // runs them on the current arena), so the score does not bound an evaluation's wall time by itself.
  // One thread: an arena of one, so that the Jacobian too stays on the caller's thread (--threads 1).
  const int threads = this->threads();  // once: setThreads may change it meanwhile
  const int nt = std::min(threads, tasks);
  tbb::task_arena arena(std::max(1, threads));
  arena.execute([&] {
    tbb::task_group pool;
    for (int t = 1; t < nt; ++t) pool.run(worker);
    worker();
    pool.wait();
  });
  // Cut: the prefix has its cycle scores (Race::withCycle), and the runs after it are not wanted.
  if (race && race->decided() && !(cancel && cancel->load(std::memory_order_relaxed))) return;
  for (int i : indices) {
    if (errors[i]) continue;
    if (cancel && cancel->load(std::memory_order_relaxed)) {
      errors[i] = std::make_exception_ptr(Interrupted());  // a stop does not wait for a score still to compute
      continue;
    }
    try {
      addCycleScore(params, results[i]);  // the scorer's cached value (or the exception it cached)
    } catch (...) {
      errors[i] = std::current_exception();
    }
  }
}

Evaluation Evaluator::finish(std::vector<RunResult> results, const std::vector<std::exception_ptr>& errors) const {
  const int n = static_cast<int>(results.size());
  // An interruption wins over other errors (they may be its consequence); otherwise the first in run order.
  for (int i = 0; i < n; ++i)
    if (errors[i]) try {
        std::rethrow_exception(errors[i]);
      } catch (const Interrupted&) {
        throw;
      } catch (...) {
      }
  for (int i = 0; i < n; ++i)
    if (errors[i]) std::rethrow_exception(errors[i]);
  return combine(std::move(results));
}

Evaluation Evaluator::evaluateParams(const ControllerParams& params, const std::atomic<bool>* cancel,
                                     double cutoff) const {
  const auto wall0 = std::chrono::steady_clock::now();
  const int n = static_cast<int>(runs_.size());
  std::vector<RunResult> results(n);
  std::vector<std::exception_ptr> errors(n);
  // The cycle score is computed once per speed and shared by the runs at that speed (the scorer caches it), and it
  // costs several runs. With threads to spare each speed's score is a task of its own, put first (longest first),
  // and the runs, which do not wait for it, fill the other threads meanwhile: a run that computed the score while
  // the others waited behind it would leave the other threads idle (docs/throughput.md). Where work goes never
  // changes a value.
  const bool racing = cutoff < std::numeric_limits<double>::infinity();
  std::vector<int> groups;
  // Racing puts the cycle scores first on any thread count: they open its fixed order, and a cycle score that
  // breaks max_multiplier decides the evaluation before any run.
  if (cycle_ && ((threads() > 1 && n > 1) || racing)) groups = cycleGroups();
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  std::unique_ptr<Race> race;
  if (racing) {
    race = std::make_unique<Race>();
    race->cutoff = cutoff;
    race->n = n;
    race->mean = problem_.aggregation == Aggregation::Mean;
    race->mustNotFall = problem_.constraints.mustNotFall;
    race->penalty = problem_.constraints.penalty;
    race->maxMultiplier = problem_.constraints.maxMultiplier;
    race->weights = &problem_.weights;
    race->done.assign(n, 0);
    race->results = &results;
    race->cycle.assign(groups.size(), NAN);
    race->cycleWeight.assign(groups.size(), 0.0);
    race->cyclesPending = static_cast<int>(groups.size());
    race->runGroup.assign(n, -1);
    for (int i = 0; i < n; ++i)
      for (size_t g = 0; g < groups.size(); ++g)
        if (scenarios_[groups[g]].speed == scenarios_[runs_[i].scenario].speed) race->runGroup[i] = static_cast<int>(g);
  }
  runTasks(params, groups, all, results, errors, cancel, race.get());
  Evaluation e;
  if (race && race->decided() && !(cancel && cancel->load(std::memory_order_relaxed))) {
    // The proving prefix only: the runs after it, finished or not, depend on the threads' timing.
    e.cut = true;
    e.feasible = false;
    e.terms.fill(0);
    for (int i = 0; i <= race->cutAt; ++i) {
      for (int k = 0; k < kTermCount; ++k) e.terms[k] += results[i].terms[k] / n;
      e.runs.push_back(std::move(results[i]));
    }
    e.score = race->scoreAfter(race->cutAt);
    e.objective = race->objectiveAfter(race->cutAt);
  } else {
    e = finish(std::move(results), errors);
  }
  e.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return e;
}

}  // namespace gaittune::tune
