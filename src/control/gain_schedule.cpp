#include "gaittune/control/gain_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"

namespace gaittune {

GainSchedule::GainSchedule(std::vector<double> speeds, std::vector<ControllerParams> params)
    : speeds_(std::move(speeds)), params_(std::move(params)) {
  if (speeds_.empty() || speeds_.size() != params_.size())
    throw InputError("", "gain schedule", "one parameter set per speed, at least one");
  for (size_t i = 0; i < speeds_.size(); ++i)
    if (!std::isfinite(speeds_[i]) || (i > 0 && !(speeds_[i] > speeds_[i - 1])))
      throw InputError("", "gain schedule", "finite speeds, rising");
}

GainSchedule GainSchedule::load(const std::string& path) {
  const std::vector<double> speeds = ControllerParams::scheduleSpeeds(io::readFile(path), path);
  if (speeds.size() <= 1) return GainSchedule({speeds.empty() ? 0.0 : speeds[0]}, {ControllerParams::load(path)});
  std::vector<std::pair<double, ControllerParams>> stages;
  for (double v : speeds) stages.emplace_back(v, ControllerParams::load(path, v));
  std::sort(stages.begin(), stages.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> s;
  std::vector<ControllerParams> p;
  for (auto& [v, q] : stages) s.push_back(v), p.push_back(q);
  for (size_t i = 1; i < s.size(); ++i)
    if (!(s[i] > s[i - 1])) throw InputError(path, "speeds", "distinct speeds, one per stage of the schedule");
  return GainSchedule(std::move(s), std::move(p));
}

void GainSchedule::at(double v, ControllerParams& out) const {
  const size_t n = speeds_.size();
  if (n == 1 || v <= speeds_.front()) {
    out = params_.front();
    return;
  }
  if (v >= speeds_.back()) {
    out = params_.back();
    return;
  }
  size_t k = 1;
  while (speeds_[k] < v) ++k;
  const double w = (v - speeds_[k - 1]) / (speeds_[k] - speeds_[k - 1]);
  const ControllerParams &a = params_[k - 1], &b = params_[k];
  out = w < 0.5 ? a : b;  // on/off switches from the nearer stage
  for (const ControllerParams::Spec& s : ControllerParams::specs())
    if (!s.isFlag()) out.*s.field = (1 - w) * (a.*s.field) + w * (b.*s.field);
}

ControllerParams GainSchedule::at(double v) const {
  ControllerParams p;
  at(v, p);
  return p;
}

}  // namespace gaittune
