// gaittune simulate: run a controller in the Bullet simulation, write trajectory.csv and summary.json.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/command.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/control/controller_params.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/sim/run_output.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string model, config, robot, controller = "stand", out, terrain = "flat", params, commands;
  double duration = 5, dt = 1e-3, rate = 1000, speed = 0, dropHeight = 0;
  int iterations = -1;
  long long perturbSeed = 0;  // the tuner's perturbed starts (a problem's perturb_seeds), 0: none
  bool rigid = false, plots = true, scale = false;
  bool controllerGiven = false, speedGiven = false, durationGiven = false;
};

// Without --controller: the standing controller, unless the command asks for a gait (--params or --speed, which
// only the trot controllers take): then the trot that best.yaml was tuned for, else osc-closed. A standing robot
// for 10 s and exit 0 when the user asked for 2.5 m/s was the surprise.
std::string chooseController(const Options& o) {
  if (o.controllerGiven || (o.params.empty() && !o.speedGiven && o.commands.empty())) return o.controller;
  std::string c = "osc-closed";
  if (!o.params.empty()) {
    const std::string named = ControllerParams::controllerOf(io::readFile(o.params));
    if (!named.empty() && controllerTakesParams(named)) c = named;
  }
  std::cerr << "simulate: no --controller: running " << c << " (the trot, since "
            << (!o.params.empty() ? "--params"
                : o.speedGiven    ? "--speed"
                                  : "--commands")
            << " was given; --controller stand to stand)\n";
  return c;
}

int run(Options o) {
  if (!o.robot.empty() && (!o.model.empty() || !o.config.empty()))
    throw InputError("", "--robot", "either --robot (a robot YAML naming its URDF) or --model [--robot-config]");
  if (!o.robot.empty()) requireYamlFile(o.robot, "--robot", "a robot YAML (gaittune robot init writes one)");
  if (!o.model.empty()) requireInputFile(o.model, "--model", "a URDF file");
  if (!o.config.empty()) requireYamlFile(o.config, "--robot-config", "a robot YAML");
  if (!o.params.empty())
    requireYamlFile(o.params, "--params",
                    "a controller parameter file (problems/params/README.md) or a best.yaml from gaittune tune");
  std::optional<CommandSchedule> commands;
  if (!o.commands.empty()) {
    if (o.speedGiven) throw InputError("", "--speed", "either --speed or --commands (its steps give the speeds)");
    requireYamlFile(o.commands, "--commands", "a command schedule (problems/courses/README.md)");
    commands = CommandSchedule::load(o.commands);
    o.speed = commands->forwardSpeed();
    if (!o.durationGiven && std::isfinite(commands->duration())) o.duration = commands->duration();
  }
  o.controller = chooseController(o);
  if (!controllerTakesParams(o.controller)) {
    if (commands)
      throw InputError("", "--commands", "no --commands with --controller " + o.controller + " (it stands)");
    // The standing controller neither walks nor reads parameters: asking it to is a mistake, not a run.
    if (o.speedGiven && o.speed != 0)
      throw InputError("", "--speed", "no --speed with --controller " + o.controller + " (it stands; a trot walks)");
    if (!o.params.empty())
      throw InputError("", "--params", "no --params with --controller " + o.controller + " (it takes none)");
  }
  if (o.out.empty()) throw InputError("", "--out", "an output folder");
  requireOutputFolder(o.out, "--out");
  const std::string modelPath = !o.robot.empty()  ? io::urdfOfRobotYaml(o.robot)
                                : o.model.empty() ? defaultModelPath()
                                                  : o.model;
  if (o.robot.empty() && o.config.empty() && io::isFile(io::robotConfigPathFor(modelPath)))
    requireYamlFile(io::robotConfigPathFor(modelPath), "--robot-config", "the robot YAML beside the URDF");
  const Robot robot = io::loadRobot(modelPath, o.robot.empty() ? o.config : o.robot);
  const Model& model = robot.model;
  const RobotConfig& cfg = robot.config;

  ControllerContext ctx{model, cfg, o.rate, o.params, o.speed, commands ? &*commands : nullptr};
  std::unique_ptr<Controller> controller;  // before the world is built: bad names fail fast
  if (o.scale && controllerTakesParams(o.controller)) {
    // The parameter set is written for the reference robot: scale it to this one (ControllerParams::scaledTo).
    const RobotScale sc = robotScale(robot);
    const ControllerParams base = o.params.empty() ? ControllerParams{} : ControllerParams::load(o.params, o.speed);
    controller = makeController(o.controller, ctx, base.scaledTo(sc.mass, sc.length, sc.height));
  } else {
    controller = makeController(o.controller, ctx);
  }

  sim::SimOptions so;
  so.dt = o.dt;
  so.terrain = sim::Terrain::parse(o.terrain);
  if (o.iterations > 0) so.solverIterations = o.iterations;
  if (o.rigid) so.contactStiffness = 0;
  sim::Simulation sim(model, cfg, so);

  // Start in the stand pose with the feet on the ground; the knee actuators where the controller wants them.
  sim::StartOptions start;
  start.dropHeight = o.dropHeight;
  start.perturbSeed = static_cast<std::uint64_t>(o.perturbSeed);
  sim::startRun(sim, *controller, sim::startState(sim, start));

  sim::SimulateOptions opt;
  opt.duration = o.duration;
  opt.controlRate = o.rate;
  opt.commandedSpeed = o.speed;
  sim::Trajectory traj;
  const sim::SimulateSummary s = sim::simulate(sim, *controller, opt, &traj);

  sim::writeTrajectoryCsv(o.out + "/trajectory.csv", traj);
  const sim::SimulateRunInfo info{o.controller, modelPath, o.params, so,
                                  o.duration,   o.rate,    o.speed,  start.perturbSeed};
  const nlohmann::ordered_json j = sim::simulateSummaryJson(info, s);
  io::writeFileAtomic(o.out + "/summary.json", j.dump(2) + "\n");
  if (o.plots) sim::writeGaitPlots(o.out, traj, o.speed);
  if (o.plots && commands) sim::writeCoursePlots(o.out, traj);
  auto v = [](double x) { return io::significant(x); };
  std::cout << "simulate: " << o.controller << " " << v(s.survivedSeconds) << " s"
            << (s.fell ? " (fell: " + s.fallReason + ")" : "") << ", drift " << v(s.footDriftMax * 1e3)
            << " mm, GRF/mg " << v(s.grfZOverMg) << ", steps " << s.steps << ", vx " << v(s.meanSpeedX)
            << ", roll/pitch err rms " << v(s.stanceRollErrRmsDeg) << "/" << v(s.stancePitchErrRmsDeg) << " deg"
            << (s.steps > 0 && std::isfinite(s.touchdownSpreadMeanMs)
                    ? " (pairs land " + v(s.touchdownSpreadMeanMs) + " ms apart)"
                    : "")
            << ", " << v(s.realTimeFactor) << "x real time -> " << o.out << "\n";
  if (commands)
    std::cout << "simulate: tracking rms vx/vy " << v(s.trackVxRms) << "/" << v(s.trackVyRms) << " m/s, wz "
              << v(s.trackWzRms) << " rad/s; heading error " << v(s.headingErrEndDeg) << " deg at the end (max "
              << v(s.headingErrMaxDeg) << "), " << v(s.pathDeviationEnd) << " m from the commanded path (max "
              << v(s.pathDeviationMax) << ")\n";
  if (s.fell) std::cout << "simulate: the fall: " << s.fallCause << "\n";
  return 0;
}

const Registrar reg(
    "simulate", "Run a controller in the Bullet simulation (trajectory.csv, summary.json, gait plots)",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option(
          "--model", o->model,
          "URDF of the robot (default: models/quadruped.urdf of gaittune's data, share/gaittune when installed)");
      app.add_option("--robot-config", o->config, "robot YAML (default: the URDF's path with .yaml)");
      app.add_option("--robot", o->robot, "robot YAML naming its URDF (instead of --model)");
      app.add_flag("--scale", o->scale,
                   "the parameters are the reference robot's: scale them to this robot (problems/README.md)");
      std::string names;
      for (const auto& n : controllerNames()) names += (names.empty() ? "" : ", ") + n;
      app.add_option("--controller", o->controller, "controller: " + names)->capture_default_str();
      app.add_option("--duration", o->duration, "simulated time (s)")->capture_default_str();
      app.add_option("--out", o->out, "output folder")->required();
      app.add_option("--terrain", o->terrain, "flat, slope:RAD, steps:H[:CELL[:SEED]], noise:H[:CELL[:SEED]]")
          ->capture_default_str();
      app.add_option("--dt", o->dt, "simulation time step (s)")->capture_default_str();
      app.add_option("--rate", o->rate, "control rate (Hz)")->capture_default_str();
      app.add_option("--solver-iterations", o->iterations, "Bullet solver iterations (default: SimOptions)");
      app.add_flag("--rigid", o->rigid, "rigid contact instead of the soft (penalty-like) contact");
      app.add_option("--drop", o->dropHeight, "start this high above the ground (m)")->capture_default_str();
      app.add_option("--perturb-seed", o->perturbSeed,
                     "start from the perturbed stand pose of this seed, as a problem's perturb_seeds (0: none)")
          ->capture_default_str();
      app.add_option("--params", o->params, "controller parameter file (controllers that take one)");
      app.add_option("--speed", o->speed, "commanded forward speed (m/s)")->capture_default_str();
      app.add_option("--commands", o->commands,
                     "command schedule: speeds, yaw rates, headings over time (problems/courses/*.yaml)");
      app.add_flag("!--no-plots", o->plots, "skip gait.png / fig9.png / fig11.png");
      return [o, &app]() {
        Options v = *o;
        v.controllerGiven = app.count("--controller") > 0;
        v.speedGiven = app.count("--speed") > 0;
        v.durationGiven = app.count("--duration") > 0;
        checkNumbers(app, {{"--duration", v.duration, v.duration > 0 && v.duration <= 1e6, "a duration in (0, 1e6] s"},
                           {"--dt", v.dt, v.dt > 0 && v.dt <= 0.1, "a time step in (0, 0.1] s"},
                           {"--rate", v.rate, v.rate > 0 && v.rate <= 1e6, "a control rate in (0, 1e6] Hz"},
                           {"--solver-iterations", double(v.iterations), v.iterations >= 1, "at least 1 iteration"},
                           {"--drop", v.dropHeight, v.dropHeight >= 0 && v.dropHeight <= 10, "a height in [0, 10] m"},
                           {"--perturb-seed", double(v.perturbSeed), v.perturbSeed >= 0 && v.perturbSeed <= 1000000000,
                            "a seed in [0, 1e9]"},
                           {"--speed", v.speed, std::abs(v.speed) <= 20, "a speed in [-20, 20] m/s"}});
        return run(v);
      };
    });

}  // namespace

}  // namespace gaittune::cli
