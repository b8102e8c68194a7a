#include "gaittune/tune/problem.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/io/strict_yaml.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/sim/robot_init.hpp"

namespace gaittune::tune {

namespace {

std::string fmt(double v) { return io::shortest(v); }
std::string brief(double v) { return io::significant(v, 3); }  // notes for people

// Strict reading of one YAML file: every accessor names the field in its error.
struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& expected) const {
    throw InputError(file, field, expected);
  }
  void keys(const YAML::Node& n, const std::string& field, const std::set<std::string>& allowed) const {
    if (!n.IsMap()) fail(field.empty() ? "(top level)" : field, "a map");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(field.empty() ? k : field + "." + k, "a known key (one of " + list + ")");
      }
    }
  }
  double number(const YAML::Node& n, const std::string& field, double lo, double hi, const std::string& unit) const {
    double v = 0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "a number in [" + fmt(lo) + ", " + fmt(hi) + "] " + unit);
    }
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(field, "a number in [" + fmt(lo) + ", " + fmt(hi) + "] " + unit + " (got " + fmt(v) + ")");
    return v;
  }
  double number(const YAML::Node& parent, const char* key, const std::string& prefix, double lo, double hi,
                const std::string& unit, double fallback) const {
    const YAML::Node n = parent[key];
    if (!n) return fallback;
    return number(n, prefix + key, lo, hi, unit);
  }
  long long integer(const YAML::Node& n, const std::string& field, long long lo, long long hi) const {
    long long v = 0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      fail(field, "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    if (v < lo || v > hi)
      fail(field, "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
                      std::to_string(v) + ")");
    return v;
  }
  std::string string(const YAML::Node& n, const std::string& field, const std::string& expected) const {
    if (!n || !n.IsScalar()) fail(field, expected);
    return n.as<std::string>();
  }
  bool boolean(const YAML::Node& n, const std::string& field) const {
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field, "true or false");
    }
  }
  const YAML::Node& sequence(const YAML::Node& n, const std::string& field, const std::string& expected) const {
    if (!n.IsSequence()) fail(field, expected);
    return n;
  }
};

std::string resolve(const std::string& dir, const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_relative()) path = std::filesystem::path(dir) / path;
  return path.lexically_normal().string();
}

// A path field of the problem file that names no file. A problem copied elsewhere without its model is the
// usual cause, so the message gives the path as written, where it led and what it is relative to.
void requireRelativeFile(const Reader& r, const std::string& field, const std::string& written,
                         const std::string& resolved, const std::string& dir, const std::string& expected) {
  if (io::isFile(resolved)) return;
  const std::string what = io::whyNotAFile(resolved);
  if (std::filesystem::path(written).is_absolute()) r.fail(field, expected + " (" + resolved + ": " + what + ")");
  r.fail(field, expected + ": '" + written + "' is relative to the problem file's folder " + dir + ", which makes it " +
                    resolved + ": " + what + " (copy it there, or write the path from " + dir + " or an absolute one)");
}

const std::set<std::string> kTopKeys = {
    "name",       "model",           "robot_config", "controller",  "base_params",        "robot",       "scaling",
    "parameters", "scenarios",       "speeds",       "aggregation", "objective",          "constraints", "optimizer",
    "simulation", "control_rate_hz", "description",  "base_values", "stop_at_infeasible", "envelope"};

struct TermRow {
  const char* key;
  double ObjectiveWeights::*field;
};
const TermRow kTerms[] = {
    {"survival", &ObjectiveWeights::survival},
    {"speed_error", &ObjectiveWeights::speedError},
    {"speed_rms", &ObjectiveWeights::speedRms},
    {"lateral_drift", &ObjectiveWeights::lateralDrift},
    {"yaw", &ObjectiveWeights::yaw},
    {"roll_pitch", &ObjectiveWeights::rollPitch},
    {"tof_height", &ObjectiveWeights::tofHeight},
    {"cost_of_transport", &ObjectiveWeights::costOfTransport},
    {"friction_cone", &ObjectiveWeights::frictionCone},
    {"friction_slip", &ObjectiveWeights::frictionSlip},
    {"torque_saturation", &ObjectiveWeights::torqueSaturation},
    {"velocity_limit", &ObjectiveWeights::velocityLimit},
    {"limit_cycle", &ObjectiveWeights::limitCycle},
};

// p.scale: the robot's leg reach (m) for a speed given as a Froude number (froude: v^2 / (g l)), and with
// scaling: robot the robot's figures the disturbances are scaled by (pushes by m g and the Froude time, the start's
// drop and speed by l and sqrt(g l); the terrain's heights and cells by l, in the Evaluator).
Scenario readScenario(const Reader& r, const YAML::Node& n, const std::string& f, int index, bool schedule,
                      const Problem& problem) {
  const double reach = problem.scale.reach;
  r.keys(n, f,
         {"name", "speed_m_s", "froude", "lateral_speed_m_s", "yaw_rate_rad_s", "commands", "duration_s", "warmup_s",
          "initial", "perturb_seeds", "perturbation", "pushes", "mass_scale", "friction_scale", "terrain"});
  Scenario s;
  s.name = n["name"] ? r.string(n["name"], f + ".name", "a scenario name") : "scenario" + std::to_string(index);
  if (schedule) {
    if (n["speed_m_s"] || n["froude"])
      r.fail(f + ".speed_m_s", "no speed: the top-level speeds (a gain schedule) set it");
    if (n["commands"]) r.fail(f + ".commands", "no course in a gain schedule (its stages set the speed)");
    if (!problem.envelope.empty())
      for (const char* k : {"lateral_speed_m_s", "yaw_rate_rad_s"})
        if (n[k]) r.fail(f + "." + k, "no steering command: the envelope's stages set it");
  } else if (n["froude"]) {
    if (n["speed_m_s"]) r.fail(f + ".froude", "either froude or speed_m_s, not both");
    const double fr = r.number(n["froude"], f + ".froude", 0, 10, "1 (v^2 / (g l), l the leg reach)");
    s.speed = std::sqrt(fr * 9.81 * reach);
  } else if (n["commands"]) {
    if (n["speed_m_s"]) r.fail(f + ".speed_m_s", "no speed with commands: (the course gives the speeds)");
    if (n["lateral_speed_m_s"] || n["yaw_rate_rad_s"])
      r.fail(f + ".commands", "either commands: (a course) or lateral_speed_m_s / yaw_rate_rad_s, not both");
    const std::string written = r.string(n["commands"], f + ".commands", "a course file (problems/courses/*.yaml)");
    s.commandsFile = resolve(problem.dir, written);
    requireRelativeFile(r, f + ".commands", written, s.commandsFile, problem.dir, "a course file");
    s.course = CommandSchedule::load(s.commandsFile);
    s.speed = s.course.forwardSpeed();
  } else {
    if (!n["speed_m_s"]) r.fail(f + ".speed_m_s", "the commanded forward speed (m/s), in [-2, 6]");
    s.speed = r.number(n["speed_m_s"], f + ".speed_m_s", -2, 6, "m/s");
  }
  s.lateralSpeed = r.number(n, "lateral_speed_m_s", f + ".", -2, 2, "m/s (lateral, heading frame)", 0);
  s.yawRate = r.number(n, "yaw_rate_rad_s", f + ".", -3, 3, "rad/s", 0);
  if (!n["duration_s"]) r.fail(f + ".duration_s", "the simulated duration (s), in (0, 600]");
  s.duration = r.number(n["duration_s"], f + ".duration_s", 1e-3, 600, "s");
  s.warmup = r.number(n, "warmup_s", f + ".", 0, 600, "s", std::min(3.0, s.duration / 3));
  if (s.warmup >= s.duration) r.fail(f + ".warmup_s", "a warm-up shorter than duration_s (" + fmt(s.duration) + " s)");
  if (const YAML::Node in = n["initial"]) {
    r.keys(in, f + ".initial", {"drop_m", "forward_speed_m_s"});
    s.dropHeight = r.number(in, "drop_m", f + ".initial.", 0, 0.5, "m", 0);
    s.initialSpeed = r.number(in, "forward_speed_m_s", f + ".initial.", -2, 6, "m/s", 0);
    if (problem.scaled) s.dropHeight *= problem.scale.length, s.initialSpeed *= std::sqrt(problem.scale.length);
  }
  if (const YAML::Node seeds = n["perturb_seeds"]) {
    r.sequence(seeds, f + ".perturb_seeds", "a list of whole numbers >= 0 (0 = unperturbed start)");
    if (seeds.size() == 0 || seeds.size() > 64) r.fail(f + ".perturb_seeds", "1 to 64 seeds");
    s.seeds.clear();
    for (size_t i = 0; i < seeds.size(); ++i)
      s.seeds.push_back(static_cast<std::uint64_t>(
          r.integer(seeds[i], f + ".perturb_seeds[" + std::to_string(i) + "]", 0, 1LL << 62)));
  }
  if (const YAML::Node p = n["perturbation"]) {
    const std::string g = f + ".perturbation";
    r.keys(p, g, {"joint_angle_rad", "joint_rate_rad_s", "base_angular_rate_rad_s", "base_velocity_m_s"});
    s.perturbation.jointAngle = r.number(p, "joint_angle_rad", g + ".", 0, 0.3, "rad", s.perturbation.jointAngle);
    s.perturbation.jointRate = r.number(p, "joint_rate_rad_s", g + ".", 0, 5, "rad/s", s.perturbation.jointRate);
    s.perturbation.baseAngularRate =
        r.number(p, "base_angular_rate_rad_s", g + ".", 0, 2, "rad/s", s.perturbation.baseAngularRate);
    s.perturbation.baseVelocity = r.number(p, "base_velocity_m_s", g + ".", 0, 2, "m/s", s.perturbation.baseVelocity);
  }
  if (const YAML::Node pushes = n["pushes"]) {
    r.sequence(pushes, f + ".pushes", "a list of {time_s, duration_s, force_n: [fx, fy, fz]}");
    for (size_t i = 0; i < pushes.size(); ++i) {
      const std::string g = f + ".pushes[" + std::to_string(i) + "]";
      const YAML::Node p = pushes[i];
      r.keys(p, g, {"time_s", "duration_s", "force_n"});
      sim::Push push;
      if (!p["time_s"] || !p["duration_s"] || !p["force_n"]) r.fail(g, "time_s, duration_s and force_n");
      push.time = r.number(p["time_s"], g + ".time_s", 0, s.duration, "s (within the scenario)");
      push.duration = r.number(p["duration_s"], g + ".duration_s", 1e-3, 5, "s");
      const YAML::Node fn = p["force_n"];
      if (!fn.IsSequence() || fn.size() != 3) r.fail(g + ".force_n", "[fx, fy, fz] in N (world frame)");
      for (int k = 0; k < 3; ++k)
        push.force_W[k] = r.number(fn[k], g + ".force_n[" + std::to_string(k) + "]", -5000, 5000, "N");
      if (problem.scaled) push.force_W *= problem.scale.mass, push.duration *= std::sqrt(problem.scale.length);
      s.pushes.push_back(push);
    }
  }
  s.massScale = r.number(n, "mass_scale", f + ".", 0.5, 2, "(1 = nominal)", 1);
  s.frictionScale = r.number(n, "friction_scale", f + ".", 0.1, 2, "(1 = nominal)", 1);
  if (n["terrain"]) {
    s.terrain = r.string(n["terrain"], f + ".terrain", "a terrain: flat, slope:RAD, steps:H[:CELL[:SEED]], noise:...");
    try {
      sim::Terrain::parse(s.terrain);
    } catch (const InputError& e) {
      r.fail(f + ".terrain",
             std::string("flat, slope:RAD, steps:H[:CELL[:SEED]] or noise:H[:CELL[:SEED]] (") + e.what() + ")");
    }
  }
  return s;
}

OptimizerSpec readOptimizer(const Reader& r, const YAML::Node& n) {
  const std::string f = "optimizer";
  r.keys(n, f,
         {"algorithm", "budget_split", "max_evaluations", "max_time_s", "xtol_rel", "ftol_rel", "ftol_abs",
          "initial_step", "restarts", "population", "seed", "race", "starts", "start_spread"});
  OptimizerSpec o;
  std::string list;
  for (const auto& a : algorithmNames()) list += (list.empty() ? "" : ", ") + a;
  if (const YAML::Node a = n["algorithm"]) {
    o.algorithms.clear();
    if (a.IsSequence()) {
      if (a.size() == 0 || a.size() > 4) r.fail(f + ".algorithm", "1 to 4 algorithms (a chain: global then local)");
      for (size_t i = 0; i < a.size(); ++i)
        o.algorithms.push_back(r.string(a[i], f + ".algorithm[" + std::to_string(i) + "]", "an algorithm: " + list));
    } else {
      o.algorithms.push_back(r.string(a, f + ".algorithm", "an algorithm (or a list: a chain): " + list));
    }
    for (size_t i = 0; i < o.algorithms.size(); ++i) {
      bool ok = false;
      for (const auto& x : algorithmNames()) ok |= x == o.algorithms[i];
      if (!ok)
        r.fail(f + ".algorithm" + (a.IsSequence() ? "[" + std::to_string(i) + "]" : std::string()),
               "one of " + list + " (got '" + o.algorithms[i] + "')");
    }
  }
  if (const YAML::Node b = n["budget_split"]) {
    r.sequence(b, f + ".budget_split", "a list of fractions, one per algorithm, summing to 1");
    if (b.size() != o.algorithms.size())
      r.fail(f + ".budget_split", "one fraction per algorithm (" + std::to_string(o.algorithms.size()) + ")");
    double sum = 0;
    for (size_t i = 0; i < b.size(); ++i) {
      o.budgetSplit.push_back(r.number(b[i], f + ".budget_split[" + std::to_string(i) + "]", 1e-3, 1, ""));
      sum += o.budgetSplit.back();
    }
    if (std::abs(sum - 1) > 1e-6) r.fail(f + ".budget_split", "fractions summing to 1 (got " + fmt(sum) + ")");
  } else {
    o.budgetSplit.assign(o.algorithms.size(), 1.0 / o.algorithms.size());
  }
  if (n["max_evaluations"])
    o.maxEvaluations = static_cast<int>(r.integer(n["max_evaluations"], f + ".max_evaluations", 1, 1000000));
  o.maxTime = r.number(n, "max_time_s", f + ".", 0, 1e7, "s (0 = no limit)", 0);
  o.xtolRel = r.number(n, "xtol_rel", f + ".", 0, 1, "", o.xtolRel);
  o.ftolRel = r.number(n, "ftol_rel", f + ".", 0, 1, "", o.ftolRel);
  o.ftolAbs = r.number(n, "ftol_abs", f + ".", 0, 1e6, "", o.ftolAbs);
  o.initialStep =
      r.number(n, "initial_step", f + ".", 1e-4, 0.5, "(unit box; at most half the box, BOBYQA)", o.initialStep);
  if (n["restarts"]) o.restarts = static_cast<int>(r.integer(n["restarts"], f + ".restarts", 0, 100));
  if (n["population"]) o.population = static_cast<int>(r.integer(n["population"], f + ".population", 0, 100000));
  if (n["seed"]) o.seed = static_cast<std::uint64_t>(r.integer(n["seed"], f + ".seed", 0, 1LL << 62));
  if (n["race"]) o.race = r.boolean(n["race"], f + ".race");
  if (n["starts"]) o.starts = static_cast<int>(r.integer(n["starts"], f + ".starts", 1, 1000));
  o.startSpread =
      r.number(n, "start_spread", f + ".", 1e-3, 1, "(unit box: the half-width around the start)", o.startSpread);
  if (o.starts > o.maxEvaluations)
    r.fail(f + ".starts", "at most max_evaluations (" + std::to_string(o.maxEvaluations) +
                              ") starts: each search needs a call (got " + std::to_string(o.starts) + ")");
  return o;
}

void readSimulation(const Reader& r, const YAML::Node& n, Problem& p) {
  const std::string f = "simulation";
  r.keys(n, f,
         {"dt_s", "solver_iterations", "contact_stiffness_n_m", "contact_damping_n_s_m", "friction_static",
          "friction_kinetic"});
  sim::SimOptions& s = p.simOptions;
  s.dt = r.number(n, "dt_s", f + ".", 1e-5, 1e-2, "s", s.dt);
  if (n["solver_iterations"])
    s.solverIterations = static_cast<int>(r.integer(n["solver_iterations"], f + ".solver_iterations", 1, 1000));
  s.contactStiffness = r.number(n, "contact_stiffness_n_m", f + ".", 0, 1e9, "N/m (0 = rigid)", s.contactStiffness);
  s.contactDamping = r.number(n, "contact_damping_n_s_m", f + ".", 0, 1e7, "N*s/m", s.contactDamping);
  s.frictionStatic = r.number(n, "friction_static", f + ".", 0.01, 3, "", s.frictionStatic);
  s.frictionKinetic = r.number(n, "friction_kinetic", f + ".", 0.01, 3, "", s.frictionKinetic);
}

}  // namespace

const std::vector<std::string>& algorithmNames() {
  static const std::vector<std::string> n = {"GN_CRS2_LM",    "GN_ISRES",         "GN_ESCH",   "GN_DIRECT_L",
                                             "GN_DIRECT",     "GN_DIRECT_L_RAND", "LN_BOBYQA", "LN_SBPLX",
                                             "LN_NELDERMEAD", "LN_COBYLA",        "LN_PRAXIS", "ES_ONE_PLUS_ONE"};
  return n;
}

std::string textHash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

Problem loadProblem(const std::string& path) { return parseProblem(io::readFile(path), path); }

namespace {

// The robot: a robot YAML naming its URDF, or a URDF and the robot YAML beside it (or robot_config); loaded once.
void readRobot(const Reader& r, const YAML::Node& root, Problem& p) {
  if (root["robot"]) {
    // The robot YAML names its URDF.
    if (root["model"] || root["robot_config"])
      r.fail("robot", "either robot (a robot YAML naming its URDF) or model [+ robot_config], not both");
    const std::string written = r.string(root["robot"], "robot", "the robot YAML (path relative to the problem file)");
    p.robotConfig = resolve(p.dir, written);
    requireRelativeFile(r, "robot", written, p.robotConfig, p.dir, "an existing robot YAML");
    io::checkYamlText(io::readFile(p.robotConfig), p.robotConfig);
    p.model = io::urdfOfRobotYaml(p.robotConfig);
  } else {
    const std::string written = r.string(
        root["model"], "model", "the robot's URDF, or robot: a robot YAML (paths relative to the problem file)");
    p.model = resolve(p.dir, written);
    requireRelativeFile(r, "model", written, p.model, p.dir, "an existing URDF file");
    if (root["robot_config"]) {
      const std::string rc = r.string(root["robot_config"], "robot_config", "the robot's YAML");
      p.robotConfig = resolve(p.dir, rc);
      requireRelativeFile(r, "robot_config", rc, p.robotConfig, p.dir, "an existing robot YAML");
    } else {
      p.robotConfig = io::robotConfigPathFor(p.model);
      if (!io::isFile(p.robotConfig))
        r.fail("robot_config", "a robot YAML: none given, and none beside the model (no file " + p.robotConfig +
                                   "; gaittune robot init " + p.model + " writes one)");
    }
    io::checkYamlText(io::readFile(p.robotConfig), p.robotConfig);
  }
  p.robot = std::make_shared<const Robot>(io::loadRobot(p.model, p.robotConfig));
  p.robot = std::make_shared<const Robot>(io::loadRobot(p.model, p.robotConfig));
}

// scaling: robot -- values and bounds written for the reference robot (the built-in quadruped), scaled to this one.
void readScaling(const Reader& r, const YAML::Node& root, Problem& p) {
  if (!root["scaling"]) return;
  const std::string sc = r.string(root["scaling"], "scaling", "none or robot");
  if (sc == "robot")
    p.scaled = true;
  else if (sc != "none")
    r.fail("scaling", "none or robot (got '" + sc + "')");
}

// base_params, then base_values (parameters fixed at a value, not tuned) on top.
void readBase(const Reader& r, const YAML::Node& root, Problem& p) {
  if (root["base_params"]) {
    const std::string written = r.string(root["base_params"], "base_params", "a controller parameter file");
    p.baseParamsFile = resolve(p.dir, written);
    requireRelativeFile(r, "base_params", written, p.baseParamsFile, p.dir, "an existing controller parameter file");
    io::checkYamlText(io::readFile(p.baseParamsFile), p.baseParamsFile);
    p.base = ControllerParams::load(p.baseParamsFile);
  }
  if (const YAML::Node bv = root["base_values"]) {
    if (!bv.IsMap()) r.fail("base_values", "a mapping parameter name -> value (problems/params/README.md)");
    for (const auto& kv : bv) {
      const std::string key = r.string(kv.first, "base_values", "a parameter name");
      bool known = false;
      for (const auto& sp : ControllerParams::specs()) known |= key == sp.name;
      if (!known) r.fail("base_values." + key, "a controller parameter name group.key (problems/params/README.md)");
      const auto& sp = ControllerParams::spec(key);
      if (sp.isFlag()) {
        const std::string text = kv.second.IsScalar() ? kv.second.Scalar() : "";
        if (text != "true" && text != "false") r.fail("base_values." + key, "true or false (an on/off switch)");
        p.base.set(key, text == "true" ? 1 : 0);
      } else {
        p.base.set(key, r.number(kv.second, "base_values." + key, sp.lo, sp.hi, sp.unit));
      }
    }
  }
  if (p.scaled) p.base = p.base.scaledTo(p.scale.mass, p.scale.length, p.scale.height);
}

// One tuned parameter: its name, box (the parameter's own bounds, scaled with the robot) and start.
TunedParam readParameter(const Reader& r, const YAML::Node& n, const std::string& f, const Problem& p,
                         std::vector<std::string>& notes) {
  r.keys(n, f, {"name", "initial", "bounds", "scale"});
  TunedParam t;
  t.name = r.string(n["name"], f + ".name", "a controller parameter name group.key (problems/params/README.md)");
  const ControllerParams::Spec* spec = nullptr;
  for (const auto& s : ControllerParams::specs())
    if (t.name == s.name) spec = &s;
  if (!spec)
    r.fail(f + ".name", "a controller parameter name group.key (got '" + t.name + "'; see problems/params/README.md)");
  if (spec->isFlag())
    r.fail(f + ".name", "a parameter with a range (" + t.name + " is an on/off switch: set it in base_values)");
  t.lo = spec->lo, t.hi = spec->hi;
  if (const YAML::Node b = n["bounds"]) {
    if (!b.IsSequence() || b.size() != 2) r.fail(f + ".bounds", "[lo, hi] in " + std::string(spec->unit));
    t.lo =
        r.number(b[0], f + ".bounds[0]", spec->lo, spec->hi, std::string(spec->unit) + " (the parameter's own bounds)");
    t.hi =
        r.number(b[1], f + ".bounds[1]", spec->lo, spec->hi, std::string(spec->unit) + " (the parameter's own bounds)");
    if (!(t.lo < t.hi)) r.fail(f + ".bounds", "lo < hi (got [" + fmt(t.lo) + ", " + fmt(t.hi) + "])");
  }
  const double k = p.scaled ? ControllerParams::scaleOf(t.name, p.scale.mass, p.scale.length, p.scale.height) : 1.0;
  if (p.scaled) {
    const double lo = t.lo * k, hi = t.hi * k;
    t.lo = std::clamp(lo, spec->lo, spec->hi);
    t.hi = std::clamp(hi, spec->lo, spec->hi);
    if (!(t.lo < t.hi)) r.fail(f + ".bounds", "bounds that stay apart when scaled to the robot");
    if (t.lo != lo || t.hi != hi)
      notes.push_back(f + " (" + t.name + "): the bounds scaled to this robot, [" + brief(lo) + ", " + brief(hi) +
                      "] " + spec->unit + ", were clamped to the parameter's own [" + brief(spec->lo) + ", " +
                      brief(spec->hi) + "]");
  }
  if (n["scale"]) {
    const std::string s = r.string(n["scale"], f + ".scale", "linear or log");
    if (s == "linear")
      t.scale = Scale::Linear;
    else if (s == "log")
      t.scale = Scale::Log;
    else
      r.fail(f + ".scale", "linear or log (got '" + s + "')");
  }
  if (t.scale == Scale::Log && !(t.lo > 0))
    r.fail(f + ".bounds", "a lower bound > 0 for scale: log (got " + fmt(t.lo) + ")");
  const double baseValue = p.base.get(t.name);
  if (n["initial"]) {
    t.initial = k * r.number(n["initial"], f + ".initial", t.lo / k, t.hi / k,
                             std::string(spec->unit) + " (within bounds" + (p.scaled ? ", before scaling)" : ")"));
  } else {
    if (baseValue < t.lo || baseValue > t.hi)
      r.fail(f + ".initial", "an initial value: the base parameter value " + fmt(baseValue) +
                                 " is outside the bounds [" + fmt(t.lo) + ", " + fmt(t.hi) + "]");
    t.initial = baseValue;
  }
  return t;
}

void readParameters(const Reader& r, const YAML::Node& root, Problem& p) {
  if (!root["parameters"] || !root["parameters"].IsSequence() || root["parameters"].size() == 0)
    r.fail("parameters", "a non-empty list of {name, initial, bounds: [lo, hi], scale: linear|log}");
  std::set<std::string> seen;
  for (size_t i = 0; i < root["parameters"].size(); ++i) {
    const std::string f = "parameters[" + std::to_string(i) + "]";
    p.params.push_back(readParameter(r, root["parameters"][i], f, p, p.notes));
    if (!seen.insert(p.params.back().name).second)
      r.fail(f + ".name", "each parameter once (" + p.params.back().name + " repeats)");
  }
}

// The envelope's three axes (v_x, v_y, omega_z), each a rising list; v_y and omega_z default to {0}.
std::array<std::vector<double>, 3> readGridAxes(const Reader& r, const YAML::Node& e) {
  struct AxisSpec {
    const char* key;
    double lo, hi;
    const char* unit;
  };
  const AxisSpec specs[3] = {
      {"vx_m_s", -2, 6, "m/s"}, {"vy_m_s", -2, 2, "m/s (lateral)"}, {"wz_rad_s", -3, 3, "rad/s (yaw rate)"}};
  std::array<std::vector<double>, 3> axes;
  for (int k = 0; k < 3; ++k) {
    const std::string f = std::string("envelope.") + specs[k].key;
    const YAML::Node a = e[specs[k].key];
    if (!a) {
      if (k == 0) r.fail(f, "the grid's forward speeds (m/s), a rising list");
      axes[k] = {0.0};
      continue;
    }
    r.sequence(a, f, "a rising list of values");
    if (a.size() == 0) r.fail(f, "at least one value");
    for (size_t i = 0; i < a.size(); ++i) {
      axes[k].push_back(r.number(a[i], f + "[" + std::to_string(i) + "]", specs[k].lo, specs[k].hi, specs[k].unit));
      if (i > 0 && !(axes[k][i] > axes[k][i - 1])) r.fail(f + "[" + std::to_string(i) + "]", "rising values");
    }
  }
  const size_t n = axes[0].size() * axes[1].size() * axes[2].size();
  if (n > 64) r.fail("envelope", "at most 64 grid points (got " + std::to_string(n) + ")");
  return axes;
}

// The envelope's stages in tuning order: the straight points (v_y and omega_z nearest zero) of rising v_x, each
// warm-started from the one below, then each v_x's other points, nearest the straight one first (each axis's
// distance over its largest), each from that straight point and its own (v_y, omega_z) at the speed below.
void envelopeStages(const std::array<std::vector<double>, 3>& axes, Problem& p) {
  auto nearestZero = [](const std::vector<double>& a) {
    size_t k = 0;
    for (size_t i = 1; i < a.size(); ++i)
      if (std::abs(a[i]) < std::abs(a[k])) k = i;
    return a[k];
  };
  const double vy0 = nearestZero(axes[1]), wz0 = nearestZero(axes[2]);
  auto span = [](const std::vector<double>& a, double c) {
    double m = 0;
    for (double v : a) m = std::max(m, std::abs(v - c));
    return m > 0 ? m : 1.0;
  };
  const double sy = span(axes[1], vy0), sw = span(axes[2], wz0);
  std::vector<int> straight;
  p.straightStages = static_cast<int>(axes[0].size());
  for (double vx : axes[0]) {
    straight.push_back(static_cast<int>(p.envelope.size()));
    p.warmFrom.push_back(straight.size() > 1 ? std::vector<int>{straight[straight.size() - 2]} : std::vector<int>{});
    p.envelope.push_back({vx, vy0, wz0});
  }
  auto stageAt = [&](double vx, double vy, double wz) {
    for (size_t k = 0; k < p.envelope.size(); ++k)
      if (p.envelope[k] == CommandPoint{vx, vy, wz}) return static_cast<int>(k);
    return -1;
  };
  for (size_t i = 0; i < axes[0].size(); ++i) {
    std::vector<CommandPoint> rest;
    for (double vy : axes[1])
      for (double wz : axes[2])
        if (vy != vy0 || wz != wz0) rest.push_back({axes[0][i], vy, wz});
    auto d = [&](const CommandPoint& c) { return std::abs(c.vy - vy0) / sy + std::abs(c.wz - wz0) / sw; };
    std::stable_sort(rest.begin(), rest.end(), [&](const auto& a, const auto& b) { return d(a) < d(b); });
    for (const CommandPoint& c : rest) {
      std::vector<int> from{straight[i]};
      if (i > 0) from.push_back(stageAt(axes[0][i - 1], c.vy, c.wz));
      p.envelope.push_back(c);
      p.warmFrom.push_back(from);
    }
  }
}

// envelope: a gain schedule over the command grid.
void readEnvelope(const Reader& r, const YAML::Node& root, Problem& p) {
  const YAML::Node e = root["envelope"];
  if (!e) return;
  if (root["speeds"]) r.fail("envelope", "either speeds (a schedule of forward speeds) or envelope, not both");
  r.keys(e, "envelope", {"vx_m_s", "vy_m_s", "wz_rad_s", "straight_budget"});
  if (const YAML::Node b = e["straight_budget"])
    p.straightBudget = static_cast<int>(r.integer(b, "envelope.straight_budget", 1, 20));
  envelopeStages(readGridAxes(r, e), p);
}

// speeds: a gain schedule, one tuning stage per speed.
void readSpeeds(const Reader& r, const YAML::Node& root, Problem& p) {
  if (const YAML::Node s = root["speeds"]) {
    r.sequence(s, "speeds", "a list of target speeds (m/s), one tuning stage each");
    if (s.size() == 0 || s.size() > 32) r.fail("speeds", "1 to 32 speeds");
    for (size_t i = 0; i < s.size(); ++i) {
      p.speeds.push_back(r.number(s[i], "speeds[" + std::to_string(i) + "]", -2, 6, "m/s"));
      if (i > 0 && p.speeds[i] == p.speeds[i - 1]) r.fail("speeds[" + std::to_string(i) + "]", "distinct speeds");
    }
  }
  if (const YAML::Node s = root["stop_at_infeasible"]) {
    if (!root["speeds"])
      r.fail("stop_at_infeasible", "speeds: (it ends a gain schedule at its first infeasible stage)");
    p.stopAtInfeasible = r.boolean(s, "stop_at_infeasible");
  }
}

void readScenarios(const Reader& r, const YAML::Node& root, Problem& p) {
  if (!root["scenarios"] || !root["scenarios"].IsSequence() || root["scenarios"].size() == 0)
    r.fail("scenarios", "a non-empty list of scenarios (speed_m_s, duration_s, ...)");
  for (const auto& sc : root["scenarios"])
    if (sc.IsMap() && sc["froude"]) p.scale = robotScale(*p.robot);
  std::set<std::string> names;
  for (size_t i = 0; i < root["scenarios"].size(); ++i) {
    p.scenarios.push_back(readScenario(r, root["scenarios"][i], "scenarios[" + std::to_string(i) + "]",
                                       static_cast<int>(i), p.schedule(), p));
    if (!names.insert(p.scenarios.back().name).second)
      r.fail("scenarios[" + std::to_string(i) + "].name", "distinct scenario names");
  }
}

// aggregation, objective, constraints and the optimizer.
void readScoring(const Reader& r, const YAML::Node& root, Problem& p) {
  // aggregation
  if (root["aggregation"]) {
    const std::string a = r.string(root["aggregation"], "aggregation", "mean or worst");
    if (a == "mean")
      p.aggregation = Aggregation::Mean;
    else if (a == "worst")
      p.aggregation = Aggregation::Worst;
    else
      r.fail("aggregation", "mean or worst (got '" + a + "')");
  }
  // objective: the listed terms only (the others 0)
  if (const YAML::Node o = root["objective"]) {
    std::set<std::string> allowed;
    for (const auto& t : kTerms) allowed.insert(t.key);
    r.keys(o, "objective", allowed);
    p.weights = ObjectiveWeights{};
    for (const auto& t : kTerms) p.weights.*(t.field) = 0;
    for (const auto& t : kTerms)
      if (o[t.key])
        p.weights.*(t.field) = r.number(o[t.key], std::string("objective.") + t.key, 0, 1e6, "(a weight >= 0)");
  }
  // constraints
  if (const YAML::Node c = root["constraints"]) {
    r.keys(c, "constraints", {"must_not_fall", "penalty", "max_multiplier"});
    if (c["must_not_fall"]) p.constraints.mustNotFall = r.boolean(c["must_not_fall"], "constraints.must_not_fall");
    p.constraints.penalty =
        r.number(c, "penalty", "constraints.", 0, 1e9, "(added to an infeasible objective)", p.constraints.penalty);
    p.constraints.maxMultiplier =
        r.number(c, "max_multiplier", "constraints.", 0, 10,
                 "(0: off; else the largest Floquet multiplier magnitude allowed)", p.constraints.maxMultiplier);
  }
  if (root["optimizer"]) p.optimizer = readOptimizer(r, root["optimizer"]);
  const bool bobyqa = std::find(p.optimizer.algorithms.begin(), p.optimizer.algorithms.end(), "LN_BOBYQA") !=
                      p.optimizer.algorithms.end();
  if (bobyqa && p.optimizer.initialStep > 0.5)
    r.fail("optimizer.initial_step", "at most 0.5 with LN_BOBYQA (each range must be twice the step)");
}

}  // namespace

CommandSchedule Scenario::commands(double forward) const {
  if (!commandsFile.empty()) return course;
  CommandStep c;
  c.vx = forward, c.vy = lateralSpeed, c.wz = yawRate;
  return CommandSchedule({c});
}

Problem parseProblem(const std::string& text, const std::string& path) {
  Problem p;
  p.file = std::filesystem::absolute(path).lexically_normal().string();
  p.dir = std::filesystem::path(p.file).parent_path().string();
  p.text = text;
  Reader r{path};
  // UTF-8, no key twice, no alias bomb, YAML syntax: InputError naming the line or the field.
  const YAML::Node root = io::loadYaml(text, path);
  if (!root || !root.IsMap()) r.fail("(top level)", "a map with name, model, controller, parameters, scenarios, ...");
  r.keys(root, "", kTopKeys);
  p.name = r.string(root["name"], "name", "a problem name (letters, digits, '.', '_', '-'), used as outputs/<name>");
  if (p.name.empty() ||
      p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") !=
          std::string::npos ||
      p.name[0] == '.')
    r.fail("name", "letters, digits, '.', '_' or '-' only, not starting with '.' (got '" + p.name + "')");
  readRobot(r, root, p);
  readScaling(r, root, p);
  if (p.scaled) {
    p.scale = robotScale(*p.robot);
    const double mass = p.robot->model.totalMass();
    if (mass < 10 || mass > 100 || p.scale.reach < 0.3 || p.scale.reach > 0.8)
      p.notes.push_back("the robot (" + brief(mass) + " kg, legs of " + brief(p.scale.reach) +
                        " m) is outside the 10-100 kg and 0.3-0.8 m legs the parameters' own bounds were made for: "
                        "scaled bounds may be clamped (said below) and the reference robot's gains may not carry over");
  }
  p.controller = r.string(root["controller"], "controller", "osc-closed, osc-open or hip-torque");
  if (p.controller != "osc-closed" && p.controller != "osc-open" && p.controller != "hip-torque")
    r.fail("controller",
           "osc-closed, osc-open or hip-torque (a controller with parameters; got '" + p.controller + "')");
  if (root["control_rate_hz"]) p.controlRate = r.number(root["control_rate_hz"], "control_rate_hz", 50, 20000, "Hz");
  if (root["simulation"]) readSimulation(r, root["simulation"], p);
  readBase(r, root, p);
  readParameters(r, root, p);
  readSpeeds(r, root, p);
  readEnvelope(r, root, p);
  readScenarios(r, root, p);
  readScoring(r, root, p);
  return p;
}

int Problem::stageBudget(int stage) const {
  return optimizer.maxEvaluations * (stage < straightStages ? straightBudget : 1);
}

double Problem::stageSpeed(int stage) const {
  if (!envelope.empty()) return envelope.at(stage).vx;
  return speeds.empty() ? NAN : speeds.at(stage);
}

std::vector<Scenario> Problem::stageScenarios(int stage) const {
  std::vector<Scenario> s = scenarios;
  if (!speeds.empty())
    for (auto& x : s) x.speed = speeds.at(stage);
  if (!envelope.empty())
    for (auto& x : s) {
      const CommandPoint& c = envelope.at(stage);
      x.speed = c.vx, x.lateralSpeed = c.vy, x.yawRate = c.wz;
    }
  return s;
}

ControllerParams Problem::paramsAt(const std::vector<double>& x) const {
  ControllerParams c = base;
  for (size_t i = 0; i < params.size(); ++i) c.set(params[i].name, x.at(i));
  return c;
}

std::vector<double> Problem::initialValues() const {
  std::vector<double> x;
  for (const auto& t : params) x.push_back(t.initial);
  return x;
}

}  // namespace gaittune::tune
