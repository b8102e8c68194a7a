// One evaluation of the objective: a parameter set simulated in every run of a stage (scenario x perturbation
// seed), the runs in parallel on all cores, each with its own Simulation and Controller, combined in a fixed
// order so the value does not depend on the thread count (the simulation is deterministic).
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_io.hpp"
#include "gaittune/sim/simulate.hpp"
#include "gaittune/tune/objective.hpp"
#include "gaittune/tune/problem.hpp"

namespace gaittune::tune {

// Thrown out of an evaluation stopped by the cancel flag (Ctrl-C): nothing of it is stored.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

struct RunSpec {
  int scenario = 0;
  std::uint64_t seed = 0;
};

struct RunResult {
  RunSpec spec;
  sim::SimulateSummary summary;        // fresh runs only (a run from the study store has its JSON form only)
  nlohmann::ordered_json summaryJson;  // sim::summaryJson keys; what is stored and reported
  RunContext context;
  Terms terms{};
  double score = 0;  // weighted sum of the terms
  bool fell() const { return summaryJson.value("fell", false); }
};

struct Evaluation {
  std::vector<double> unit;    // the unit-box point
  std::vector<double> values;  // the tuned parameters (physical units)
  std::vector<RunResult> runs;
  Terms terms{};         // mean over runs of each term
  double score = 0;      // aggregated (mean or worst) weighted sum
  bool feasible = true;  // no constraint violated
  double objective = 0;  // what NLopt sees: score (+ penalty if infeasible), always finite
  double wallSeconds = 0;
  bool cached = false;  // taken from the study store, not simulated
  // Raced (evaluate() with a cutoff): stopped once the cycle scores and runs[0..k] proved the objective above the
  // cutoff. Then runs holds that prefix only (none when the cycle scores decided), terms, score and objective are
  // lower bounds from it (the runs' scores are sums of terms >= 0 with weights >= 0), and feasible is false.
  bool cut = false;
};

// Overrides of one run (replay): negative / empty = the scenario's own.
struct RunOverrides {
  double duration = -1;
  double speed = NAN;
  long long seed = -1;
  // A course (replay --commands) instead of the scenario's commands; the run then scores tracking (steered).
  const CommandSchedule* commands = nullptr;
};

// The cycle score of a parameter set at a held command (v_x, v_y, omega_z) on the problem's robot (NaN: no cycle):
// the largest Floquet multiplier magnitude if the trot (a steady turn or sideways trot with v_y or omega_z, in the
// heading frame) is a period-1 cycle, else a value > 1 that grows with its stride-to-stride band. Passed in by
// whoever evaluates (the cycle layer's cycle/quick_scorer.hpp is gaittune's). It should cache by (parameters,
// command), as that one does: with threads to spare, evaluate() asks it once per command as a task of its own
// before the runs ask.
using CycleScorer = std::function<double(const ControllerParams&, const CommandPoint& command)>;
// Whether a problem's objective or constraints use the cycle score (then every run asks the scorer).
inline bool wantsCycle(const Problem& p) { return p.weights.limitCycle > 0 || p.constraints.maxMultiplier > 0; }

class RunFarm;  // run_farm.hpp

class Evaluator {
 public:
  // stage: which speed of a gain schedule (0 otherwise). threads <= 0: all cores. cycle: required when the
  // problem scores the cycle (wantsCycle), else InputError.
  Evaluator(const Problem& problem, int stage, int threads = 0, CycleScorer cycle = {});
  ~Evaluator();
  const Problem& problem() const { return problem_; }
  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  const std::vector<RunSpec>& runs() const { return runs_; }
  int threads() const { return width_ ? std::max(1, width_->load(std::memory_order_relaxed)) : threads_; }
  // From each evaluation on, as many threads as `width` says (null: the constructor's), which another thread may
  // change meanwhile: the threads of a finished independent search join one still running. No value depends on
  // the threads. Not owned, must outlive its use.
  void followThreads(const std::atomic<int>* width) { width_ = width; }
  int stage() const { return stage_; }
  // The runs of evaluate() go to this farm (null: this evaluator's threads); not owned, must outlive its use.
  void useFarm(RunFarm* farm, int group = 0) {
    farm_ = farm;
    farmGroup_ = group;
  }

  // Simulates every run at the tuned values (physical units). cancel (may be null) stops the runs early: then
  // Interrupted is thrown. Exceptions of a run are rethrown (the first in run order).
  //
  // cutoff (racing): when finite, the runs stop as soon as the cycle scores (first) and runs 0..k (in run order)
  // prove the objective > cutoff (their scores, the cycle term of every later run, and the penalty once a run fell
  // or a cycle score breaks max_multiplier); the result is then cut (Evaluation::cut). The cut point depends on
  // the values only, never on which thread finished first, so a cut evaluation is the same on any number of
  // threads. A farm (useFarm) evaluates in full: the cutoff is ignored there.
  Evaluation evaluate(const std::vector<double>& values, const std::atomic<bool>* cancel = nullptr,
                      double cutoff = std::numeric_limits<double>::infinity()) const;
  // The same for a complete parameter set (replay of a stored best); values stays empty.
  Evaluation evaluateParams(const ControllerParams& params, const std::atomic<bool>* cancel = nullptr,
                            double cutoff = std::numeric_limits<double>::infinity()) const;
  // Combines runs into an Evaluation (aggregation, feasibility, objective); used by evaluate() and replay.
  Evaluation combine(std::vector<RunResult> runs) const;
  // The runs with these indices (into runs()) on this evaluator's threads: results[i] or errors[i] for each listed
  // i (both sized runs().size() by the caller). What a farm's worker does with its share.
  void runSubset(const ControllerParams& params, const std::vector<int>& indices, std::vector<RunResult>& results,
                 std::vector<std::exception_ptr>& errors, const std::atomic<bool>* cancel = nullptr) const;

  // The cycle score's units of work: one scenario per distinct held command of the runs (the runs with that command
  // share the score); empty when the problem scores no cycle.
  std::vector<int> cycleGroups() const;

  // One run, optionally recorded and with overrides (replay).
  RunResult runOne(const ControllerParams& params, const RunSpec& spec, sim::Trajectory* record = nullptr,
                   const RunOverrides& overrides = {}, const std::atomic<bool>* cancel = nullptr) const;

 private:
  struct Worlds;  // per scenario: the simulated model (mass-scaled) and the simulation options
  const Problem& problem_;
  int stage_, threads_;
  const std::atomic<int>* width_ = nullptr;
  CycleScorer cycle_;
  std::vector<Scenario> scenarios_;
  std::vector<RunSpec> runs_;
  std::unique_ptr<Worlds> worlds_;
  RunFarm* farm_ = nullptr;
  int farmGroup_ = 0;  // which of the farm's groups (RunFarm::useGroups) evaluates for this evaluator
  Evaluation finish(std::vector<RunResult> results, const std::vector<std::exception_ptr>& errors) const;
  // runOne in two parts: the simulation and its terms without the cycle score, and the score added to them.
  // cut (may be null) stops the run like cancel but throws RunCut (racing: its result is not needed).
  RunResult runWithoutCycle(const ControllerParams& params, const RunSpec& spec, sim::Trajectory* record,
                            const RunOverrides& overrides, const std::atomic<bool>* cancel,
                            const std::atomic<bool>* cut = nullptr) const;
  void addCycleScore(const ControllerParams& params, RunResult& out) const;
  struct Race;  // the racing state of one evaluation (evaluate.cpp)
  // runSubset with cycle-score tasks first: groups lists one scenario per speed whose score is asked of the scorer
  // before the runs (which then find it cached). race (may be null): evaluateParams' cutoff.
  void runTasks(const ControllerParams& params, const std::vector<int>& groups, const std::vector<int>& indices,
                std::vector<RunResult>& results, std::vector<std::exception_ptr>& errors,
                const std::atomic<bool>* cancel, Race* race = nullptr) const;
};

}  // namespace gaittune::tune
