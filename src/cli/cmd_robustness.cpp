// gaittune robustness: the largest disturbance a trot survives along each axis (lateral and fore-aft pushes,
// heavier and lighter robot, lower friction, uphill and downhill slope, rough ground), each by bracketing and
// bisection on the simulation (tune/robustness.hpp); robustness.json, robustness.md, probes_<kind>.csv and
// robustness.png. Exit 0: limits found; 2: bad input (nothing written); 3: the nominal trot itself falls.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/results.hpp"
#include "gaittune/tune/robustness.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string best, params, controller = "osc-closed", model, out, kinds;
  double speed = NAN, warmup = NAN, duration = 6, tolerance = 0.05;
  std::vector<long long> seeds{0};
  int stage = -1, threads = 0;
  bool plots = true;
};

std::vector<tune::DisturbanceKind> parseKinds(const std::string& list) {
  std::vector<tune::DisturbanceKind> out;
  std::stringstream ss(list);
  for (std::string k; std::getline(ss, k, ',');) {
    const tune::DisturbanceKind kind = tune::disturbanceKindFromName(k, "--kinds");
    for (auto seen : out)
      if (seen == kind) throw InputError("", "--kinds", "each kind at most once (got '" + k + "' twice)");
    out.push_back(kind);
  }
  if (out.empty()) throw InputError("", "--kinds", "at least one kind");
  return out;
}

int run(const Options& o) {
  tune::RobustnessOptions ro;
  if (!o.kinds.empty()) ro.kinds = parseKinds(o.kinds);
  ro.duration = o.duration;
  ro.tolerance = o.tolerance;
  ro.threads = o.threads;
  ro.seeds.clear();
  for (long long s : o.seeds) ro.seeds.push_back(static_cast<std::uint64_t>(s));

  // The problem (robot, controller, simulation settings), the parameter set and the nominal scenario.
  tune::Problem problem;
  ControllerParams params;
  tune::Scenario nominal;
  std::string outDir = o.out;
  if (!o.best.empty()) {
    if (!o.params.empty()) throw InputError("", "--params", "either a best.yaml or --params, not both");
    requireInputFile(o.best, "best", "a best.yaml written by gaittune tune");
    const tune::BestFile best = tune::loadBest(o.best);
    problem = tune::parseProblem(best.problemText, best.problemFile);
    const int stage = tune::chooseStage(best, o.stage, o.speed, o.best);
    if (stage >= problem.stageCount())
      throw InputError(o.best, "stages",
                       "a stage of the problem (it has " + std::to_string(problem.stageCount()) + ")");
    params = best.stages[stage].params;
    nominal = tune::robustnessNominal(problem, stage);
    if (std::isfinite(o.speed)) nominal.speed = o.speed;
    if (outDir.empty()) outDir = (std::filesystem::path(o.best).parent_path() / "robustness").string();
  } else {
    if (o.params.empty()) throw InputError("", "best", "a best.yaml, or --params FILE with --controller and --speed");
    if (!std::isfinite(o.speed)) throw InputError("", "--speed", "a commanded speed with --params");
    if (outDir.empty()) throw InputError("", "--out", "an output folder with --params");
    TrotController::modeFromName(o.controller);  // a trot controller, else exit 2
    requireYamlFile(o.params, "--params", "a controller parameter file (problems/params/README.md)");
    if (!o.model.empty()) requireInputFile(o.model, "--model", "a URDF file");
    params = ControllerParams::load(o.params, o.speed);
    problem.name = "robustness";
    problem.model = o.model.empty() ? defaultModelPath() : o.model;
    problem.robotConfig = io::robotConfigPathFor(problem.model);
    problem.robot = std::make_shared<const Robot>(io::loadRobot(problem.model, problem.robotConfig));
    problem.controller = o.controller;
    problem.base = params;
    nominal.name = "robustness";
    nominal.speed = o.speed;
    nominal.warmup = 3;  // the problem files' default
    nominal.seeds = {0};
    problem.scenarios = {nominal};
  }
  requireOutputFolder(outDir, "--out");  // before the probes (minutes of simulation)
  if (std::isfinite(o.warmup)) nominal.warmup = o.warmup;

  auto progress = [](const tune::RobustnessKindResult& k) {
    std::cerr << "robustness: " << k.axis.name << ": limit " << (k.atMax() ? ">= " : "")
              << io::significant(k.sides.size() > 1 ? std::abs(k.limit()) : k.limit()) << " " << k.axis.unit << " ("
              << k.evaluations() << " probes, " << io::significant(k.wallSeconds) << " s)\n";
  };
  std::cerr << "robustness: " << problem.controller << " at " << nominal.speed << " m/s, " << nominal.warmup
            << " s warm-up + " << ro.duration << " s per probe\n";
  const tune::RobustnessSummary s = tune::analyseRobustness(problem, params, nominal, ro, progress);
  tune::writeRobustnessOutputs(s, outDir, o.plots);
  std::cout << s.markdown() << "\n-> " << outDir << "\n";
  if (s.nominalFell) {
    std::cerr << "gaittune: the nominal trot (no disturbance) falls: " << s.nominal.fallReason << " at "
              << s.nominal.fellAt << " s on " << s.nominal.fellSeeds << " of " << s.seeds.size()
              << " seeds; there is no limit to find\n";
    return 3;
  }
  return 0;
}

const Registrar reg(
    "robustness", "Largest disturbances a trot survives (pushes, mass, friction, slopes, rough ground), by bisection",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("best", o->best, "outputs/<problem>/best.yaml (or use --params)");
      app.add_option("--params", o->params, "a controller parameter file instead of a best.yaml");
      app.add_option("--controller", o->controller, "with --params: osc-closed, osc-open, hip-torque")
          ->capture_default_str();
      app.add_option("--model", o->model, "with --params: the URDF (default the built-in quadruped)");
      app.add_option("--speed", o->speed, "commanded speed (m/s; required with --params, else the tuned one)");
      app.add_option("--stage", o->stage, "gain-schedule stage (default: by --speed, else 0)");
      app.add_option("--warmup", o->warmup,
                     "s before the push (default: the problem's first scenario's warm-up; 3 with --params)");
      app.add_option("--duration", o->duration, "s simulated after the warm-up")->capture_default_str();
      app.add_option("--tolerance", o->tolerance, "relative bisection tolerance")->capture_default_str();
      app.add_option("--seeds", o->seeds, "start perturbation seeds each probe must survive (0: unperturbed)")
          ->delimiter(',')
          ->capture_default_str();
      app.add_option("--kinds", o->kinds,
                     "comma-separated: lateral_push, fore_aft_push, heavier, lighter, friction, uphill, downhill, "
                     "rough (default all)");
      app.add_option("--threads", o->threads, "threads (0: all cores, at most 1024)");
      app.add_option("--out", o->out, "output folder (default: beside best.yaml, robustness/)");
      app.add_flag("!--no-plots", o->plots, "skip the plot");
      return [o, &app]() {
        const Options& v = *o;
        checkNumbers(
            app, {{"--speed", v.speed, std::abs(v.speed) <= 20, "a speed in [-20, 20] m/s"},
                  {"--stage", double(v.stage), v.stage >= 0, "a stage index >= 0"},
                  {"--warmup", v.warmup, v.warmup >= 0 && v.warmup <= 1e4, "a warm-up in [0, 1e4] s"},
                  {"--duration", v.duration, v.duration > 0 && v.duration <= 1e4,
                   "a duration after the warm-up in (0, 1e4] s"},
                  {"--tolerance", v.tolerance, v.tolerance > 0 && v.tolerance < 1, "a relative tolerance in (0, 1)"},
                  threadsRule(v.threads)});
        if (app.count("--seeds")) {
          if (v.seeds.empty()) throw InputError("", "--seeds", "at least one seed");
          for (long long s : v.seeds)
            if (s < 0)
              throw InputError("", "--seeds", "seeds >= 0 (0: the unperturbed start; got " + std::to_string(s) + ")");
        }
        return run(v);
      };
    });

}  // namespace

}  // namespace gaittune::cli
