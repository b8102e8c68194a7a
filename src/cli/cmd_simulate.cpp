// gaittune simulate: run a controller in the Bullet simulation, write trajectory.csv and summary.json.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"
#include "gaittune/sim/robot_config.hpp"
#include "gaittune/sim/run_output.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string model, config, controller = "stand", out, terrain = "flat", params;
  double duration = 5, dt = 1e-3, rate = 1000, speed = 0, dropHeight = 0;
  int iterations = -1;
  bool rigid = false, plots = true;
};

// The paper's Fig. 9 (velocities, height, roll and pitch with their targets over the last 2.5 steps) and Fig. 11
// (the ground reaction forces of one stance of the LF+RH pair) from the trajectory CSV. Trot controllers only.
void writeStepPlots(const std::string& dir, const sim::Trajectory& t) {
  const int cSteps = t.column("steps"), cTime = t.column("time_s"), cPair = t.column("pair0_phase");
  if (cSteps < 0 || cPair < 0 || t.rows() < 10) return;
  std::vector<double> tdTimes;
  for (int r = 1; r < t.rows(); ++r)
    if (t.at(r, cSteps) > t.at(r - 1, cSteps)) tdTimes.push_back(t.at(r, cTime));
  const double tEnd = t.at(t.rows() - 1, cTime);
  if (tdTimes.size() < 4) return;
  const size_t n = tdTimes.size();
  const double stepT = (tdTimes[n - 1] - tdTimes[n - 4]) / 3;
  const std::string csv = dir + "/trajectory.csv";
  char range[96];
  std::snprintf(range, sizeof range, "[%.4f:%.4f]", std::max(0.0, tEnd - 2.5 * stepT), tEnd);
  auto panel = [&](const std::string& title, const std::string& ylabel, std::vector<io::PlotSeries> s) {
    io::PlotPanel p;
    p.title = title;
    p.xlabel = "time (s)";
    p.ylabel = ylabel;
    p.xrange = range;
    p.series = std::move(s);
    return p;
  };
  const std::string target = "dt 2 lw 2 lc rgb '#cc0000'";
  auto S = [&](const std::string& y, const std::string& title, const std::string& extra = "") {
    io::PlotSeries r;
    r.csvPath = csv;
    r.xColumn = "time_s";
    r.yColumn = y;
    r.title = title;
    r.extra = extra;
    return r;
  };
  std::vector<io::PlotPanel> fig9 = {
      panel("forward velocity", "v_x (m/s)", {S("world_vx_m_s", "v_x"), S("speed_cmd_m_s", "command", target)}),
      panel("lateral velocity", "v_y (m/s)", {S("world_vy_m_s", "v_y")}),
      panel("height", "z (m)", {S("base_z_m", "base height")}),
      panel("roll", "roll (deg)", {S("roll_deg", "roll"), S("roll_des_deg", "desired", target)}),
      panel("pitch", "pitch (deg)", {S("pitch_deg", "pitch"), S("pitch_des_deg", "desired", target)})};
  io::renderPlot(dir + "/fig9_last_steps.png", fig9, 900, 1300);
  // Fig. 11: the last complete stance of pair 0 (touchdown phase 2 entered, swing phase 0 entered).
  double t0 = -1, t1 = -1;
  for (int r = t.rows() - 1; r > 0 && t0 < 0; --r) {
    const double ph = t.at(r, cPair), prev = t.at(r - 1, cPair);
    if (t1 < 0 && ph == 0 && prev >= 2) t1 = t.at(r, cTime);
    if (t1 > 0 && ph == 2 && prev < 2) t0 = t.at(r, cTime);
  }
  if (t0 < 0) return;
  std::snprintf(range, sizeof range, "[%.4f:%.4f]", t0 - 0.01, t1 + 0.01);
  std::vector<io::PlotPanel> fig11;
  for (const char* axis : {"x", "y", "z"}) {
    const std::string a = axis;
    fig11.push_back(panel("GRF " + a + " over one stance of LF+RH", "F_" + a + " (N)",
                          {S("lf_foot_grf_" + a + "_n", "LF"), S("rh_foot_grf_" + a + "_n", "RH", "dt 2")}));
  }
  io::renderPlot(dir + "/fig11_grf_one_step.png", fig11, 900, 900);
}

int run(const Options& o) {
  const std::string modelPath = o.model.empty() ? defaultModelPath() : o.model;
  Model model = loadUrdf(modelPath);
  attachUrdfCollisions(model, modelPath);
  const std::string cfgPath = o.config.empty() ? sim::robotConfigPathFor(modelPath) : o.config;
  const RobotConfig cfg = sim::loadRobotConfig(cfgPath, model);
  if (o.out.empty()) throw InputError("", "--out", "an output folder");

  ControllerContext ctx{model, cfg, o.rate, o.params, o.speed};
  auto controller = makeController(o.controller, ctx);  // before the world is built: bad names fail fast

  sim::SimOptions so;
  so.dt = o.dt;
  so.terrain = sim::Terrain::parse(o.terrain);
  if (o.iterations > 0) so.solverIterations = o.iterations;
  if (o.rigid) so.contactStiffness = 0;
  sim::Simulation sim(model, cfg, so);

  // Start in the stand pose with the feet on the ground; the knee actuators where the controller wants them.
  sim::StartOptions start;
  start.dropHeight = o.dropHeight;
  sim::startRun(sim, *controller, sim::startState(sim, start));

  sim::SimulateOptions opt;
  opt.duration = o.duration;
  opt.controlRate = o.rate;
  opt.commandedSpeed = o.speed;
  sim::Trajectory traj;
  const sim::SimulateSummary s = sim::simulate(sim, *controller, opt, &traj);

  sim::writeTrajectoryCsv(o.out + "/trajectory.csv", traj);
  nlohmann::ordered_json j;
  j["controller"] = o.controller;
  j["model"] = modelPath;
  j["terrain"] = so.terrain.describe();
  j["duration_s"] = o.duration;
  j["dt_s"] = so.dt;
  j["control_rate_hz"] = o.rate;
  j["solver_iterations"] = so.solverIterations;
  j["contact_stiffness_n_m"] = so.contactStiffness;
  j["contact_damping_n_s_m"] = so.contactDamping;
  const nlohmann::ordered_json metrics = sim::summaryJson(s, o.speed);
  for (const auto& [key, value] : metrics.items()) j[key] = value;
  if (!o.params.empty()) j["params"] = o.params;
  const std::string tmp = o.out + "/summary.json.tmp";
  {
    std::ofstream f(tmp);
    f << j.dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, o.out + "/summary.json");
  if (o.plots) {
    sim::writeGaitPlots(o.out, traj, o.speed);
    writeStepPlots(o.out, traj);  // issue 4: Fig. 9 with lateral velocity over 2.5 steps, Fig. 11
  }
  std::cout << "simulate: " << o.controller << " " << s.survivedSeconds << " s"
            << (s.fell ? " (fell: " + s.fallReason + ")" : "") << ", drift " << s.footDriftMax * 1e3 << " mm, GRF/mg "
            << s.grfZOverMg << ", steps " << s.steps << ", vx " << s.meanSpeedX << ", roll/pitch err rms "
            << s.stanceRollErrRmsDeg << "/" << s.stancePitchErrRmsDeg << " deg, " << s.realTimeFactor
            << "x real time -> " << o.out << "\n";
  return 0;
}

const Registrar reg(
    "simulate", "Run a controller in the Bullet simulation (trajectory.csv, summary.json, gait plots)",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("--model", o->model, "URDF of the robot (default models/quadruped.urdf)");
      app.add_option("--robot-config", o->config, "robot YAML (default: the URDF's path with .yaml)");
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
      app.add_option("--params", o->params, "controller parameter file (controllers that take one)");
      app.add_option("--speed", o->speed, "commanded forward speed (m/s)")->capture_default_str();
      app.add_flag("!--no-plots", o->plots, "skip gait.png / fig9.png");
      return [o]() { return run(*o); };
    });

}  // namespace

}  // namespace gaittune::cli
