// What a tune leaves in outputs/<problem>/: best.yaml (the best parameters of each stage, their metrics and the
// provenance: problem text and hash, project version, seed), convergence.csv / .png, the best's replay
// trajectory with the Fig. 9-style plots, summary.md; and replay of a best.yaml.
//
// best.yaml (schema 1): schema, problem, problem_file, problem_hash, problem_text (the whole problem file, so a
// replay needs nothing else), project_version, seed, controller, algorithm, created_utc, and stages: a list (one
// per speed of a gain schedule, else one) of {speed_m_s (null without a schedule), objective, score, feasible,
// call, calls, tuned {name: value}, params {group: {key: value}} (the complete set), terms {term: mean},
// runs [{scenario, seed, score, terms, summary}]}. Numbers are written with 17 significant digits (exact).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gaittune/control/controller_params.hpp"
#include "gaittune/tune/evaluate.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/tuner.hpp"

namespace gaittune::tune {

struct BestStage {
  double speed = NAN;
  bool onGrid = false;              // an envelope's stage: written with its lateral speed and yaw rate
  double lateral = 0, yawRate = 0;  // m/s, rad/s
  double objective = 0, score = 0;
  bool feasible = false;
  int call = 0, calls = 0;
  std::vector<std::string> names;
  std::vector<double> values;
  ControllerParams params;
  Terms terms{};
  std::vector<RunResult> runs;  // spec, score, terms, summaryJson
};

struct BestFile {
  int schema = 1;
  std::string problemName, problemFile, problemText, problemHash, projectVersion, controller, algorithm, created;
  std::uint64_t seed = 0;
  std::vector<BestStage> stages;
};

BestFile makeBest(const Problem& problem, const TuneSummary& summary, const std::string& projectVersion);
std::string bestToYaml(const BestFile& best);
BestFile loadBest(const std::string& path);  // InputError(path, field, ...) on a malformed file
// The stage of a best file a command means: `stage` when >= 0, else the one whose speed is nearest `speed` (the
// first on a tie; stage 0 when speed is NaN). InputError(path, "stages", ...) when there is no such stage.
int chooseStage(const BestFile& best, int stage, double speed, const std::string& path);

// The folder stage s's replay goes into: best_replay for one stage without a schedule, else best_replay_<v>mps, on
// an envelope best_replay_<v_x>mps_<v_y>mps_<omega_z>radps.
std::string stageDirName(const BestFile& b, int s);
// Writes best.yaml, convergence.csv/.png, summary.md and the best's replay (best_replay[_<speed>]/) into outDir.
// cycle: the problem's cycle scorer (the tune's), for the replayed run's terms.
void writeTuneOutputs(const Problem& problem, const TuneSummary& summary, const BestFile& best,
                      const std::string& outDir, const CycleScorer& cycle);

// Replay of one stage of a best file.
struct ReplayOptions {
  int stage = -1;          // -1: the stage whose speed is nearest `speed` (or 0 if no speed given)
  RunOverrides overrides;  // duration / speed / perturbation seed of the recorded run: no reproduction check then
  int run = 0;             // which run (scenario x seed) of the stage is recorded and plotted
  int threads = 0;
  std::string outDir;  // trajectory.csv, summary.json, gait.csv/png, fig9.png, replay.json
  bool plots = true;
  CycleScorer cycle;  // the problem's cycle scorer, when it scores the cycle
};
struct ReplayResult {
  int stage = 0;
  bool reproduced = false;  // every run re-simulated and the objective equal bit for bit (no overrides)
  bool checked = false;     // whether the reproduction check ran
  double storedObjective = 0, objective = NAN;
  std::vector<std::string> mismatches;  // "run 0 mean_speed_x: stored 3.51, now 3.52"
  RunResult recorded;
  std::string report;
};
// problem: the best file's own (parseProblem(best.problemText, best.problemFile)).
ReplayResult replayBest(const BestFile& best, const Problem& problem, const std::string& bestPath,
                        const ReplayOptions& options);

// The summary keys that depend on the wall clock (never compared).
bool isTimingKey(const std::string& key);

}  // namespace gaittune::tune
