// gaittune simulate: run a controller in the Bullet simulation, write trajectory.csv and summary.json.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"
#include "gaittune/sim/robot_config.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string model, config, controller = "stand", out, terrain = "flat", params;
  double duration = 5, dt = 1e-3, rate = 1000, speed = 0, dropHeight = 0;
  int iterations = -1;
  bool rigid = false;
};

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

  // Start in the stand pose with the feet on the ground (the sphere bottoms at the terrain height).
  RobotState x0 = sim.state();
  {
    DynamicsWorkspace ws(model);
    forwardKinematics(model, ws, x0.q);
    double lift = -1e300;
    for (int f : cfg.feet) {
      const Vec3 p = framePositionWorld(model, ws, f);
      lift = std::max(lift, sim.groundHeight(p.x(), p.y()) + cfg.footRadius - p.z());
    }
    x0.q[2] += lift + o.dropHeight;
  }
  sim.setState(x0);
  // The knee actuators start where the controller first asks them to be (no start-up ramp of delta).
  {
    Commands first;
    first.resize(model, cfg);
    controller->reset(sim.state(), sim.time());
    controller->compute(sim.time(), sim.state(), sim.contacts(), first);
    if (first.kneeDelta.size()) sim.setKneeDelta(first.kneeDelta);
  }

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
  j["fell"] = s.fell;
  j["fall_reason"] = s.fallReason;
  j["survived_s"] = s.survivedSeconds;
  j["control_steps"] = s.controlSteps;
  j["real_time_factor"] = s.realTimeFactor;
  j["wall_s"] = s.wallSeconds;
  j["bullet_us_per_step"] = s.controlSteps ? 1e6 * s.bulletSeconds / s.controlSteps : 0.0;
  j["controller_us_per_step"] = s.controlSteps ? 1e6 * s.controllerSeconds / s.controlSteps : 0.0;
  j["foot_drift_max_m"] = s.footDriftMax;
  j["grf_z_over_mg"] = s.grfZOverMg;
  j["max_foot_penetration_m"] = s.maxPenetration;
  j["base_height_min_m"] = s.minBodyHeight;
  j["base_height_max_m"] = s.maxBodyHeight;
  // Gait scores: means / RMS / maxima over [scored_from_s, end] only (start-up transient not scored).
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); };
  j["scored_from_s"] = s.scoreFrom;
  j["scoring_note"] = "means, RMS and maxima of speeds, TOF heights, stance roll/pitch, slips, cost of transport and "
                      "torque saturation are taken after scored_from_s (the first 5 s are not scored)";
  j["commanded_speed_m_s"] = o.speed;
  j["steps"] = s.steps;
  j["no_flight_steps"] = s.noFlightSteps;
  j["mean_speed_x"] = num(s.meanSpeedX);
  j["mean_speed_error"] = num(s.speedErrMean);
  j["speed_error_rms"] = num(s.speedErrRms);
  j["mean_speed_y"] = num(s.meanSpeedY);
  j["speed_y_rms"] = num(s.rmsSpeedY);
  j["mean_yaw_rate"] = num(s.meanYawRate);
  j["yaw_rate_rms"] = num(s.rmsYawRate);
  j["tof_count"] = s.tofCount;
  j["tof_height_mean_m"] = num(s.tofHeightMean);
  j["tof_height_min_m"] = num(s.tofHeightMin);
  j["tof_height_max_m"] = num(s.tofHeightMax);
  j["stance_roll_err_rms_deg"] = num(s.stanceRollErrRmsDeg);
  j["stance_roll_err_max_deg"] = num(s.stanceRollErrMaxDeg);
  j["stance_pitch_err_rms_deg"] = num(s.stancePitchErrRmsDeg);
  j["stance_pitch_err_max_deg"] = num(s.stancePitchErrMaxDeg);
  j["stance_roll_rms_deg"] = num(s.stanceRollRmsDeg);
  j["stance_roll_max_deg"] = num(s.stanceRollMaxDeg);
  j["stance_pitch_rms_deg"] = num(s.stancePitchRmsDeg);
  j["stance_pitch_max_deg"] = num(s.stancePitchMaxDeg);
  j["peak_grf_n"] = s.peakGrf;
  j["peak_grf_z_n"] = s.peakGrfZ;
  j["friction_slip_steps"] = s.frictionSlipSteps;
  j["friction_slip_fraction"] = num(s.frictionSlipFraction);
  j["friction_cone_violations"] = s.frictionConeViolations;
  j["cost_of_transport"] = num(s.costOfTransport);
  j["torque_saturation_fraction"] = num(s.torqueSaturationFraction);
  j["distance_x_m"] = num(s.distanceX);
  if (!o.params.empty()) j["params"] = o.params;
  const std::string tmp = o.out + "/summary.json.tmp";
  {
    std::ofstream f(tmp);
    f << j.dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, o.out + "/summary.json");
  std::cout << "simulate: " << o.controller << " " << s.survivedSeconds << " s"
            << (s.fell ? " (fell: " + s.fallReason + ")" : "") << ", drift " << s.footDriftMax * 1e3 << " mm, GRF/mg "
            << s.grfZOverMg << ", steps " << s.steps << ", vx " << s.meanSpeedX << ", roll/pitch err rms "
            << s.stanceRollErrRmsDeg << "/" << s.stancePitchErrRmsDeg << " deg, " << s.realTimeFactor << "x real time -> " << o.out << "\n";
  return 0;
}

const Registrar reg(
    "simulate", "Run a controller in the Bullet simulation (trajectory.csv, summary.json)", [](CLI::App& app) {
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
      return [o]() { return run(*o); };
    });

}  // namespace

}  // namespace gaittune::cli
