#include "gaittune/control/gain_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"

namespace gaittune {

namespace {
std::string pointText(const CommandPoint& c) {
  char b[96];
  std::snprintf(b, sizeof b, "(%g m/s, %g m/s, %g rad/s)", c.vx, c.vy, c.wz);
  return b;
}

// Where v falls on a rising axis: the grid index below it, the one above and the weight of the one above (0 at or
// outside the ends, and on an axis of one value).
struct AxisWeight {
  size_t lo = 0, hi = 0;
  double w = 0;
};
AxisWeight locate(const std::vector<double>& axis, double v) {
  const size_t n = axis.size();
  if (n == 1 || v <= axis.front()) return {0, 0, 0};
  if (v >= axis.back()) return {n - 1, n - 1, 0};
  size_t k = 1;
  while (axis[k] < v) ++k;
  return {k - 1, k, (v - axis[k - 1]) / (axis[k] - axis[k - 1])};
}
}  // namespace

GainSchedule::GainSchedule(std::vector<double> speeds, std::vector<ControllerParams> params)
    : params_(std::move(params)) {
  if (speeds.empty() || speeds.size() != params_.size())
    throw InputError("", "gain schedule", "one parameter set per speed, at least one");
  for (size_t i = 0; i < speeds.size(); ++i)
    if (!std::isfinite(speeds[i]) || (i > 0 && !(speeds[i] > speeds[i - 1])))
      throw InputError("", "gain schedule", "finite speeds, rising");
  axes_ = {std::move(speeds), {0.0}, {0.0}};
}

GainSchedule GainSchedule::grid(const std::vector<CommandPoint>& points, std::vector<ControllerParams> params,
                                const std::string& file) {
  GainSchedule g;
  auto& axes = g.axes_;
  auto& sets = g.params_;
  const std::string field = file.empty() ? "gain schedule" : "stages";
  if (points.empty() || points.size() != params.size())
    throw InputError(file, field, "one parameter set per command point, at least one");
  for (const CommandPoint& c : points) {
    if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.wz))
      throw InputError(file, field, "finite commands (got " + pointText(c) + ")");
    const double v[3] = {c.vx, c.vy, c.wz};
    for (int k = 0; k < 3; ++k) axes[k].push_back(v[k]);
  }
  for (auto& a : axes) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  sets.resize(axes[0].size() * axes[1].size() * axes[2].size());  // (their order: point())
  std::vector<bool> filled(sets.size(), false);
  for (size_t i = 0; i < points.size(); ++i) {
    const CommandPoint& c = points[i];
    auto idx = [&](int k, double v) {
      return static_cast<size_t>(std::lower_bound(axes[k].begin(), axes[k].end(), v) - axes[k].begin());
    };
    const size_t j = (idx(0, c.vx) * axes[1].size() + idx(1, c.vy)) * axes[2].size() + idx(2, c.wz);
    if (filled[j]) throw InputError(file, field, "each command point once (" + pointText(c) + " twice)");
    filled[j] = true;
    sets[j] = std::move(params[i]);
  }
  for (size_t j = 0; j < filled.size(); ++j)
    if (!filled[j])
      throw InputError(file, field,
                       "a full grid: a parameter set at every combination of the axes' values (none at " +
                           pointText(g.point(static_cast<int>(j))) + ")");
  return g;
}

CommandPoint GainSchedule::point(int i) const {
  const size_t ny = axes_[1].size(), nw = axes_[2].size(), j = static_cast<size_t>(i);
  return {axes_[0][j / (ny * nw)], axes_[1][(j / nw) % ny], axes_[2][j % nw]};
}

GainSchedule GainSchedule::load(const std::string& path) {
  const std::string text = io::readFile(path);
  ControllerParams::ScheduleFile f = ControllerParams::scheduleOf(text, path);
  if (!f.commands.empty()) return GainSchedule::grid(f.commands, std::move(f.stages), path);
  const std::vector<double>& speeds = f.speeds;
  if (speeds.size() <= 1)
    return GainSchedule({speeds.empty() ? 0.0 : speeds[0]},
                        {f.stages.size() == 1 ? f.stages[0] : ControllerParams::fromYamlString(text, path)});
  // A tune result's stages as read; an export's (ROS 2 YAML, JSON) speed by speed.
  const std::vector<ControllerParams>& sets = f.stages;
  std::vector<std::pair<double, ControllerParams>> stages;
  for (size_t i = 0; i < speeds.size(); ++i)
    stages.emplace_back(
        speeds[i], sets.size() == speeds.size() ? sets[i] : ControllerParams::fromYamlString(text, path, speeds[i]));
  std::sort(stages.begin(), stages.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> s;
  std::vector<ControllerParams> p;
  for (auto& [v, q] : stages) s.push_back(v), p.push_back(q);
  for (size_t i = 1; i < s.size(); ++i)
    if (!(s[i] > s[i - 1])) throw InputError(path, "speeds", "distinct speeds, one per stage of the schedule");
  return GainSchedule(std::move(s), std::move(p));
}

// Multilinear in (vx, vy, wz): the corners of the grid cell around the command, each weighted by the product of its
// axes' weights (corners of zero weight skipped, so a grid of speeds alone interpolates as a line between two sets).
void GainSchedule::at(double vx, double vy, double wz, ControllerParams& out) const {
  const AxisWeight a[3] = {locate(axes_[0], vx), locate(axes_[1], vy), locate(axes_[2], wz)};
  const size_t ny = axes_[1].size(), nw = axes_[2].size();
  auto index = [&](int i, int j, int l) {
    return ((i ? a[0].hi : a[0].lo) * ny + (j ? a[1].hi : a[1].lo)) * nw + (l ? a[2].hi : a[2].lo);
  };
  out = params_[index(a[0].w >= 0.5, a[1].w >= 0.5, a[2].w >= 0.5)];  // on/off switches from the nearest point
  if (a[0].w == 0 && a[1].w == 0 && a[2].w == 0) return;
  std::array<const ControllerParams*, 8> corner{};
  std::array<double, 8> weight{};
  int n = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int l = 0; l < 2; ++l) {
        const double w = (i ? a[0].w : 1 - a[0].w) * (j ? a[1].w : 1 - a[1].w) * (l ? a[2].w : 1 - a[2].w);
        if (w == 0) continue;
        corner[n] = &params_[index(i, j, l)];
        weight[n++] = w;
      }
  for (const ControllerParams::Spec& s : ControllerParams::specs()) {
    if (s.isFlag()) continue;
    double v = weight[0] * (corner[0]->*s.field);
    for (int k = 1; k < n; ++k) v += weight[k] * (corner[k]->*s.field);
    out.*s.field = v;
  }
}

ControllerParams GainSchedule::at(double v, double vy, double wz) const {
  ControllerParams p;
  at(v, vy, wz, p);
  return p;
}

}  // namespace gaittune
