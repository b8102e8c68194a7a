// gaittune problem init --robot robot.yaml --speed V [-o problem.yaml]: a tuning problem for any quadruped, its
// parameter values and bounds written for the reference robot and scaled to this one (scaling: robot; the speed as
// a Froude number), so the same text serves a 12 kg and an 87 kg robot (problems/README.md "Scaling").
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/robot_description.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string robot, out, controller = "osc-closed", name;
  double speed = NAN;
  int budget = 700;
  bool force = false;
};

std::string num(double v) { return io::significant(v, 4); }

int run(const Options& o) {
  if (!std::isfinite(o.speed) || o.speed < 0 || o.speed > 10)
    throw InputError("", "--speed", "a forward speed in [0, 10] m/s");
  if (o.controller != "osc-closed" && o.controller != "osc-open" && o.controller != "hip-torque")
    throw InputError("", "--controller", "osc-closed, osc-open or hip-torque (got '" + o.controller + "')");
  if (o.budget < 10 || o.budget > 100000) throw InputError("", "--budget", "10 to 100000 evaluations");
  requireYamlFile(o.robot, "--robot", "a robot YAML (gaittune robot init writes one)");
  const std::string out = o.out.empty() ? "problem.yaml" : o.out;
  if (out != "-") requireOutputFile(out, "-o");
  const Robot robot = io::loadRobotYaml(o.robot);
  if (robot.config.legs.size() != 4) throw InputError(o.robot, "feet", "a quadruped (" + robot.config.legsError + ")");
  const double reach = robotScale(robot).reach;
  const double froude = o.speed * o.speed / (9.81 * reach);
  if (out != "-" && io::pathExists(out) && !o.force)
    throw InputError(out, "-o", "a new file (this one exists; pass --force to replace it)");
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(fs::path(out == "-" ? "problem.yaml" : out)).parent_path();
  const std::string rel =
      fs::absolute(o.robot).lexically_normal().lexically_relative(dir.lexically_normal()).generic_string();
  std::string name = o.name;
  if (name.empty()) {
    name = fs::path(o.robot).stem().string() + "-trot-" + num(o.speed);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  }
  const double ts = torqueScale(robot.model.totalMass(), reach);
  std::ostringstream y;
  y << "# Trot at " << num(o.speed) << " m/s for " << fs::path(o.robot).filename().string() << " ("
    << num(robot.model.totalMass()) << " kg, leg reach " << num(reach) << " m), written by `gaittune problem init`.\n"
    << "# scaling: robot -- every value and bound below is written for the reference robot (the built-in 76 kg\n"
    << "# quadruped, 0.64 m legs) and scaled to this one by dimensional analysis: torques and gains per radian x (m "
       "l)\n"
    << "# / (76 kg 0.64 m) = x " << num(ts) << " here, lengths x l / 0.64 m, times x sqrt(l / 0.64 m); the speed is a\n"
    << "# Froude number v^2 / (g l). The same text therefore fits a 12 kg and an 87 kg robot (problems/README.md).\n"
    << "# Start: the controller's defaults, scaled (ControllerParams, problems/params/README.md).\n"
    << "name: " << name << "\n"
    << "robot: " << rel << "\n"
    << "scaling: robot\n"
    << "controller: " << o.controller << "\n"
    << "# Fixed (not tuned): yaw rate damped to zero rather than left passive (Eq. 53) -- with an ab/ad-hip offset "
       "the\n"
    << "# legs' passive yaw is large -- and damped hard: the controller holds no heading, so a yaw rate left over\n"
    << "# integrates (at the default 20 1/s the second quadruped's tuned trot turned 35-55 deg in 30 s, which the\n"
    << "# 14 s runs do not see; at 60 1/s it keeps its heading within 3 deg).\n"
    << "base_values:\n"
    << "  stance.yaw_passive: false\n"
    << "  stance.k_yaw_rate: 60\n"
    << "parameters:\n"
    << "  - {name: gait.accel, bounds: [0.3, 3.0], scale: log}\n"
    << "  - {name: gait.height_tof, bounds: [0.55, 0.70]}\n"
    << "  - {name: gait.stance_time, bounds: [0.10, 0.40]}\n"
    << "  - {name: step.neutral_gain, bounds: [0.3, 1.6]}\n"
    << "  - {name: step.k_vx, bounds: [0.0, 0.3]}\n"
    << "  - {name: step.ki_vx, bounds: [0.0, 0.3]}\n"
    << "  - {name: step.leg_length_td, bounds: [0.50, 0.62]}\n"
    << "  - {name: step.max_td_angle, bounds: [0.3, 0.9]}\n"
    << "  - {name: step.thrust_energy, bounds: [4, 120], scale: log}\n"
    << "  - {name: step.k_height, bounds: [50, 5000], scale: log}\n"
    << "  - {name: step.thrust_max, bounds: [20, 300], scale: log}\n"
    << "  - {name: step.thrust_rate, bounds: [1, 60], scale: log}\n"
    << "  - {name: step.td_preload, bounds: [0.0, 0.3]}\n"
    << "  - {name: swing.retract, bounds: [0.04, 0.20]}\n"
    << "  - {name: swing.extend_time, bounds: [0.01, 0.1]}\n"
    << "  - {name: swing.swing_fraction, bounds: [0.3, 1.5]}\n"
    << "  - {name: swing.kp_hip, bounds: [100, 3000], scale: log}\n"
    << "  - {name: swing.kd_hip, bounds: [2, 80], scale: log}\n";
  if (o.controller == "hip-torque")
    y << "  - {name: hip.k_pitch, bounds: [200, 6000], scale: log}\n"
      << "  - {name: hip.kd_pitch, bounds: [10, 400], scale: log}\n"
      << "  - {name: hip.k_roll, bounds: [100, 4000], scale: log}\n";
  else
    y << "  - {name: stance.k_pitch, bounds: [100, 5000], scale: log}\n"
      << "  - {name: stance.kd_pitch, bounds: [10, 250], scale: log}\n"
      << "  - {name: stance.k_roll, bounds: [100, 5000], scale: log}\n"
      << "  - {name: stance.kd_roll, bounds: [10, 250], scale: log}\n";
  y << "scenarios:\n"
    << "  - name: cruise\n"
    << "    froude: " << num(froude) << "  # " << num(o.speed) << " m/s on " << num(reach) << " m legs\n"
    << "    duration_s: 14\n"
    << "    warmup_s: 6\n"
    << "    perturb_seeds: [1, 2, 3, 4]\n"
    << "aggregation: mean\n"
    << "objective:\n"
    << "  survival: 100\n"
    << "  speed_error: 20\n"
    << "  roll_pitch: 10  # stance roll/pitch tracking (deg): the paper's Fig. 9 claim is a tenth of a degree\n"
    << "  tof_height: 5\n"
    << "  lateral_drift: 1\n"
    << "  yaw: 1\n"
    << "constraints:\n"
    << "  must_not_fall: true\n"
    << "  penalty: 100\n"
    << "optimizer:\n"
    << "  algorithm: [GN_CRS2_LM, LN_SBPLX]\n"
    << "  budget_split: [0.6, 0.4]\n"
    << "  max_evaluations: " << o.budget << "\n"
    << "  max_time_s: 1800\n"
    << "  initial_step: 0.1\n"
    << "  seed: 1\n";
  if (out == "-") {
    std::cout << y.str();
  } else {
    io::writeFileAtomic(out, y.str());
    std::cerr << "problem init: wrote " << out << " (Froude number " << num(froude) << "; tune it with: gaittune tune "
              << out << ")\n";
  }
  return 0;
}

const Registrar reg(
    "problem", "Write a tuning problem for a robot (problem init --robot R --speed V)", [](CLI::App& app) {
      app.require_subcommand(1);
      auto o = std::make_shared<Options>();
      CLI::App* init = app.add_subcommand("init", "A trot tuning problem scaled to the robot");
      init->add_option("--robot", o->robot, "robot YAML (gaittune robot init writes one)")->required();
      init->add_option("--speed", o->speed, "target forward speed (m/s)")->required();
      init->add_option("-o,--output", o->out, "problem file to write (default problem.yaml; - for stdout)");
      init->add_option("--controller", o->controller, "osc-closed, osc-open or hip-torque")->capture_default_str();
      init->add_option("--name", o->name, "problem name (outputs/<name>; default from the robot and speed)");
      init->add_option("--budget", o->budget, "evaluations")->capture_default_str();
      init->add_flag("--force", o->force, "replace an existing output file");
      return [o]() { return run(*o); };
    });

}  // namespace

}  // namespace gaittune::cli
