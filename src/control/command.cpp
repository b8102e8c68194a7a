#include "gaittune/control/command.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <utility>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/strict_yaml.hpp"

namespace gaittune {

namespace {
// Largest values a command file may ask for: beyond any quadruped's reach, so a typo (a heading in degrees given
// as wz) is caught rather than run.
constexpr double kMaxSpeed = 20, kMaxLateral = 5, kMaxYawRate = 10, kMaxHeadingDeg = 36000, kMaxTime = 1e6;

double number(const YAML::Node& n, const std::string& file, const std::string& field, double lo, double hi,
              const std::string& unit) {
  double v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, field, "a number in " + unit);
  }
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InputError(
        file, field,
        "a value in [" + io::shortest(lo) + ", " + io::shortest(hi) + "] " + unit + " (got " + io::shortest(v) + ")");
  return v;
}

CommandStep readStep(const YAML::Node& n, const std::string& file, const std::string& at) {
  if (!n.IsMap()) throw InputError(file, at, "a map {t: s, vx: m/s, vy: m/s, wz: rad/s or heading_deg: deg}");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (k != "t" && k != "vx" && k != "vy" && k != "wz" && k != "heading_deg")
      throw InputError(file, at + "." + k, "one of t, vx, vy, wz, heading_deg");
  }
  if (!n["t"]) throw InputError(file, at + ".t", "a time (s from the start)");
  if (!n["vx"]) throw InputError(file, at + ".vx", "a forward speed (m/s)");
  if (n["wz"] && n["heading_deg"])
    throw InputError(file, at, "either wz (a yaw rate) or heading_deg (a heading to hold), not both");
  CommandStep s;
  s.t = number(n["t"], file, at + ".t", 0, kMaxTime, "s");
  s.vx = number(n["vx"], file, at + ".vx", -kMaxSpeed, kMaxSpeed, "m/s");
  if (n["vy"]) s.vy = number(n["vy"], file, at + ".vy", -kMaxLateral, kMaxLateral, "m/s");
  if (n["wz"]) s.wz = number(n["wz"], file, at + ".wz", -kMaxYawRate, kMaxYawRate, "rad/s");
  if (n["heading_deg"])
    s.heading =
        number(n["heading_deg"], file, at + ".heading_deg", -kMaxHeadingDeg, kMaxHeadingDeg, "deg") * M_PI / 180;
  return s;
}
}  // namespace

CommandSchedule::CommandSchedule(double vx) : steps_(1) { steps_[0].vx = vx; }

CommandSchedule::CommandSchedule(std::vector<CommandStep> steps, std::string name, double duration)
    : steps_(std::move(steps)), name_(std::move(name)), duration_(duration) {
  if (steps_.empty()) steps_.resize(1);
}

CommandSchedule CommandSchedule::fromYamlString(const std::string& text, const std::string& file) {
  const YAML::Node root = io::loadYaml(text, file);
  if (!root.IsMap()) throw InputError(file, "", "a map with commands: (a list of {t, vx, vy, wz | heading_deg})");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != "name" && k != "duration_s" && k != "commands")
      throw InputError(file, k, "one of name, duration_s, commands");
  }
  std::string name;
  if (root["name"]) {
    if (!root["name"].IsScalar()) throw InputError(file, "name", "a text");
    name = root["name"].Scalar();
  }
  double duration = NAN;
  if (root["duration_s"]) duration = number(root["duration_s"], file, "duration_s", 1e-3, kMaxTime, "s");
  const YAML::Node list = root["commands"];
  if (!list || !list.IsSequence() || list.size() == 0)
    throw InputError(file, "commands", "a list of at least one step {t, vx, vy, wz | heading_deg}");
  std::vector<CommandStep> steps;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string at = "commands[" + std::to_string(i) + "]";
    steps.push_back(readStep(list[i], file, at));
    if (i == 0 && steps[0].t != 0) throw InputError(file, at + ".t", "0 (the first step starts the run)");
    if (i > 0 && steps[i].t <= steps[i - 1].t)
      throw InputError(file, at + ".t", "a time after the step before (" + io::shortest(steps[i - 1].t) + " s)");
  }
  if (!std::isnan(duration) && duration <= steps.back().t)
    throw InputError(file, "duration_s",
                     "a duration past the last step's time (" + io::shortest(steps.back().t) + " s)");
  return CommandSchedule(std::move(steps), std::move(name), duration);
}

CommandSchedule CommandSchedule::load(const std::string& path) { return fromYamlString(io::readFile(path), path); }

int CommandSchedule::indexAt(double t) const {
  int i = 0;
  while (i + 1 < static_cast<int>(steps_.size()) && steps_[static_cast<size_t>(i) + 1].t <= t) ++i;
  return i;
}

bool CommandSchedule::straight() const {
  return steps_.size() == 1 && steps_[0].vy == 0 && steps_[0].wz == 0 && !steps_[0].headingMode();
}

CommandSchedule CommandSchedule::mirrored() const {
  CommandSchedule m = *this;
  for (CommandStep& s : m.steps_) {
    s.vy = -s.vy;
    s.wz = -s.wz;
    s.heading = -s.heading;
  }
  return m;
}

}  // namespace gaittune
