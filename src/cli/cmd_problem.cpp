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

// The default problems, embedded at build time (CMakeLists.txt).
extern const char kTrotTemplate[];
extern const char kTrotHipTemplate[];

namespace {

struct Options {
  std::string robot, out, controller = "osc-closed", name;
  double speed = NAN;
  int budget = 0;  // 0: the template's own
  bool force = false;
};

std::string num(double v) { return io::significant(v, 4); }

// The default 3.6 m/s problem of the built-in robot (problems/trot-3.6.yaml, or its hip-torque twin), made for this
// robot: its robot YAML and scaling: robot in place of the model, the speed as a Froude number, the controller's
// defaults in place of base_params. Every other line (parameters and bounds, scenarios and their disturbances,
// objective, constraints, search) is the default problem's, scaled on reading.
std::string fromTemplate(const std::string& text, const Options& o, const std::string& name, const std::string& rel,
                         double froude, const std::string& header, const std::string& baseValues) {
  std::istringstream in(text);
  std::ostringstream y;
  y << header;
  bool leading = true;
  for (std::string line; std::getline(in, line);) {
    if (leading && line.rfind("#", 0) == 0) continue;  // the default problem's own header
    leading = false;
    if (line.rfind("name:", 0) == 0) {
      y << "name: " << name << "\n";
    } else if (line.rfind("model:", 0) == 0) {
      y << "robot: " << rel << "\nscaling: robot\n";
    } else if (line.rfind("controller:", 0) == 0) {
      y << "controller: " << o.controller << "\n";
    } else if (line.rfind("base_params:", 0) == 0) {
      y << baseValues;
    } else if (const auto at = line.find("speed_m_s: 3.6"); at != std::string::npos) {
      y << line.substr(0, at) << "froude: " << num(froude) << line.substr(at + 14) << "\n";
    } else if (const auto me = line.find("max_evaluations: "); o.budget > 0 && me != std::string::npos) {
      y << line.substr(0, me) << "max_evaluations: " << o.budget << "\n";
    } else {
      y << line << "\n";
    }
  }
  return y.str();
}

int run(const Options& o) {
  if (!std::isfinite(o.speed) || o.speed < 0 || o.speed > 10)
    throw InputError("", "--speed", "a forward speed in [0, 10] m/s");
  if (o.controller != "osc-closed" && o.controller != "osc-open" && o.controller != "hip-torque")
    throw InputError("", "--controller", "osc-closed, osc-open or hip-torque (got '" + o.controller + "')");
  if (o.budget != 0 && (o.budget < 10 || o.budget > 100000))
    throw InputError("", "--budget", "10 to 100000 evaluations");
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
  std::ostringstream h;
  h << "# Trot at " << num(o.speed) << " m/s (Froude number " << num(froude) << ") for "
    << fs::path(o.robot).filename().string() << " (" << num(robot.model.totalMass()) << " kg, leg reach " << num(reach)
    << " m), written by `gaittune problem init`\n"
    << "# from the default 3.6 m/s problem of the built-in robot (problems/trot-3.6.yaml): the same parameters, runs,\n"
    << "# disturbances, objective, constraints and search. scaling: robot -- every value, bound and disturbance below "
       "is\n"
    << "# written for the reference robot (the built-in 76 kg quadruped, 0.64 m legs) and scaled to this one by\n"
    << "# dimensional analysis: torques and gains per radian x (m l) / (76 kg 0.64 m) = x " << num(ts)
    << " here, pushes x m,\n"
    << "# lengths x l / 0.64 m, times x sqrt(l / 0.64 m); the speed is a Froude number v^2 / (g l) "
       "(problems/README.md).\n"
    << "# Start: the controller's defaults (the hand-set trot, problems/params/hand.yaml), scaled.\n";
  // A leg plane offset from the ab/ad axis makes the knee springs' passive yaw large: damp the yaw rate instead of
  // leaving it passive (Eq. 53), and hard, as the controller holds no heading.
  bool inLine = true;
  for (const auto& L : robot.config.legs) inLine = inLine && L.chain.inLine;
  const std::string baseValues =
      inLine ? ""
             : "base_values:  # the legs are offset from the ab/ad axes: yaw rate damped, not passive (Eq. 53)\n"
               "  stance.yaw_passive: false\n"
               "  stance.k_yaw_rate: 60\n";
  const std::string text = fromTemplate(o.controller == "hip-torque" ? kTrotHipTemplate : kTrotTemplate, o, name, rel,
                                        froude, h.str(), baseValues);
  if (out == "-") {
    std::cout << text;
  } else {
    io::writeFileAtomic(out, text);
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
      init->add_option("--budget", o->budget, "evaluations (default the default problem's)");
      init->add_flag("--force", o->force, "replace an existing output file");
      return [o]() { return run(*o); };
    });

}  // namespace

}  // namespace gaittune::cli
