// The NLopt driver: per stage (one speed of a gain schedule, or the single stage) the initial point first, then
// the algorithm chain (each starting from the best so far, sharing max_evaluations), then restarts of the last
// algorithm from the best point perturbed; every call looked up in / committed to the study store. Its own
// best-so-far (feasible before infeasible, then lower objective, then earlier) is the result, whatever result
// code NLopt ends with. With optimizer.starts = K, a stage is K such searches, independent but for the store, each
// from its own first point on its share of the budget, run at once on the threads; the stage's best is theirs.
//
// Determinism: NLopt's random generator is seeded (nlopt::srand) per algorithm run, the objective is a
// deterministic function of the unit-box point, and a stored point returns its stored value, so a resumed run
// follows the same path as an uninterrupted one and ends with the same best (unless max_time_s cut it).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "gaittune/tune/evaluate.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/run_farm.hpp"

namespace gaittune::tune {

struct Progress {
  int stage = 0, stages = 1;
  int calls = 0, budget = 0;      // objective calls of this stage / its budget
  int simulated = 0, cached = 0;  // of all calls so far (all stages)
  double current = 0, best = 0;   // objective of this call / best so far (this stage)
  bool bestFeasible = false;
  double elapsed = 0, remaining = 0;  // s; remaining is an estimate (NaN before the first simulated call)
  std::string algorithm;
};

struct CallRecord {
  int call = 0;  // 1, 2, ... within the stage (the searches of optimizer.starts one after the other)
  int stage = 0;
  std::string algorithm;  // "initial", an NLopt name, or "NAME restart k"; "start k: " before it with starts
  double objective = 0, bestSoFar = 0;  // bestSoFar: the stage's, over the calls before it in this order
  bool feasible = false, cached = false;
  double wallSeconds = 0;
  std::vector<double> values;  // the evaluated parameters (physical units, problem order)
  bool cut = false;            // raced: objective is a lower bound (Evaluation::cut)
  int start = 0;               // which of the stage's independent searches (optimizer.starts) made the call
};

struct StageResult {
  int stage = 0;
  double speed = NAN;                 // the schedule's speed, NaN without a schedule
  bool onGrid = false;                // an envelope's stage (Problem::envelope): its lateral speed and yaw rate
  double lateral = 0, yawRate = 0;    // m/s, rad/s
  std::vector<double> initialValues;  // the start of this stage (warm start: the previous stage's best)
  Evaluation initial, best;
  int bestCall = 0;
  bool hasBest = false;
  int calls = 0, simulated = 0;
  int cut = 0;  // calls answered by a raced evaluation (Evaluation::cut)
  std::vector<CallRecord> log;
  std::vector<std::string> algorithmResults;  // "GN_CRS2_LM: MAXEVAL_REACHED (120 calls)"
};
// A stage's command for people: "2 m/s", on an envelope "2 m/s, lateral 0.3 m/s, yaw 0 rad/s"; "" without a
// schedule.
std::string stageCommandText(const StageResult& st);

struct TuneOptions {
  std::string studyPath;  // outputs/<problem>/study.sqlite
  bool resume = false;    // true: the store must exist; false: it must not (InputError otherwise)
  int threads = 0;        // 0: all cores
  std::string projectVersion;
  std::string codeHash;  // GAITTUNE_CODE_HASH of the build: --resume refuses a study made by other code
  CycleScorer cycle;     // the cycle score (objective.limit_cycle, constraints.max_multiplier)
  const std::atomic<bool>* cancel = nullptr;  // Ctrl-C: stop after saving
  std::function<void(const Progress&)> onProgress;
  RunFarm* farm = nullptr;  // where the runs of each evaluation go (null: this process's threads); not owned
  // ES_ONE_PLUS_ONE with 2 or more threads and no farm: the calls of the reject path ahead are evaluated in
  // parallel, one thread each (EsLookahead, one_plus_one_es.hpp); the study is the same, only sooner. False: each
  // call's runs on the threads, one call at a time.
  bool esLookahead = true;
};

struct TuneSummary {
  std::vector<StageResult> stages;
  bool interrupted = false;
  std::string error;  // an exception inside an evaluation stopped the search with this message
  // Committing an evaluation to the study store failed (a full disk, an I/O error): the search stopped there, every
  // evaluation before it is committed, and the outputs are not written (they would show an unfinished search).
  std::string storeError;
  double wallSeconds = 0;
  int calls = 0, simulated = 0, cached = 0;
  bool timeLimited = false;  // max_time_s cut a stage (a resume may then differ)
  // Problem::stopAtInfeasible: the schedule's stages after stages.back(), not tuned because it ended infeasible.
  std::vector<double> untunedSpeeds;
  std::string untunedText() const;  // "2.5, 3 m/s" ("" when every stage was tuned)
  // Independent searches at once on threads: how often a search's threads, its own search ended and none left to
  // start, joined the searches still running.
  int threadHandOvers = 0;
  std::string briefReport() const;
};

TuneSummary tune(const Problem& problem, const TuneOptions& options);

// The study's identity: a hash of the problem text with the texts of its base parameter file, its URDF and its
// robot YAML (meshes are not included).
std::string problemHash(const Problem& problem);

// Whether a is better than b: feasible first, then the lower objective.
bool better(const Evaluation& a, const Evaluation& b);
bool better(const CallRecord& a, const CallRecord& b);  // the same rule on two logged calls

}  // namespace gaittune::tune
