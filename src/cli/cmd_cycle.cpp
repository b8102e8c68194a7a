// gaittune cycle: the trot's limit cycle for a tuned best.yaml (or a parameter file): the fixed point of the
// stride map (Ceres), its Floquet multipliers (with a check of the finite-difference step), the reproduction from
// x*, the measured growth or decay of a small perturbation, the Fourier fit of the steady orbit; cycle.json and plots.
// Exit 0: a stable cycle; 3: no stable cycle (the reason is printed). --quick: the tuning's quick analysis instead
// (the cycle score; exit 0 iff the iterates converge with max |lambda| < 1 at the last one).

#include <tbb/global_control.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/cycle/cycle_analysis.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/results.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string best, params, controller = "osc-closed", model, out;
  double speed = NAN, settle = 10, stepFraction = 1e-3, perturbation = 1e-6;
  std::string command;                   // --command vx,vy,wz
  double lateralSpeed = 0, yawRate = 0;  // from --command
  int stage = -1, iterations = 15, pairs = 0, threads = 0;
  bool json = false, plots = true, quick = false, settleGiven = false;
};

// What to analyse: the parameters, robot and controller of a best.yaml's stage, or of a parameter file.
struct Subject {
  ControllerParams params;
  std::string modelPath, configPath, controller, outDir;
  double speed = NAN;
  double lateralSpeed = 0, yawRate = 0;  // held through the cycle: --command's, or an envelope stage's
};

Subject subjectOf(const Options& o) {
  Subject j;
  j.speed = o.speed;
  j.lateralSpeed = o.lateralSpeed, j.yawRate = o.yawRate;
  j.outDir = o.out;
  if (!o.best.empty()) {
    requireInputFile(o.best, "best", "a best.yaml written by gaittune tune");
    const tune::BestFile best = tune::loadBest(o.best);
    const tune::Problem problem = tune::parseProblem(best.problemText, best.problemFile);
    const int stage = tune::chooseStage(best, o.stage, o.speed, o.best);
    j.params = best.stages[stage].params;
    j.modelPath = problem.model;
    j.configPath = problem.robotConfig;
    j.controller = problem.controller;
    const tune::BestStage& bs = best.stages[stage];
    if (!std::isfinite(j.speed)) j.speed = std::isfinite(bs.speed) ? bs.speed : problem.scenarios.at(0).speed;
    // An envelope's stage is a steady turn or sideways trot: its cycle is the one its gains were tuned for.
    if (o.command.empty() && bs.onGrid) j.lateralSpeed = bs.lateral, j.yawRate = bs.yawRate;
    if (j.outDir.empty()) j.outDir = (std::filesystem::path(o.best).parent_path() / "cycle").string();
    return j;
  }
  if (o.params.empty()) throw InputError("", "best", "a best.yaml, or --params FILE with --controller");
  requireYamlFile(o.params, "--params", "a controller parameter file (problems/params/README.md)");
  if (!std::isfinite(j.speed)) throw InputError("", "--speed", "a commanded speed with --params");
  j.params = ControllerParams::load(o.params, j.speed);
  // The built-in robot from the data folder, so the default works from any working directory.
  j.modelPath = o.model.empty() ? defaultModelPath() : o.model;
  if (!o.model.empty()) requireInputFile(o.model, "--model", "a URDF file");
  j.configPath = io::robotConfigPathFor(j.modelPath);
  j.controller = o.controller;
  if (j.outDir.empty()) throw InputError("", "--out", "an output folder with --params");
  return j;
}

// --command vx,vy,wz: three finite numbers within what a command file accepts.
void parseCommand(const std::string& text, Options& o) {
  std::array<double, 3> v{};
  size_t at = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t end = i < 2 ? text.find(',', at) : text.size();
    const std::string part = end == std::string::npos ? "" : text.substr(at, end - at);
    char* stop = nullptr;
    v[i] = std::strtod(part.c_str(), &stop);
    if (part.empty() || *stop != '\0' || !std::isfinite(v[i]) || (i == 2 && text.find(',', at) != std::string::npos))
      throw InputError("", "--command", "vx,vy,wz: three numbers (m/s, m/s, rad/s), e.g. 2,0,0.5 (got '" + text + "')");
    at = end + 1;
  }
  if (std::abs(v[0]) > 20 || std::abs(v[1]) > 5 || std::abs(v[2]) > 10)
    throw InputError("", "--command", "|vx| <= 20 m/s, |vy| <= 5 m/s, |wz| <= 10 rad/s (got '" + text + "')");
  o.speed = v[0], o.lateralSpeed = v[1], o.yawRate = v[2];
}

cycle::CycleAnalysisOptions analysisOptions(const Options& o, const Subject& j) {
  cycle::CycleAnalysisOptions co;
  co.quick = o.quick;
  // --quick is the tuning's cycle score (cycle/quick_scorer.hpp): its 8 s settling unless --settle says otherwise.
  co.trot.settleTime = o.quick && !o.settleGiven ? 8 : o.settle;
  co.trot.lateralSpeed = j.lateralSpeed;
  co.trot.yawRate = j.yawRate;
  co.stepFraction = o.stepFraction;
  co.perturbation = o.perturbation;
  co.jacobianPairs = o.pairs;
  co.fixedPoint.maxIterations = o.iterations;
  co.progress = [](const std::string& m) { std::cerr << "cycle: " << m << "\n"; };
  return co;
}

// 4 significant digits, and what was not measured said so (no nan).
std::string shown(double x) { return std::isnan(x) ? std::string("not measured") : io::significant(x); }

void printQuick(const cycle::CycleAnalysis& a) {
  std::cout << "  cycle score (the tuning's cycle score) " << shown(a.cycleScore) << "; rho " << shown(a.settledRho)
            << " over the last " << a.convergenceWindow << " of " << a.settledStrides
            << " strides from the settled point, " << shown(a.settledRhoFirst) << " over the first, "
            << (a.converging ? "converging" : "not converging") << " (tolerance " << shown(a.periodicTolerance)
            << ", contraction " << shown(a.contraction) << ")";
  if (a.cycle) std::cout << "; max |lambda| " << shown(a.floquet.maxMagnitude) << " at the last iterate";
  std::cout << "\n";
}

// The settled iterates, the fixed point and the largest multipliers.
void printFixedPoint(const cycle::CycleAnalysis& a) {
  const auto& fp = a.fixedPoint;
  std::cout << "  from the settled point: rho " << shown(a.settledRho) << " over the last " << a.convergenceWindow
            << " of " << a.settledStrides << " strides, " << shown(a.settledRhoFirst) << " over the first, "
            << (a.converging ? "converging" : "not converging") << " (tolerance " << shown(a.periodicTolerance)
            << ", contraction " << shown(a.contraction) << ")\n";
  std::cout << "  fixed point: scaled residual " << shown(fp.residualScaledMax) << " (start "
            << shown(fp.residualScaledMaxInitial) << "), " << fp.iterations << " Ceres iterations, "
            << fp.mapEvaluations << " strides simulated, " << shown(fp.seconds) << " s; step "
            << shown(fp.strideDuration) << " s\n  multipliers (largest first):";
  for (size_t i = 0; i < a.floquet.multipliers.size() && i < 6; ++i) {
    const auto& m = a.floquet.multipliers[i];
    std::cout << "\n    |" << shown(m.value.real()) << (m.value.imag() >= 0 ? " + " : " - ")
              << shown(std::abs(m.value.imag())) << "i| = " << shown(m.magnitude) << "   mostly";
    for (const auto& [n, w] : m.dominant) std::cout << " " << n << " (" << shown(w) << ")";
  }
}

// The step check and the reproduction from x*.
void printChecks(const cycle::CycleAnalysis& a) {
  std::cout << "\n  step check: ";
  if (a.stepChecked)
    std::cout << "max |lambda| " << shown(a.floquet.maxMagnitude) << " at step " << shown(a.stepFraction) << ", "
              << shown(a.maxMagnitudeStepOver10)
              << " at step/10; ||J_h - J_h/10|| / ||J_h|| = " << shown(a.stepRelativeDifference)
              << (a.smooth ? " (smooth)" : " (WARNING: the map is not smooth at this step)")
              << "; columns across a jump (retried at h/10, one-sided): " << a.jacobianInfo.shrunk << ", "
              << a.jacobianInfo.oneSided << " at step, " << a.jacobianInfoStepOver10.shrunk << ", "
              << a.jacobianInfoStepOver10.oneSided << " at step/10";
  else
    std::cout << "not done";
  std::cout << "\n  reproduction over " << a.reproduce.size() << " strides from x*: max scaled distance "
            << shown(a.reproduceMax) << " (band of the iterates, mean " << shown(a.band) << ")";
  if (std::isfinite(a.reproduceBound)) std::cout << ", linear bound " << shown(a.reproduceBound);
  std::cout << " from residual " << shown(a.residualScaled) << ": "
            << (a.reproduces ? "reproduces" : "does not reproduce");
  if (!a.reproduceFailure.empty()) std::cout << " (" << a.reproduceFailure << ")";
}

// The perturbation's decay or growth and the orbit fit.
void printDecayAndOrbit(const cycle::CycleAnalysis& a) {
  const double rate = std::isfinite(a.decayRateMeasured) ? a.decayRateMeasured : a.floquet.maxMagnitude;
  std::cout << "\n  perturbation " << (rate < 1 ? "decay" : "growth") << " per stride (linear regime, "
            << (a.decay.empty() ? 0 : a.decay.size() - 1) << " strides, " << a.decayStarts << " starts of "
            << shown(a.perturbation) << "): ";
  if (std::isfinite(a.decayRateMeasured))
    std::cout << "measured " << shown(a.decayRateMeasured) << ", ";
  else
    std::cout << "not measured (no strides stayed in the linear regime), ";
  if (std::isfinite(a.decayRatePredicted)) std::cout << "linear prediction " << shown(a.decayRatePredicted) << ", ";
  std::cout << "max |lambda| " << shown(a.floquet.maxMagnitude) << "\n  orbit: ";
  if (a.orbit.ok) {
    std::cout << "period " << shown(a.orbit.period) << " s, order " << a.orbit.order;
    if (std::isfinite(a.strideLength)) std::cout << ", stride length " << shown(a.strideLength) << " m";
    if (std::isfinite(a.dutyFactor)) std::cout << ", duty factor " << shown(a.dutyFactor);
    std::cout << "\n";
  } else {
    std::cout << a.orbit.message << "\n";
  }
}

int run(const Options& o) {
  // The Jacobians' columns (the analysis' cost) go to TBB's threads; --threads caps them.
  std::optional<tbb::global_control> threadLimit;
  if (o.threads > 0) threadLimit.emplace(tbb::global_control::max_allowed_parallelism, o.threads);
  const Subject j = subjectOf(o);
  requireOutputFolder(j.outDir, "--out");
  const StanceMode mode = TrotController::modeFromName(j.controller);
  const Robot robot = io::loadRobot(j.modelPath, j.configPath);
  const cycle::CycleAnalysis a =
      cycle::analyseTrotCycle(robot.model, robot.config, j.params, mode, j.speed, analysisOptions(o, j));
  cycle::writeCycleOutputs(a, j.outDir, o.plots);
  if (o.json) {
    std::cout << a.toJson().dump(2) << "\n";
    return a.stable ? 0 : 3;
  }
  // The plain first line, then the details.
  std::cout << "cycle: " << a.headline << "\n";
  std::cout << "  " << j.controller << " at " << shown(j.speed) << " m/s";
  if (j.lateralSpeed != 0 || j.yawRate != 0)
    std::cout << ", " << shown(j.lateralSpeed) << " m/s lateral, " << shown(j.yawRate)
              << " rad/s yaw rate (whole strides, in the heading frame)";
  std::cout << ": " << a.verdict << "\n";
  if (a.quick) {
    printQuick(a);
  } else if (a.cycle) {
    printFixedPoint(a);
    printChecks(a);
    printDecayAndOrbit(a);
  }
  std::cout << "-> " << j.outDir << "\n";
  return a.stable ? 0 : 3;
}

const Registrar reg(
    "cycle", "Limit cycle of a trot: stride-map fixed point (Ceres), Floquet multipliers, decay, orbit fit",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("best", o->best, "outputs/<problem>/best.yaml (or use --params)");
      app.add_option("--params", o->params, "a controller parameter file instead of a best.yaml");
      app.add_option("--controller", o->controller, "with --params: osc-closed, osc-open, hip-torque")
          ->capture_default_str();
      app.add_option("--model", o->model, "with --params: the URDF (default the built-in quadruped)");
      app.add_option("--speed", o->speed, "commanded speed (m/s; default the tuned one)");
      app.add_option("--stage", o->stage, "gain-schedule stage (default: by --speed, else 0)");
      app.add_option("--command", o->command,
                     "vx,vy,wz: a steady lateral trot or turn (m/s, m/s, rad/s; instead of --speed)");
      auto* settle =
          app.add_option("--settle", o->settle, "seconds of trot before the section is taken (--quick: default 8)")
              ->capture_default_str();
      app.add_flag("--quick", o->quick,
                   "the tuning's quick analysis: no Ceres solve; 30 strides from the settled point (converging?), "
                   "the multipliers at the last, the cycle score (docs/cycle.md)");
      app.add_option("--step-fraction", o->stepFraction, "finite-difference step (fraction of each scale)")
          ->capture_default_str();
      app.add_option("--perturbation", o->perturbation,
                     "largest scaled component of the growth/decay test's perturbation")
          ->capture_default_str();
      app.add_option("--pairs", o->pairs, "multipliers from a regression Jacobian over this many +- perturbations")
          ->capture_default_str();
      app.add_option("--iterations", o->iterations, "Ceres iterations at most")->capture_default_str();
      app.add_option(
          "--threads", o->threads,
          "threads for the Jacobians' columns (0: all cores, at most 1024; the result is the same on any number)");
      app.add_option("--out", o->out, "output folder (default: beside best.yaml, cycle/)");
      app.add_flag("--json", o->json, "print one JSON object (includes max_multiplier_magnitude)");
      app.add_flag("!--no-plots", o->plots, "skip the plots");
      return [o, settle, &app]() {
        o->settleGiven = settle->count() > 0;
        if (!o->command.empty()) {
          if (app.count("--speed")) throw InputError("", "--speed", "either --speed or --command vx,vy,wz");
          parseCommand(o->command, *o);
        }
        const Options& v = *o;
        // Before any analysis: a bad number would otherwise run minutes of simulation first.
        checkNumbers(
            app,
            {{"--speed", v.speed, std::abs(v.speed) <= 20, "a speed in [-20, 20] m/s"},
             {"--stage", double(v.stage), v.stage >= 0, "a stage index >= 0"},
             {"--settle", v.settle, v.settle > 0 && v.settle <= 1e4, "a settling time in (0, 1e4] s"},
             {"--step-fraction", v.stepFraction, v.stepFraction > 0 && v.stepFraction <= 1, "a fraction in (0, 1]"},
             {"--perturbation", v.perturbation, v.perturbation > 0 && v.perturbation <= 1, "a scaled size in (0, 1]"},
             {"--pairs", double(v.pairs), v.pairs >= 0, "a number of pairs >= 0"},
             {"--iterations", double(v.iterations), v.iterations >= 1, "at least 1 iteration"},
             threadsRule(v.threads)});
        return run(v);
      };
    });

}  // namespace

}  // namespace gaittune::cli
