// gaittune problem init --robot robot.yaml --speed V|max [-o problem.yaml]: a tuning problem for any quadruped, its
// parameter values and bounds written for the reference robot and scaled to this one (scaling: robot; the speed as
// a Froude number), so the same text serves a 12 kg and an 87 kg robot (problems/README.md "Scaling"). --envelope:
// the built-in robot's command envelope (problems/envelope.yaml), its commands scaled by Froude number.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/robot.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/speed_ladder.hpp"
#include "gaittune/tune/study_rules.hpp"
#include "gaittune/tune/trot_limits.hpp"

namespace gaittune::cli {

// The default problems, embedded at build time (CMakeLists.txt).
extern const char kTrotTemplate[];
extern const char kTrotHipTemplate[];
extern const char kEnvelopeTemplate[];
extern const char kSteerParams[];

namespace {

struct Options {
  std::string robot, out, controller = "osc-closed", name;
  std::string speed;      // m/s, or "max": the top-speed mode
  bool envelope = false;  // the command envelope instead of a speed
  int budget = 0;         // 0: the template's own
  bool force = false;
};

std::string num(double v) { return io::significant(v, 4); }

struct BaseValue {
  std::string name;
  double value;  // the reference robot's (scaled on reading, as every value of the problem)
  std::string why;
};

// What the template becomes for this robot.
struct Made {
  std::string name, rel, header;
  double froude = 0;             // one speed: the scenarios' Froude number
  std::vector<double> speeds;    // the top-speed mode: the stages' speeds (m/s), rising
  std::string envelope;          // the envelope mode: its grid, the problem's envelope: line
  std::vector<BaseValue> fixed;  // the base values (a tuned parameter's bounds are widened to hold its value)
};

// The base_values: block of the problem file.
std::string baseValuesYaml(const std::vector<BaseValue>& values) {
  std::string b;
  for (const BaseValue& v : values) {
    const bool flag = ControllerParams::spec(v.name).isFlag();
    b += "  " + v.name + ": " + (flag ? std::string(v.value != 0 ? "true" : "false") : io::shortest(v.value)) +
         (v.why.empty() ? "" : "  # " + v.why) + "\n";
  }
  return b.empty() ? "" : "base_values:\n" + b;
}

// The base value a template line "  - {name: N, ...}" tunes, if any.
const BaseValue* fixedParameter(const std::string& line, const std::vector<BaseValue>& fixed) {
  for (const BaseValue& v : fixed)
    if (line.find("{name: " + v.name + ",") != std::string::npos) return &v;
  return nullptr;
}

// A parameter line of the template, "  - {name: N, bounds: [A, B]...}", with the bounds widened to hold v.
std::string widenedBounds(const std::string& line, double v) {
  const auto b = line.find("bounds: [");
  const auto e = line.find(']', b);
  if (b == std::string::npos || e == std::string::npos) return line;
  const std::string inside = line.substr(b + 9, e - b - 9);
  const auto comma = inside.find(',');
  const double lo = std::stod(inside.substr(0, comma)), hi = std::stod(inside.substr(comma + 1));
  if (v >= lo && v <= hi) return line;
  return line.substr(0, b + 9) + num(std::min(lo, 0.8 * v)) + ", " + num(std::max(hi, 1.25 * v)) + line.substr(e);
}

// The default 3.6 m/s problem of the built-in robot (problems/trot-3.6.yaml, or its hip-torque twin), made for this
// robot: its robot YAML and scaling: robot in place of the model, the speed as a Froude number (or, in the top-speed
// mode, a gain schedule of rising speeds, each stage warm-started from the one below), the controller's defaults in
// place of base_params. Every other line (parameters and bounds, scenarios and their disturbances, objective,
// constraints, search) is the default problem's, scaled on reading.
std::string fromTemplate(const std::string& text, const Options& o, const Made& m) {
  std::istringstream in(text);
  std::ostringstream y;
  y << m.header;
  bool leading = true;
  for (std::string line; std::getline(in, line);) {
    if (leading && line.rfind("#", 0) == 0) continue;  // the default problem's own header
    leading = false;
    const auto at = line.find("speed_m_s: 3.6");
    if (line.rfind("name:", 0) == 0) {
      y << "name: " << m.name << "\n";
    } else if (line.rfind("model:", 0) == 0) {
      y << "robot: " << m.rel << "\nscaling: robot\n";
    } else if (line.rfind("controller:", 0) == 0) {
      y << "controller: " << o.controller << "\n";
    } else if (line.rfind("base_params:", 0) == 0) {
      y << baseValuesYaml(m.fixed);
    } else if (line.rfind("envelope:", 0) == 0) {
      y << m.envelope << "\n";
    } else if (line.rfind("scenarios:", 0) == 0 && !m.speeds.empty()) {
      y << "speeds: [";
      for (size_t k = 0; k < m.speeds.size(); ++k) y << (k ? ", " : "") << num(m.speeds[k]);
      y << "]  # m/s: the top-speed mode's stages, each warm-started from the one below\n"
        << "stop_at_infeasible: true  # the climb ends at its first infeasible stage\n"
        << line << "\n";
    } else if (at != std::string::npos && !m.speeds.empty()) {
      const std::string rest = line.substr(at + 14);
      const std::string head = line.substr(0, at);
      if (head.find_first_not_of(' ') == std::string::npos && rest.empty()) continue;  // a line of its own
      y << head << (rest.rfind(", ", 0) == 0 ? rest.substr(2) : rest) << "\n";
    } else if (at != std::string::npos) {
      y << line.substr(0, at) << "froude: " << num(m.froude) << line.substr(at + 14) << "\n";
    } else if (const auto* f = fixedParameter(line, m.fixed)) {
      const std::string w = widenedBounds(line, f->value);
      y << w << (w == line ? "" : "  # widened to hold its base value") << "\n";
    } else if (const auto me = line.find("max_evaluations: "); o.budget > 0 && me != std::string::npos) {
      y << line.substr(0, me) << "max_evaluations: " << o.budget << "\n";
    } else {
      y << line << "\n";
    }
  }
  return y.str();
}

// The header: what the file is, how it is scaled, and what the robot's actuators allow.
std::string header(const Robot& robot, const std::string& yaml, const std::string& what, double reach,
                   const tune::TrotLimits& lim, bool envelope) {
  std::ostringstream h;
  h << "# " << what << " for " << std::filesystem::path(yaml).filename().string() << " ("
    << num(robot.model.totalMass()) << " kg, leg reach " << num(reach) << " m), written by `gaittune problem init`\n"
    << (envelope ? "# from the command envelope of the built-in robot (problems/envelope.yaml): the same parameters, "
                   "runs,\n"
                 : "# from the default 3.6 m/s problem of the built-in robot (problems/trot-3.6.yaml): the same "
                   "parameters, runs,\n")
    << "# disturbances, objective, constraints and search. scaling: robot -- every value, bound and disturbance below "
       "is\n"
    << "# written for the reference robot (the built-in 76 kg quadruped, 0.64 m legs) and scaled to this one by\n"
    << "# dimensional analysis: torques and gains per radian x (m l) / (76 kg 0.64 m) = x "
    << num(torqueScale(robot.model.totalMass(), reach)) << " here, pushes x m,\n"
    << "# lengths x l / 0.64 m, times x sqrt(l / 0.64 m); the speed is a Froude number v^2 / (g l) "
       "(problems/README.md).\n"
    << (envelope ? "# Start: the built-in robot's steering trot (problems/params/steer.yaml), scaled.\n"
                 : "# Start: the controller's defaults (the hand-set trot, problems/params/hand.yaml), scaled.\n")
    << "# The actuators (an estimate from the default gait's geometry, tune/trot_limits.hpp):\n";
  std::istringstream r(lim.report());
  for (std::string line; std::getline(r, line);) h << "#   " << line << "\n";
  return h.str();
}

// Fixed values for this robot: the yaw rate damped, not passive (Eq. 53), where a leg plane is offset from the ab/ad
// axis (the knee springs' passive yaw is then large); a slower retraction where the knees cannot follow the default.
std::vector<BaseValue> baseValuesFor(const Robot& robot, const tune::TrotLimits& lim) {
  bool inLine = true;
  for (const auto& L : robot.config.legs) inLine = inLine && L.chain.inLine;
  std::vector<BaseValue> b;
  if (!inLine) {
    b.push_back({"stance.yaw_passive", 0, "the legs are offset from the ab/ad axes"});
    b.push_back({"stance.k_yaw_rate", 60, ""});
  }
  if (lim.kneeRetractRate > lim.kneeVelocityLimit) {
    // The time in the reference robot's seconds.
    const double T = std::sqrt(robotScale(robot).length);
    b.push_back({"swing.retract_time", std::min(0.3, lim.retractTimeNeeded / T),
                 "the knees' velocity limit: a slower retraction"});
  }
  return b;
}

// The start of the tune: the controller's defaults with the base values, in the reference robot's units.
ControllerParams startParams(const std::vector<BaseValue>& values) {
  ControllerParams p;
  for (const BaseValue& v : values) p.set(v.name, v.value);
  return p;
}

// The built-in robot's steering trot as base values: every parameter in which it differs from the defaults.
std::vector<BaseValue> steeringTrot() {
  const ControllerParams steer = ControllerParams::fromYamlString(kSteerParams, "problems/params/steer.yaml"), d;
  std::vector<BaseValue> b;
  for (const ControllerParams::Spec& sp : ControllerParams::specs())
    if (steer.value(sp) != d.value(sp)) b.push_back({sp.name, steer.value(sp), ""});
  return b;
}

// The built-in robot's envelope scaled by Froude number (v by sqrt(l / l_ref), omega by its inverse), the forward
// speeds above what the hips' velocity limits allow dropped (said in `dropped`): the problem's envelope: line.
std::string scaledEnvelope(double reach, double fastest, std::string& dropped) {
  const YAML::Node e = YAML::Load(kEnvelopeTemplate)["envelope"];
  const double v = std::sqrt(reach / kReferenceReach);
  auto axis = [](const std::vector<double>& a) {
    std::string t;
    for (double x : a) t += (t.empty() ? "" : ", ") + num(x);
    return "[" + t + "]";
  };
  std::vector<double> vx, vy, wz, above;
  for (const auto& x : e["vx_m_s"])
    (x.as<double>() * v <= fastest || vx.empty() ? vx : above).push_back(x.as<double>() * v);
  for (const auto& x : e["vy_m_s"]) vy.push_back(x.as<double>() * v);
  for (const auto& x : e["wz_rad_s"]) wz.push_back(x.as<double>() / v);
  if (!above.empty())
    dropped = "forward speeds " + axis(above) + " m/s left out: above what the hips' velocity limits allow (about " +
              num(fastest) + " m/s)";
  const std::string straight = e["straight_budget"] ? ", straight_budget: " + e["straight_budget"].Scalar() : "";
  return "envelope: {vx_m_s: " + axis(vx) + ", vy_m_s: " + axis(vy) + ", wz_rad_s: " + axis(wz) + straight +
         "}  # the built-in robot's, scaled by Froude number";
}

int run(const Options& o) {
  if (o.envelope == !o.speed.empty())
    throw InputError("", "--speed", "a forward speed (m/s) or max, or --envelope instead (one of the two)");
  const bool top = o.speed == "max";
  double speed = NAN;
  if (!top && !o.envelope) {
    const std::optional<double> v = tune::parseNumber(o.speed, 0.0, 10.0);
    if (!v) throw InputError("", "--speed", "a forward speed in [0, 10] m/s, or max (got '" + o.speed + "')");
    speed = *v;
  }
  if (o.controller != "osc-closed" && o.controller != "osc-open" && o.controller != "hip-torque")
    throw InputError("", "--controller", "osc-closed, osc-open or hip-torque (got '" + o.controller + "')");
  if (o.envelope && o.controller != "osc-closed")
    throw InputError("", "--controller", "osc-closed with --envelope (its steering laws and yaw task are osc-closed's)");
  if (o.budget != 0 && (o.budget < 10 || o.budget > 100000))
    throw InputError("", "--budget", "10 to 100000 evaluations");
  requireYamlFile(o.robot, "--robot", "a robot YAML (gaittune robot init writes one)");
  const std::string out = o.out.empty() ? "problem.yaml" : o.out;
  if (out != "-") requireOutputFile(out, "-o");
  const Robot robot = io::loadRobotYaml(o.robot);
  if (robot.config.legs.size() != 4) throw InputError(o.robot, "feet", "a quadruped (" + robot.config.legsError + ")");
  if (out != "-" && io::pathExists(out) && !o.force)
    throw InputError(out, "-o", "a new file (this one exists; pass --force to replace it)");
  const double reach = robotScale(robot).reach;
  const tune::TrotLimits lim = tune::trotLimits(robot);
  Made m;
  // The top speed: what the actuators allow, at most the paper's 3.6 m/s on the built-in robot (Froude 2.06).
  const double paper = std::sqrt(3.6 * 3.6 / (9.81 * 0.64) * 9.81 * reach);
  tune::SpeedLadder ladder;
  std::vector<BaseValue> base = baseValuesFor(robot, lim);
  std::string yawNote;
  if (top) {
    const StanceMode mode = TrotController::modeFromName(o.controller);
    const double topSpeed = std::min(lim.fastest, paper);
    ladder = tune::speedLadder(robot, startParams(base), mode, topSpeed);
    // The stance yaw damping holds the heading of offset legs, but it takes lateral forces from a pair's two feet;
    // where the start falls with it at every speed, the yaw is left passive (the heading drifts, the tune can trot).
    std::vector<BaseValue> passive;
    for (const BaseValue& v : base)
      if (v.name != "stance.k_yaw_rate" && v.name != "stance.yaw_passive") passive.push_back(v);
    if (!ladder.startTrots && passive.size() < base.size()) {
      const tune::SpeedLadder p = tune::speedLadder(robot, startParams(passive), mode, topSpeed);
      if (p.startTrots) {
        ladder = p;
        base = passive;
        yawNote =
            "the stance yaw damping of offset legs made the start fall at every speed probed: yaw left passive "
            "(the heading may drift)";
      }
    }
    m.speeds = ladder.speeds;
  }
  std::string dropped;
  if (o.envelope) {
    m.envelope = scaledEnvelope(reach, lim.fastest, dropped);
    std::vector<BaseValue> steer = steeringTrot();
    for (const BaseValue& v : base) {  // the robot's own values over the steering trot's
      std::erase_if(steer, [&](const BaseValue& s) { return s.name == v.name; });
      steer.push_back(v);
    }
    base = steer;
  }
  m.froude = top || o.envelope ? 0 : speed * speed / (9.81 * reach);
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(fs::path(out == "-" ? "problem.yaml" : out)).parent_path();
  m.rel = fs::absolute(o.robot).lexically_normal().lexically_relative(dir.lexically_normal()).generic_string();
  m.name = o.name;
  if (m.name.empty()) {
    m.name = fs::path(o.robot).stem().string() + (o.envelope ? std::string("-envelope")
                                                  : top      ? std::string("-trot-max")
                                                             : "-trot-" + num(speed));
    for (char& c : m.name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  }
  const std::string what = o.envelope ? std::string("The command envelope (v_x, v_y, omega_z)")
                           : top ? "The fastest trot (stages of rising speed, up to " + num(m.speeds.back()) + " m/s)"
                                 : "Trot at " + num(speed) + " m/s (Froude number " + num(m.froude) + ")";
  m.header = header(robot, o.robot, what, reach, lim, o.envelope);
  if (top) m.header += "# Stages: " + ladder.report() + " (tune/speed_ladder.hpp).\n";
  if (!dropped.empty()) m.header += "# Envelope: " + dropped + ".\n";
  if (!yawNote.empty()) m.header += "# Yaw: " + yawNote + ".\n";
  m.fixed = base;
  const std::string text = fromTemplate(o.envelope                     ? kEnvelopeTemplate
                                        : o.controller == "hip-torque" ? kTrotHipTemplate
                                                                       : kTrotTemplate,
                                        o, m);
  {
    std::istringstream lines(lim.report());
    for (std::string line; std::getline(lines, line);) std::cerr << "problem init: " << line << "\n";
    if (top) std::cerr << "problem init: " << ladder.report() << "\n";
    if (!dropped.empty()) std::cerr << "problem init: " << dropped << "\n";
    if (!yawNote.empty()) std::cerr << "problem init: " << yawNote << "\n";
  }
  if (!top && !o.envelope && speed > lim.fastest)
    std::cerr << "problem init: WARNING: " << num(speed) << " m/s is above what the hips' velocity limits allow (about "
              << num(lim.fastest) << " m/s): the tune will likely end infeasible; --speed max finds the fastest\n";
  // What reading it will say (clamped bounds, a robot outside the range), said now, before anything is written.
  const std::string at = out == "-" ? (fs::current_path() / "problem.yaml").string() : out;
  for (const std::string& n : tune::parseProblem(text, at).notes) std::cerr << "problem init: note: " << n << "\n";
  if (out == "-") {
    std::cout << text;
  } else {
    io::writeFileAtomic(out, text);
    std::cerr << "problem init: wrote " << out << " (" << what << "; tune it with: gaittune tune " << out << ")\n";
  }
  return 0;
}

const Registrar reg(
    "problem", "Write a tuning problem for a robot (problem init --robot R --speed V|max, or --envelope)",
    [](CLI::App& app) {
      app.require_subcommand(1);
      auto o = std::make_shared<Options>();
      CLI::App* init = app.add_subcommand("init", "A trot tuning problem scaled to the robot");
      init->add_option("--robot", o->robot, "robot YAML (gaittune robot init writes one)")->required();
      init->add_option("--speed", o->speed,
                       "target forward speed (m/s), or max: stages of rising speed up to what the actuators allow");
      init->add_flag("--envelope", o->envelope,
                     "instead of --speed: the built-in robot's command envelope (problems/envelope.yaml) scaled by "
                     "Froude number");
      init->add_option("-o,--output", o->out, "problem file to write (default problem.yaml; - for stdout)");
      init->add_option("--controller", o->controller, "osc-closed, osc-open or hip-torque")->capture_default_str();
      init->add_option("--name", o->name, "problem name (outputs/<name>; default from the robot and speed)");
      init->add_option("--budget", o->budget, "evaluations (default the default problem's)");
      init->add_flag("--force", o->force, "replace an existing output file");
      return [o]() { return run(*o); };
    });

}  // namespace

}  // namespace gaittune::cli
