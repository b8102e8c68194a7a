// A tuning problem (problems/*.yaml, schema in problems/README.md): which controller and parameters to tune,
// in which scenarios, scored by which objective terms, searched by which NLopt algorithm with which budget.
//
// Paths inside a problem file are relative to the file's folder. Every field is validated: a missing, unknown
// or out-of-range field is an InputError(file, field, what was expected).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gaittune/control/command.hpp"
#include "gaittune/control/controller_params.hpp"
#include "gaittune/model/robot.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulation.hpp"

namespace gaittune::tune {

enum class Scale { Linear, Log };

// One tuned parameter: a ControllerParams name, its start and its search box (inside the parameter's own).
struct TunedParam {
  std::string name;  // "group.key"
  double initial = 0, lo = 0, hi = 0;
  Scale scale = Scale::Linear;
};

struct Scenario {
  std::string name;
  double speed = 0;         // m/s, commanded forward speed (replaced by the stage speed of a gain schedule)
  double lateralSpeed = 0;  // m/s, lateral speed command (heading frame)
  double yawRate = 0;       // rad/s, yaw-rate command
  // commands: a course (control/command.hpp) instead of constant commands; its file, resolved, and the schedule.
  std::string commandsFile;
  CommandSchedule course;
  // Steered (a lateral or yaw command, or a course): the run scores tracking against the commands (track_* of the
  // summary) instead of the forward speed against speed_m_s and the sideways speed and yaw rate against zero.
  bool steered() const { return lateralSpeed != 0 || yawRate != 0 || !commandsFile.empty(); }
  // The held command the cycle score is taken at (a course's forward speed only).
  CommandPoint heldCommand() const { return {speed, lateralSpeed, yawRate}; }
  // The run's commands at forward speed `speed` (the scenario's, or a gain schedule's stage).
  CommandSchedule commands(double speed) const;
  double duration = 10;                 // s
  double warmup = 3;                    // s not scored (SimulateOptions::scoreAfter)
  double dropHeight = 0;                // m, initial condition: start this high above the resting stand pose
  double initialSpeed = 0;              // m/s, initial forward torso velocity
  std::vector<std::uint64_t> seeds{0};  // one run per seed; 0 = unperturbed start
  sim::StartPerturbation perturbation;
  std::vector<sim::Push> pushes;
  double massScale = 1, frictionScale = 1;  // model perturbations (simulated robot only; the controller keeps
                                            // the nominal model)
  std::string terrain = "flat";             // sim::Terrain::parse syntax
};

enum class Aggregation { Mean, Worst };

// Weights of the objective terms (objective.hpp defines each term). 0 = not used.
struct ObjectiveWeights {
  double survival = 100;        // 1 - survived/duration
  double speedError = 10;       // |mean v_x - v_cmd| (m/s)
  double speedRms = 0;          // RMS of v_x - v_cmd (m/s)
  double lateralDrift = 1;      // RMS v_y (m/s)
  double yaw = 1;               // RMS yaw rate (rad/s)
  double rollPitch = 1;         // stance roll/pitch tracking RMS (deg)
  double tofHeight = 1;         // TOF height error (m)
  double costOfTransport = 0;   // (1)
  double frictionCone = 0;      // friction-cone violations per scored foot-step
  double frictionSlip = 0;      // fraction of contact foot-steps slipping
  double torqueSaturation = 0;  // fraction of control steps with a joint at its limit
  double velocityLimit = 0;     // fraction of control steps with a motor cut by its velocity limit
  double limitCycle = 0;        // the cycle score (needs a scorer; cycle/cycle_score.hpp)
};

struct Constraints {
  bool mustNotFall = true;   // a run that falls makes the point infeasible
  double penalty = 100;      // added to the objective NLopt sees for an infeasible point
  double maxMultiplier = 0;  // > 0: a run whose cycle score (limit_cycle's value) is not below this is infeasible
};

struct OptimizerSpec {
  std::vector<std::string> algorithms{"LN_SBPLX"};  // one, or a chain (global then local)
  std::vector<double> budgetSplit;                  // fraction of max_evaluations per chain stage (sums to 1)
  int maxEvaluations = 100;                         // per stage of a gain schedule
  double maxTime = 0;                               // s, 0 = none (a time stop is not reproducible on resume)
  double xtolRel = 1e-4, ftolRel = 0, ftolAbs = 0;
  double initialStep = 0.1;  // unit-box step of the local algorithms
  int restarts = 0;          // local restarts from the best point, perturbed within initialStep
  int population = 0;        // global algorithms' population, 0 = NLopt's default
  std::uint64_t seed = 1;    // nlopt::srand and the restarts
  // ES_ONE_PLUS_ONE only: stop an evaluation's runs once they prove it worse than the current point (racing,
  // Evaluator::evaluate's cutoff). The search's path and best are the same either way; a cut evaluation is stored
  // with the runs that decided it and a lower bound for its objective.
  bool race = true;
  // Independent searches per stage, max_evaluations split evenly among them: the first from the stage's start, the
  // others each from a point drawn (seeded) uniformly within start_spread of it in the unit box; each runs the
  // chain and its restarts, and the stage's best is the best of all. They run at once, one per thread.
  int starts = 1;
  double startSpread = 0.25;
};

struct Problem {
  std::string file;  // absolute path of the problem file
  std::string dir;   // its folder
  std::string text;  // the file's text (hashed, stored with the results)
  std::string name;
  std::string model, robotConfig;  // absolute paths
  RobotPtr robot;                  // loaded once from them, shared by every evaluator, run and score
  // scaling: robot -- the file's values, bounds and disturbances are the reference robot's, scaled to this one by
  // scale (its mass, leg length and stand height against the reference: problems/README.md "Scaling"). scale is also
  // the leg reach of a speed given as a Froude number.
  bool scaled = false;
  RobotScale scale;
  // What reading the file decided that a user should know (a bound clamped by the scaling, a robot outside the
  // range the parameters' own bounds were made for); the command line prints them once.
  std::vector<std::string> notes;
  std::string controller;
  std::string baseParamsFile;  // absolute path, "" = ControllerParams defaults
  ControllerParams base;
  std::vector<TunedParam> params;
  std::vector<Scenario> scenarios;
  std::vector<double> speeds;  // gain schedule: one stage per speed (empty: one stage, the scenarios' speeds)
  // envelope: a gain schedule over the command grid (v_x, v_y, omega_z), one stage per grid point in tuning order
  // (the straight points of rising v_x first; then the rest of each v_x's points, nearer the straight one first).
  // warmFrom: the earlier stages each may start from -- a straight point the one below, any other point its speed's
  // straight one, then its own (v_y, omega_z) at the speed below. The stage evaluates, at its own command, the best
  // of each of them that is feasible and the problem's start, and starts from the better (a neighbour's trot can
  // fail at the next command where the problem's start does not; a failed one would lead the search away from the
  // basin the problem's start is in). Empty without an envelope.
  std::vector<CommandPoint> envelope;
  std::vector<std::vector<int>> warmFrom;
  // envelope.straight_budget: the straight points' evaluations, times optimizer.max_evaluations (they are the chain
  // every other point warm-starts from, and the fast ones are the hardest to reach).
  int straightBudget = 1;
  int straightStages = 0;  // the envelope's first stages, its straight points
  // stop_at_infeasible: the schedule is a climb (the top-speed mode); a stage whose best is infeasible ends the tune,
  // since the stages above would start from a trot that already fails.
  bool stopAtInfeasible = false;
  Aggregation aggregation = Aggregation::Mean;
  ObjectiveWeights weights;
  Constraints constraints;
  OptimizerSpec optimizer;
  double controlRate = 1000;   // Hz
  sim::SimOptions simOptions;  // dt, contact, solver iterations

  int stageCount() const {
    return !envelope.empty() ? static_cast<int>(envelope.size()) : speeds.empty() ? 1 : static_cast<int>(speeds.size());
  }
  bool schedule() const { return !speeds.empty() || !envelope.empty(); }  // the stages set the scenarios' commands
  // Stage s's forward speed (NaN without a schedule: the scenarios' own).
  double stageSpeed(int stage) const;
  // Stage s's evaluations: optimizer.max_evaluations, times envelope.straight_budget on a straight point.
  int stageBudget(int stage) const;
  // The scenarios of stage s (the schedule's speed, and an envelope's lateral speed and yaw rate, substituted).
  std::vector<Scenario> stageScenarios(int stage) const;
  // The full parameter set at the tuned values x (physical units, order of params).
  ControllerParams paramsAt(const std::vector<double>& x) const;
  std::vector<double> initialValues() const;
};

// Reads and validates a problem file. text: when given, parsed instead of reading path (replay of a stored
// problem); path still names the file in errors and anchors relative paths.
Problem loadProblem(const std::string& path);
Problem parseProblem(const std::string& text, const std::string& path);

// 64-bit FNV-1a of a text, as 16 hex digits (provenance; not cryptographic).
std::string textHash(const std::string& text);

// Algorithm names accepted in optimizer.algorithm: NLopt's, and ES_ONE_PLUS_ONE (one_plus_one_es.hpp).
const std::vector<std::string>& algorithmNames();

}  // namespace gaittune::tune
