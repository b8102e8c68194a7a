#include "gaittune/control/controller_params.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/strict_yaml.hpp"

namespace gaittune {

namespace {
using P = ControllerParams;
// name, field, lo, hi, unit, meaning. Bounds are the physically sensible range for quadrupeds of 10-100 kg and
// 0.3-0.8 m legs (a problem's own bounds are its tuner's box).
const std::array kSpecs = {
    P::Spec{"gait.accel", &P::accel, 0.05, 20, "m/s^2", "ramp of the commanded forward and lateral speeds"},
    P::Spec{"gait.yaw_accel", &P::yawAccel, 0.05, 50, "1/s^2", "ramp of the commanded yaw rate"},
    P::Spec{"gait.k_heading", &P::kHeading, 0, 20, "1/s", "heading mode: yaw-rate command per heading error"},
    P::Spec{"gait.yaw_rate_max", &P::yawRateMax, 0.01, 10, "1/s", "heading mode: largest yaw-rate command"},
    P::Spec{"gait.height_tof", &P::heightTof, 0.1, 1.5, "m", "desired top-of-flight base height"},
    P::Spec{"gait.stance_time", &P::stanceTime, 0.08, 0.6, "s", "nominal expected stance time"},
    P::Spec{"phase.debounce", &P::debounce, 0, 0.03, "s", "contact flag debounce"},
    P::Spec{"phase.firm_slip_speed", &P::firmSlipSpeed, 0.001, 1, "m/s", "slip speed of a firm foothold"},
    P::Spec{"phase.firm_time", &P::firmTime, 0, 0.05, "s", "how long the feet must hold"},
    P::Spec{"phase.firm_max_time", &P::firmMaxTime, 0, 0.2, "s", "torso control engages after this at latest"},
    P::Spec{"phase.min_stance", &P::minStance, 0, 0.2, "s", "no compression/liftoff detection before"},
    P::Spec{"step.neutral_gain", &P::neutralGain, 0, 2, "1", "neutral point gain on v T_st / 2"},
    P::Spec{"step.k_vx", &P::kVx, 0, 0.5, "m/(m/s)", "fore-aft placement per speed error"},
    P::Spec{"step.ki_vx", &P::kiVx, 0, 0.5, "m/(m/s)", "integral on the step's mean speed error, per step"},
    P::Spec{"step.i_vx_max", &P::iVxMax, 0, 1.2, "m", "clamp of the integral term"},
    P::Spec{"step.lateral_neutral_gain", &P::lateralNeutralGain, 0, 3, "1",
            "nominal lateral placement per commanded lateral hip speed * T_st / 2"},
    P::Spec{"step.k_centripetal", &P::kCentripetal, 0, 5, "1",
            "feet toward a turn's centre: this * h_tof * v_x * omega_z / g"},
    P::Spec{"step.k_vy", &P::kVy, 0, 0.5, "m/(m/s)", "lateral placement per lateral speed"},
    P::Spec{"step.k_yaw", &P::kYaw, 0, 0.3, "m/(rad/s)", "fore/hind lateral scissoring per yaw rate"},
    P::Spec{"step.leg_length_td", &P::legLengthTd, 0.1, 1.2, "m", "leg length at touchdown"},
    P::Spec{"step.td_length_split", &P::tdLengthSplit, -0.05, 0.05, "m", "touchdown leg length, hind minus fore"},
    P::Spec{"step.max_td_angle", &P::maxTdAngle, 0.1, 0.9, "rad", "clamp of touchdown leg angles"},
    P::Spec{"step.thrust_energy", &P::thrustEnergy, 0, 500, "J", "nominal knee thrust per stance pair"},
    P::Spec{"step.k_height", &P::kHeight, 0, 20000, "J/m", "thrust per TOF height error"},
    P::Spec{"step.thrust_max", &P::thrustMax, 0, 1000, "J", "largest thrust energy"},
    P::Spec{"step.thrust_rate", &P::thrustRate, 0, 300, "J/step", "largest step-to-step thrust change"},
    P::Spec{"step.td_preload", &P::tdPreload, 0, 0.6, "rad", "knee spring preload from touchdown"},
    P::Spec{"step.pitch_nominal", &P::pitchNominal, -0.2, 0.2, "rad", "pitch setpoint chosen at TOF"},
    P::Spec{"swing.retract", &P::retract, 0, 0.5, "m", "leg shortening in swing"},
    P::Spec{"swing.retract_time", &P::retractTime, 0.005, 0.3, "s", "time to retract"},
    P::Spec{"swing.extend_time", &P::extendTime, 0.005, 0.2, "s", "time to extend for touchdown"},
    P::Spec{"swing.extend_lead", &P::extendLead, 0, 0.3, "s", "without flight: extension T_st + this after touchdown"},
    P::Spec{"swing.swing_fraction", &P::swingFraction, 0.2, 2, "1", "leg angle reaches target after this * T_st"},
    P::Spec{"swing.retraction", &P::retraction, 0, 1.5, "1", "backward foot speed at touchdown per forward speed"},
    P::Spec{"swing.retraction_time", &P::retractionTime, 0.005, 0.2, "s", "retraction before expected touchdown"},
    P::Spec{"swing.kp_hip", &P::kpHip, 0, 5000, "N*m/rad", "swing hip PD"},
    P::Spec{"swing.kd_hip", &P::kdHip, 0, 100, "N*m*s/rad", "swing hip PD"},
    P::Spec{"swing.kp_abad", &P::kpAbad, 0, 5000, "N*m/rad", "swing ab/ad PD"},
    P::Spec{"swing.kd_abad", &P::kdAbad, 0, 100, "N*m*s/rad", "swing ab/ad PD"},
    P::Spec{"swing.kp_knee", &P::kpKnee, 0, 2000, "N*m/rad", "swing knee torque PD on top of the spring"},
    P::Spec{"swing.kd_knee", &P::kdKnee, 0, 50, "N*m*s/rad", "swing knee torque PD on top of the spring"},
    P::Spec{"stance.w_wx", &P::wWx, 0.01, 100, "1", "task weight roll (Eq. 54)"},
    P::Spec{"stance.w_wy", &P::wWy, 0.01, 100, "1", "task weight pitch"},
    P::Spec{"stance.w_wz", &P::wWz, 0.01, 100, "1", "task weight yaw"},
    P::Spec{"stance.w_vx", &P::wVx, 0.01, 100, "1", "task weight forward"},
    P::Spec{"stance.w_vy", &P::wVy, 0.01, 100, "1", "task weight lateral"},
    P::Spec{"stance.w_vz", &P::wVz, 0.01, 100, "1", "task weight vertical"},
    P::Spec{"stance.k_roll", &P::kRoll, 0, 1e4, "1/s^2", "Eq. 51 k_gamma"},
    P::Spec{"stance.kd_roll", &P::kdRoll, 0, 300, "1/s", "Eq. 51 k_gammadot"},
    P::Spec{"stance.k_pitch", &P::kPitch, 0, 1e4, "1/s^2", "Eq. 52 k_beta"},
    P::Spec{"stance.kd_pitch", &P::kdPitch, 0, 300, "1/s", "Eq. 52 k_betadot"},
    P::Spec{"stance.k_yaw_rate", &P::kYawRate, 0, 100, "1/s", "yaw-rate damping added to passive yaw"},
    P::Spec{"stance.yaw_passive", nullptr, 0, 1, "on/off", "keep the passive yaw acceleration (Eq. 53)",
            &P::yawPassive},
    P::Spec{"stance.sigma_cut", &P::sigmaCut, 0, 0.5, "1", "relative singular value cut-off (Eq. 55)"},
    P::Spec{"stance.ground_mass", &P::groundMass, 0, 1e12, "kg", "big ground mass, 0 = Eq. 58"},
    P::Spec{"stance.pitch_centre", &P::pitchCentre, 0, 1, "1", "pitch spline centring"},
    P::Spec{"stance.spline_min", &P::splineMin, 0.005, 0.5, "s", "shortest roll/pitch spline"},
    P::Spec{"stance.td_damping", &P::tdDamping, 0, 100, "N*m*s/rad", "stance damping before the foothold"},
    P::Spec{"hip.k_roll", &P::hipKRoll, 0, 1e4, "N*m/rad", "Eq. 56 K_gamma"},
    P::Spec{"hip.kd_roll", &P::hipKdRoll, 0, 1000, "N*m*s/rad", "Eq. 56 K_gammadot"},
    P::Spec{"hip.k_pitch", &P::hipKPitch, 0, 1e4, "N*m/rad", "Eq. 57 K_beta"},
    P::Spec{"hip.kd_pitch", &P::hipKdPitch, 0, 1000, "N*m*s/rad", "Eq. 57 K_betadot"},
    P::Spec{"hip.k_yaw", &P::hipKYaw, 0, 1000, "N*m/(rad/s)", "fore/hind ab/ad yaw damping"},
};

std::string fmt(double v) { return io::shortest(v); }
}  // namespace

std::span<const ControllerParams::Spec> ControllerParams::specs() { return kSpecs; }

std::vector<std::string> ControllerParams::names() {
  std::vector<std::string> n;
  for (const auto& s : kSpecs) n.emplace_back(s.name);
  return n;
}

const ControllerParams::Spec& ControllerParams::spec(const std::string& name) {
  for (const auto& s : kSpecs)
    if (name == s.name) return s;
  throw InputError("", name, "a controller parameter name (see problems/params/README.md)");
}

double ControllerParams::value(const Spec& s) const {
  if (s.isFlag()) return this->*(s.flag) ? 1 : 0;
  return this->*(s.field);
}

std::string ControllerParams::yamlValue(const Spec& s) const {
  if (s.isFlag()) return this->*(s.flag) ? "true" : "false";
  return io::yamlNumber(this->*(s.field));
}

double ControllerParams::get(const std::string& name) const { return value(spec(name)); }

void ControllerParams::set(const std::string& name, double value) {
  const Spec& s = spec(name);
  if (s.isFlag()) {
    if (value != 0 && value != 1) throw InputError("", name, "0 or 1 (an on/off switch; got " + fmt(value) + ")");
    this->*(s.flag) = value == 1;
    return;
  }
  if (!(value >= s.lo && value <= s.hi))
    throw InputError("", name,
                     "a value in [" + fmt(s.lo) + ", " + fmt(s.hi) + "] " + s.unit + " (got " + fmt(value) + ")");
  this->*(s.field) = value;
}

void ControllerParams::taskWeights(double w[6]) const {
  w[0] = wWx, w[1] = wWy, w[2] = wWz, w[3] = wVx, w[4] = wVy, w[5] = wVz;
}

namespace {
bool isBest(const YAML::Node& root) { return root.IsMap() && root["schema"] && root["stages"]; }

// The `params:` of a best.yaml's stage, as parameter-file text: one stage, the one nearest to speed, or stage
// `index` (>= 0).
std::string bestStageParams(const YAML::Node& root, const std::string& file, double speed, int index = -1) {
  const YAML::Node stages = root["stages"];
  if (!stages.IsSequence() || stages.size() == 0)
    throw InputError(file, "stages", "a non-empty list (a best.yaml written by gaittune tune)");
  size_t pick = 0;
  if (index >= 0) {
    if (static_cast<size_t>(index) >= stages.size())
      throw InputError(file, "stages", "a stage " + std::to_string(index));
    pick = static_cast<size_t>(index);
  } else if (stages.size() > 1) {
    std::string speeds;
    for (const auto& s : stages) speeds += (speeds.empty() ? "" : ", ") + s["speed_m_s"].as<std::string>("?");
    if (!std::isfinite(speed))
      throw InputError(file, "stages",
                       "one stage, or a speed to choose among this gain schedule's " + speeds + " m/s (--speed)");
    double best = INFINITY;
    for (size_t i = 0; i < stages.size(); ++i) {
      double v = NAN;
      try {
        v = stages[i]["speed_m_s"].as<double>();
      } catch (const YAML::Exception&) {
      }
      if (std::abs(v - speed) < best) best = std::abs(v - speed), pick = i;
    }
  }
  const YAML::Node params = stages[pick]["params"];
  const std::string field = "stages[" + std::to_string(pick) + "].params";
  if (!params || !params.IsMap())
    throw InputError(file, field, "the stage's parameter groups (a best.yaml written by gaittune tune)");
  YAML::Emitter em;
  em << params;
  return em.c_str();
}

// Which of a schedule's speeds a file is read at: its one speed, or the one nearest to speed (--speed).
size_t pickSpeed(const YAML::Node& speeds, const std::string& file, const std::string& field, double speed) {
  if (!speeds || !speeds.IsSequence() || speeds.size() <= 1) return 0;
  std::string list;
  for (const auto& v : speeds) list += (list.empty() ? "" : ", ") + v.as<std::string>("?");
  if (!std::isfinite(speed))
    throw InputError(file, field,
                     "one speed, or a speed to choose among this gain schedule's " + list + " m/s (--speed)");
  size_t pick = 0;
  double best = INFINITY;
  for (size_t i = 0; i < speeds.size(); ++i) {
    double v = NAN;
    try {
      v = speeds[i].as<double>();
    } catch (const YAML::Exception&) {
    }
    if (std::abs(v - speed) < best) best = std::abs(v - speed), pick = i;
  }
  return pick;
}

// A value of an export: a scalar (one speed) or the schedule's list, read at index k.
YAML::Node exportValue(const YAML::Node& v, size_t k, const std::string& file, const std::string& field) {
  if (v && v.IsScalar()) return v;
  if (v && v.IsSequence() && k < v.size() && v[k].IsScalar()) return v[k];
  throw InputError(file, field, "a value, or one per speed of the schedule");
}

using Groups = std::map<std::string, std::map<std::string, YAML::Node>>;

std::string emitGroups(const Groups& groups) {
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& [g, kv] : groups)
    for (const auto& [k, v] : kv) out[g][k] = v;
  YAML::Emitter em;
  em << out;
  return em.c_str();
}

// gaittune export's ROS 2 parameter file: one node, ros__parameters: the groups and gaittune: its provenance.
bool isRosExport(const YAML::Node& root) {
  return root.IsMap() && root.size() == 1 && root.begin()->second.IsMap() && root.begin()->second["ros__parameters"];
}

std::string rosExportParams(const YAML::Node& root, const std::string& file, double speed) {
  const YAML::Node rp = root.begin()->second["ros__parameters"];
  const std::string at = root.begin()->first.as<std::string>() + ".ros__parameters";
  if (!rp.IsMap()) throw InputError(file, at, "a map of parameter groups (a file written by gaittune export)");
  const size_t k = pickSpeed(rp["gaittune"]["speeds_m_s"], file, at + ".gaittune.speeds_m_s", speed);
  Groups groups;
  for (const auto& g : rp) {
    const std::string group = g.first.as<std::string>();
    if (group == "gaittune") continue;
    if (!g.second.IsMap()) throw InputError(file, at + "." + group, "a map of key: value");
    for (const auto& kv : g.second) {
      const std::string key = kv.first.as<std::string>();
      groups[group][key] = exportValue(kv.second, k, file, at + "." + group + "." + key);
    }
  }
  return emitGroups(groups);
}

// gaittune export's JSON: parts: {gains: {name: {param: group.key, values: one per speed}}}.
bool isJsonExport(const YAML::Node& root) { return root.IsMap() && root["schema_version"] && root["parts"]; }

std::string jsonExportParams(const YAML::Node& root, const std::string& file, double speed) {
  const size_t k = pickSpeed(root["speeds_m_s"], file, "speeds_m_s", speed);
  if (!root["parts"].IsMap()) throw InputError(file, "parts", "a map of parts (a file written by gaittune export)");
  Groups groups;
  for (const auto& part : root["parts"]) {
    const std::string at = "parts." + part.first.as<std::string>() + ".gains";
    const YAML::Node gains = part.second["gains"];
    if (!gains || !gains.IsMap()) throw InputError(file, at, "a map of gains (a file written by gaittune export)");
    for (const auto& gain : gains) {
      const std::string f = at + "." + gain.first.as<std::string>();
      const YAML::Node param = gain.second["param"];
      if (!param || !param.IsScalar() || param.Scalar().find('.') == std::string::npos)
        throw InputError(file, f + ".param", "a parameter name group.key");
      const std::string name = param.Scalar();
      YAML::Node v = exportValue(gain.second["values"], k, file, f + ".values");
      // JSON holds an on/off parameter as a number (unit "on/off"): 1 or 0.
      const YAML::Node unit = gain.second["unit"];
      if (unit && unit.IsScalar() && unit.Scalar() == "on/off") {
        const std::string t = v.Scalar();
        if (t == "1" || t == "1.0") v = YAML::Node("true");
        if (t == "0" || t == "0.0") v = YAML::Node("false");
      }
      groups[name.substr(0, name.find('.'))][name.substr(name.find('.') + 1)] = v;
    }
  }
  return emitGroups(groups);
}
}  // namespace

std::string ControllerParams::controllerOf(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    YAML::Node c;
    if (isBest(root) || isJsonExport(root)) c = root["controller"];
    if (isRosExport(root)) c = root.begin()->second["ros__parameters"]["gaittune"]["controller"];
    return c && c.IsScalar() ? c.Scalar() : "";
  } catch (const YAML::Exception&) {
    return "";
  }
}

namespace {

// The speeds of the stages, in the file's order; one or none for a file of one speed.
std::vector<double> speedsOf(const YAML::Node& root, const std::string& file) {
  YAML::Node list;
  std::string field;
  if (isBest(root) && root["stages"].IsSequence()) {
    std::vector<double> v;
    for (size_t i = 0; i < root["stages"].size(); ++i) {
      const YAML::Node s = root["stages"][i]["speed_m_s"];
      const std::string f = "stages[" + std::to_string(i) + "].speed_m_s";
      try {
        v.push_back(s.as<double>());
      } catch (const YAML::Exception&) {
        if (root["stages"].size() > 1) throw InputError(file, f, "the stage's speed (m/s)");
      }
      if (!v.empty() && !std::isfinite(v.back())) {
        if (root["stages"].size() > 1) throw InputError(file, f, "a finite speed (m/s)");
        v.pop_back();
      }
    }
    return v;
  }
  if (isRosExport(root)) list = root.begin()->second["ros__parameters"]["gaittune"]["speeds_m_s"];
  if (isJsonExport(root)) list = root["speeds_m_s"];
  std::vector<double> v;
  if (!list || !list.IsSequence()) return v;
  for (size_t i = 0; i < list.size(); ++i) {
    double x = NAN;
    try {
      x = list[i].as<double>();
    } catch (const YAML::Exception&) {
    }
    if (!std::isfinite(x)) throw InputError(file, "speeds_m_s[" + std::to_string(i) + "]", "a finite speed (m/s)");
    v.push_back(x);
  }
  return v;
}

// The commands of a tune result's stages where a stage names a lateral speed or a yaw rate; else none.
std::vector<CommandPoint> commandsOf(const YAML::Node& root, const std::string& file) {
  std::vector<CommandPoint> v;
  if (!isBest(root) || !root["stages"].IsSequence() || root["stages"].size() < 2) return v;
  bool steered = false;
  const YAML::Node stages = root["stages"];
  for (size_t i = 0; i < stages.size(); ++i) {
    CommandPoint c;
    const struct {
      const char* key;
      double* value;
      bool required;
    } fields[] = {{"speed_m_s", &c.vx, true}, {"lateral_m_s", &c.vy, false}, {"yaw_rate_rad_s", &c.wz, false}};
    for (const auto& f : fields) {
      const YAML::Node n = stages[i][f.key];
      const std::string name = "stages[" + std::to_string(i) + "]." + f.key;
      if (!n) {
        if (f.required) throw InputError(file, name, "the stage's command (m/s)");
        continue;
      }
      steered |= !f.required;
      double x = NAN;
      try {
        x = n.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!std::isfinite(x)) throw InputError(file, name, std::string("a finite number (") + f.key + ")");
      *f.value = x;
    }
    v.push_back(c);
  }
  if (!steered) v.clear();
  return v;
}

}  // namespace

ControllerParams::ScheduleFile ControllerParams::scheduleOf(const std::string& text, const std::string& file) {
  const YAML::Node root = io::loadYaml(text, file);
  ScheduleFile f;
  f.commands = commandsOf(root, file);
  if (f.commands.empty()) f.speeds = speedsOf(root, file);
  if (isBest(root) && root["stages"].IsSequence())
    for (size_t i = 0; i < root["stages"].size(); ++i)
      f.stages.push_back(fromYamlString(bestStageParams(root, file, NAN, static_cast<int>(i)), file));
  return f;
}

ControllerParams ControllerParams::fromYamlString(const std::string& text, const std::string& file, double speed) {
  // The strict reader (UTF-8, keys once, text keys, small aliases), as for every other input file.
  YAML::Node root = io::loadYaml(text, file);
  ControllerParams p;
  if (!root || root.IsNull()) return p;
  // A tune result fed back (simulate --params best.yaml, base_params: best.yaml): its stage's full parameter set.
  if (isBest(root)) return fromYamlString(bestStageParams(root, file, speed), file);
  // gaittune export's files fed back (the ROS 2 parameter file, the JSON), at one speed of a schedule.
  if (isRosExport(root)) return fromYamlString(rosExportParams(root, file, speed), file);
  if (isJsonExport(root)) return fromYamlString(jsonExportParams(root, file, speed), file);
  if (!root.IsMap())
    throw InputError(file, "", "a map of parameter groups (gait:, phase:, step:, swing:, stance:, hip:)");
  for (const auto& g : root) {
    const std::string group = g.first.as<std::string>();
    bool known = false;
    for (const auto& s : kSpecs) known |= std::string(s.name).rfind(group + ".", 0) == 0;
    if (!known) throw InputError(file, group, "a parameter group: gait, phase, step, swing, stance or hip");
    if (!g.second.IsMap()) throw InputError(file, group, "a map of key: value");
    for (const auto& kv : g.second) {
      const std::string name = group + "." + kv.first.as<std::string>();
      const Spec* s = nullptr;
      for (const auto& x : kSpecs)
        if (name == x.name) s = &x;
      if (!s)
        throw InputError(file, name, "a known parameter of group '" + group + "' (see problems/params/README.md)");
      if (s->isFlag()) {
        const std::string text = kv.second.IsScalar() ? kv.second.Scalar() : "";
        if (text != "true" && text != "false") throw InputError(file, name, "true or false (an on/off switch)");
        p.*(s->flag) = text == "true";
        continue;
      }
      double v = 0;
      try {
        if (!kv.second.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
        v = kv.second.as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(file, name, std::string("a number in ") + s->unit);
      }
      if (!std::isfinite(v) || v < s->lo || v > s->hi)
        throw InputError(file, name,
                         "a value in [" + fmt(s->lo) + ", " + fmt(s->hi) + "] " + s->unit + " (got " + fmt(v) + ")");
      p.*(s->field) = v;
    }
  }
  return p;
}

ControllerParams ControllerParams::load(const std::string& path, double speed) {
  std::ifstream f(path);
  if (!f) throw InputError(path, "", "a readable controller parameter file");
  std::stringstream ss;
  ss << f.rdbuf();
  return fromYamlString(ss.str(), path, speed);
}

std::string ControllerParams::toYaml() const {
  std::string out, group;
  for (const auto& s : kSpecs) {
    const std::string n = s.name;
    const std::string g = n.substr(0, n.find('.'));
    if (g != group) {
      out += g + ":\n";
      group = g;
    }
    out += "  " + n.substr(n.find('.') + 1) + ": " + yamlValue(s) + "  # " + s.unit + ", " + s.what + "\n";
  }
  return out;
}

double ControllerParams::unitScale(const std::string& unit, double massRatio, double lengthRatio) {
  // Dimensional analysis with g fixed: lengths ~ l, times ~ sqrt(l / g), masses ~ m.
  const double L = lengthRatio, T = std::sqrt(lengthRatio), M = massRatio;
  if (unit == "m") return L;
  if (unit == "s") return T;
  if (unit == "m/s") return L / T;
  if (unit == "m/s^2") return 1;
  if (unit == "m/(m/s)") return T;
  if (unit == "m/(rad/s)") return L * T;
  if (unit == "1/s") return 1 / T;
  if (unit == "1/s^2") return 1 / (T * T);
  if (unit == "J" || unit == "J/step" || unit == "N*m/rad") return M * L;
  if (unit == "J/m") return M;
  if (unit == "N*m*s/rad" || unit == "N*m/(rad/s)") return M * L * T;
  if (unit == "kg") return M;
  return 1;  // "1", "rad"
}

double ControllerParams::scaleOf(const std::string& name, double massRatio, double lengthRatio, double heightRatio) {
  const Spec& s = spec(name);
  // The touchdown length and the flight height follow the robot's own leg and stand height.
  if (name == "gait.height_tof") return heightRatio;
  return unitScale(s.unit, massRatio, lengthRatio);
}

ControllerParams ControllerParams::scaledTo(double massRatio, double lengthRatio, double heightRatio) const {
  ControllerParams out = *this;
  for (const Spec& s : specs()) {
    if (s.isFlag()) continue;
    const double v = (this->*s.field) * scaleOf(s.name, massRatio, lengthRatio, heightRatio);
    out.*s.field = std::clamp(v, s.lo, s.hi);
  }
  return out;
}

}  // namespace gaittune
