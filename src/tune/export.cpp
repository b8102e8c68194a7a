#include "gaittune/tune/export.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/io/number_format.hpp"

namespace gaittune::tune {

namespace {
using json = nlohmann::ordered_json;

// A double literal in C++ and YAML alike ("100.0": ROS 2 reads "100" as an integer), exact and shortest.
std::string num(double v) { return io::doubleLiteral(v); }

struct PartInfo {
  const char* part;
  const char* cppType;
  const char* what;
};
const PartInfo kParts[] = {
    {"stance_task", "StanceTask",
     "stance (osc-closed / osc-open): roll/pitch PD gains, Eqs. 51-52, and yaw-rate damping"},
    {"stance_weights", "StanceWeights", "stance (osc-*): task weights W of Eq. 54, [wx wy wz vx vy vz]"},
    {"stance_settings", "StanceSettings", "stance (osc-*): truncation, ground mass, splines, touchdown damping"},
    {"hip_torque", "HipTorque", "stance (hip-torque baseline): Eqs. 56-57 gains per stance leg"},
    {"step_gains", "StepGains", "step controller at top of flight: placement and thrust feedback gains"},
    {"step_nominal", "StepNominal", "step controller: nominal values, limits and gait timing"},
    {"swing_servo", "SwingServo", "swing legs: PD servo gains per joint"},
    {"swing_timing", "SwingTiming", "swing legs: retraction / extension timing"},
    {"phase", "Phase", "gait phase machine: contact debouncing and foothold detection"},
};

const char* partOf(const std::string& param, std::string& field) {
  const std::string g = param.substr(0, param.find('.')), k = param.substr(param.find('.') + 1);
  field = k;
  if (g == "stance") {
    if (k.rfind("w_", 0) == 0) return "stance_weights";
    if (k == "k_roll" || k == "kd_roll" || k == "k_pitch" || k == "kd_pitch" || k == "k_yaw_rate") return "stance_task";
    return "stance_settings";
  }
  if (g == "hip") return "hip_torque";
  if (g == "step") {
    if (k == "neutral_gain" || k == "k_vx" || k == "ki_vx" || k == "k_vy" || k == "k_yaw" || k == "k_height")
      return "step_gains";
    return "step_nominal";
  }
  if (g == "gait") return "step_nominal";
  if (g == "swing") {
    for (const char* j : {"hip", "abad", "knee"}) {
      if (k == std::string("kp_") + j) return field = std::string(j) + ".kp", "swing_servo";
      if (k == std::string("kd_") + j) return field = std::string(j) + ".kd", "swing_servo";
    }
    return "swing_timing";
  }
  return "phase";
}

const BestStage& stageAt(const BestFile& b, size_t s) { return b.stages.at(s); }
double valueOf(const BestStage& s, const std::string& param) { return s.params.get(param); }
bool tuned(const BestStage& s, const std::string& param) {
  for (const auto& n : s.names)
    if (n == param) return true;
  return false;
}
}  // namespace

const std::vector<ExportEntry>& exportEntries() {
  static const std::vector<ExportEntry> e = [] {
    std::vector<ExportEntry> all;
    for (const PartInfo& p : kParts)
      for (const auto& s : ControllerParams::specs()) {
        std::string field;
        if (std::string(partOf(s.name, field)) == p.part) all.push_back({p.part, field, s.name, s.unit});
      }
    return all;
  }();
  return e;
}

ExportFormat exportFormat(const std::string& n) {
  if (n == "yaml") return ExportFormat::Yaml;
  if (n == "json") return ExportFormat::Json;
  if (n == "csv") return ExportFormat::Csv;
  if (n == "cpp") return ExportFormat::Cpp;
  throw InputError("", "--format", "yaml, json, csv or cpp (got '" + n + "')");
}

std::vector<double> exportSpeeds(const BestFile& b) {
  std::vector<double> v;
  const Problem p = parseProblem(b.problemText, b.problemFile);
  for (const auto& s : b.stages) v.push_back(std::isnan(s.speed) ? p.scenarios.at(0).speed : s.speed);
  return v;
}

std::string rosNodeName(const std::string& problemName) {
  std::string n;
  for (char c : problemName) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0]))) n = "gaittune_" + n;
  return n;
}

namespace {

// Whether any stage of the schedule tuned the parameter.
bool tunedInAny(const BestFile& b, const std::string& param) {
  bool t = false;
  for (size_t k = 0; k < b.stages.size(); ++k) t |= tuned(stageAt(b, k), param);
  return t;
}

std::string quoted(const std::string& s) { return json(s).dump(); }

std::string exportJson(const BestFile& b, const std::vector<double>& speeds) {
  json j;
  j["schema_version"] = kExportSchemaVersion;
  j["provenance"] = {{"problem", b.problemName},
                     {"problem_file", b.problemFile},
                     {"problem_hash", b.problemHash},
                     {"project_version", b.projectVersion},
                     {"seed", b.seed},
                     {"algorithm", b.algorithm},
                     {"created_utc", b.created}};
  j["controller"] = b.controller;
  j["speeds_m_s"] = speeds;
  json feasible = json::array();
  for (const auto& s : b.stages) feasible.push_back(s.feasible);
  j["feasible"] = feasible;  // per speed: no run fell, and the cycle the problem asks for
  json parts = json::object();
  for (const PartInfo& p : kParts) {
    json part = json::object();
    part["description"] = p.what;
    json fields = json::object();
    for (const auto& e : exportEntries()) {
      if (e.part != p.part) continue;
      json vals = json::array();
      for (size_t s = 0; s < b.stages.size(); ++s) vals.push_back(valueOf(stageAt(b, s), e.param));
      fields[e.field] = {{"values", vals}, {"unit", e.unit}, {"param", e.param}, {"tuned", tunedInAny(b, e.param)}};
    }
    part["gains"] = fields;
    parts[p.part] = part;
  }
  j["parts"] = parts;
  return j.dump(2) + "\n";
}

// The node name ROS 2 accepts, else bad input naming --node.
std::string rosNode(const BestFile& b, const std::string& node) {
  const std::string nodeName = node.empty() ? rosNodeName(b.problemName) : node;
  bool valid = !nodeName.empty() && !std::isdigit(static_cast<unsigned char>(nodeName[0]));
  for (char c : nodeName) valid &= std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  if (!valid)
    throw InputError("", "--node",
                     "a ROS 2 node name: letters, digits and '_', not starting with a digit (got '" + nodeName + "')");
  return nodeName;
}

// One parameter's value in the ROS 2 file: a list per speed for a schedule; flags as true/false (rcl types a value
// by its text).
std::string rosValue(const BestFile& b, const ControllerParams::Spec& spec) {
  auto one = [&](size_t k) {
    const double v = valueOf(stageAt(b, k), spec.name);
    return spec.isFlag() ? std::string(v == 1 ? "true" : "false") : num(v);
  };
  const size_t ns = b.stages.size();
  if (ns == 1) return one(0);
  std::string value = "[";
  for (size_t k = 0; k < ns; ++k) value += (k ? ", " : "") + one(k);
  return value + "]";
}

// A ROS 2 parameter file: nested maps are dotted parameter names, so `step: k_vx:` is `step.k_vx`, the name the
// gaittune parameter files use. rcl's YAML reader types a value by its text: "100" is an integer and "0.0" a double,
// so every double carries a point and the on/off flags are written true/false.
std::string exportRosYaml(const BestFile& b, const std::vector<double>& speeds, const std::string& node) {
  const std::string nodeName = rosNode(b, node);
  const size_t ns = b.stages.size();
  std::ostringstream o;
  o << "# gaittune gains (export schema " << kExportSchemaVersion << "): a ROS 2 parameter file, e.g.\n";
  o << "#   ros2 run <package> <executable> --ros-args -r __node:=" << nodeName << " --params-file <this file>\n";
  o << "# Names as in gaittune's parameter files (problems/params/README.md); units in the comments; \"tuned\"\n";
  o << "# marks the values the tuner chose (the others are the problem's base parameters). "
    << (ns > 1 ? "A gain schedule: each value is a list, one entry per speed in gaittune.speeds_m_s."
               : "One speed: plain values.")
    << "\n";
  o << nodeName << ":\n  ros__parameters:\n";
  o << "    gaittune:\n";
  o << "      schema_version: " << kExportSchemaVersion << "\n";
  o << "      controller: " << quoted(b.controller) << "\n";
  o << "      problem: " << quoted(b.problemName) << "\n";
  o << "      problem_hash: " << quoted(b.problemHash) << "\n";
  o << "      project_version: " << quoted(b.projectVersion) << "\n";
  o << "      seed: " << b.seed << "\n";
  o << "      speeds_m_s: [";
  for (size_t k = 0; k < ns; ++k) o << (k ? ", " : "") << num(speeds[k]);
  o << "]\n";
  o << "      feasible: [";
  for (size_t k = 0; k < ns; ++k) o << (k ? ", " : "") << (b.stages[k].feasible ? "true" : "false");
  o << "]  # per speed: no run fell, and the cycle the problem asks for\n";
  std::string group;
  for (const auto& spec : ControllerParams::specs()) {
    const std::string name = spec.name;
    const std::string g = name.substr(0, name.find('.')), key = name.substr(name.find('.') + 1);
    if (g != group) o << "    " << g << ":\n", group = g;
    o << "      " << key << ": " << rosValue(b, spec) << "  # " << spec.unit;
    if (tunedInAny(b, name)) o << ", tuned";
    o << "\n";
  }
  return o.str();
}

bool onGrid(const BestFile& b) {
  for (const BestStage& s : b.stages)
    if (s.onGrid) return true;
  return false;
}

// One row per stage; an envelope's rows name their lateral speed and yaw rate too (the table over the grid).
std::string exportCsv(const BestFile& b, const std::vector<double>& speeds) {
  const bool grid = onGrid(b);
  std::ostringstream o;
  o << (grid ? "speed_m_s,lateral_m_s,yaw_rate_rad_s,feasible" : "speed_m_s,feasible");
  for (const auto& e : exportEntries()) o << "," << e.part << "." << e.field << " (" << e.unit << ")";
  o << "\n";
  for (size_t s = 0; s < b.stages.size(); ++s) {
    o << num(speeds[s]);
    if (grid) o << "," << num(b.stages[s].lateral) << "," << num(b.stages[s].yawRate);
    o << "," << (b.stages[s].feasible ? 1 : 0);
    for (const auto& e : exportEntries()) o << "," << num(valueOf(stageAt(b, s), e.param));
    o << "\n";
  }
  return o.str();
}

// The header's types: a struct per part, with a Joint {kp, kd} per joint where the part's fields are per joint.
void cppTypes(std::ostringstream& o) {
  const auto& entries = exportEntries();
  for (const PartInfo& p : kParts) {
    o << "// " << p.what << "\nstruct " << p.cppType << " {\n";
    bool joint = false;
    for (const auto& e : entries)
      if (e.part == p.part && e.field.find('.') != std::string::npos) joint = true;
    if (joint) {
      o << "  struct Joint {\n    double kp;  // N*m/rad\n    double kd;  // N*m*s/rad\n  };\n";
      std::string sub;
      for (const auto& e : entries)
        if (e.part == p.part) {
          const std::string s = e.field.substr(0, e.field.find('.'));
          if (s != sub) o << "  Joint " << s << ";\n", sub = s;
        }
    } else {
      for (const auto& e : entries)
        if (e.part == p.part) o << "  double " << e.field << ";  // " << e.unit << " (" << e.param << ")\n";
    }
    o << "};\n\n";
  }
  o << "struct Gains {\n  double speed_m_s;\n";
  for (const PartInfo& p : kParts) o << "  " << p.cppType << " " << p.part << ";\n";
  o << "};\n\n";
}

// Stage s's entry of kGains: its speed, then each part's values in braces (a joint's kp, kd in their own).
void cppGainsEntry(std::ostringstream& o, const BestStage& stage, double speed) {
  o << "    {" << num(speed);
  for (const PartInfo& p : kParts) {
    o << ",\n     {";
    bool first = true;
    std::string sub;
    for (const auto& e : exportEntries()) {
      if (e.part != p.part) continue;
      const auto dot = e.field.find('.');
      if (dot != std::string::npos) {
        const std::string sb = e.field.substr(0, dot);
        if (sb != sub) {
          o << (sub.empty() ? "{" : "}, {");
          sub = sb;
          first = true;
        }
      }
      o << (first ? "" : ", ") << num(valueOf(stage, e.param));
      first = false;
    }
    if (!sub.empty()) o << "}";
    o << "}";
  }
  o << "},\n";
}

std::string exportCpp(const BestFile& b, const std::vector<double>& speeds) {
  std::ostringstream o;
  o << "// Generated by `gaittune export --format cpp`: the tuned gain table of problem " << b.problemName
    << ".\n// Units per field in the comments; one entry of kGains per speed (a gain schedule has several).\n";
  o << "#pragma once\n\nnamespace gaittune_gains {\n\n";
  o << "inline constexpr int kSchemaVersion = " << kExportSchemaVersion << ";\n\n";
  o << "struct Provenance {\n  const char* problem;\n  const char* problemHash;\n  const char* projectVersion;\n"
       "  unsigned long long seed;\n  const char* controller;\n  const char* algorithm;\n  const char* "
       "createdUtc;\n};\n";
  o << "inline constexpr Provenance kProvenance{" << quoted(b.problemName) << ", " << quoted(b.problemHash) << ", "
    << quoted(b.projectVersion) << ", " << b.seed << "ULL, " << quoted(b.controller) << ", " << quoted(b.algorithm)
    << ", " << quoted(b.created) << "};\n\n";
  cppTypes(o);
  o << "inline constexpr int kGainCount = " << b.stages.size() << ";\n";
  o << "// Per speed: no run fell, and the cycle the problem asks for.\ninline constexpr bool kFeasible[kGainCount] = "
       "{";
  for (size_t s = 0; s < b.stages.size(); ++s) o << (s ? ", " : "") << (b.stages[s].feasible ? "true" : "false");
  o << "};\n";
  o << "inline constexpr Gains kGains[kGainCount] = {\n";
  for (size_t s = 0; s < b.stages.size(); ++s) cppGainsEntry(o, stageAt(b, s), speeds[s]);
  o << "};\n\n}  // namespace gaittune_gains\n";
  return o.str();
}

}  // namespace

std::string exportGains(const BestFile& b, ExportFormat format, const std::string& node) {
  const std::vector<double> speeds = exportSpeeds(b);
  // The other formats list their values per forward speed, which does not name a grid point.
  if (onGrid(b) && format != ExportFormat::Csv)
    throw InputError(b.problemFile, "envelope",
                     "--format csv for a gain schedule over the command grid (the yaml, json and cpp formats are "
                     "per forward speed; best.yaml itself is the schedule: simulate --params best.yaml)");
  switch (format) {
    case ExportFormat::Json:
      return exportJson(b, speeds);
    case ExportFormat::Yaml:
      return exportRosYaml(b, speeds, node);
    case ExportFormat::Csv:
      return exportCsv(b, speeds);
    case ExportFormat::Cpp:
      return exportCpp(b, speeds);
  }
  return "";
}

}  // namespace gaittune::tune
