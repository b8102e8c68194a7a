// A gain schedule over the command (v_x, v_y, omega_z): parameter sets at the points of a grid, the product of a
// rising list of values per axis (the stages of a tuned schedule, problems/schedule.yaml, are a grid of forward
// speeds alone), between which the trot controller interpolates every number multilinearly in its ramped commands,
// so that no gain jumps when a command crosses from one stage to the next; outside the grid it holds the nearest
// face's values (each axis clamped to its ends). On/off parameters come from the nearest grid point.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "gaittune/control/controller_params.hpp"

namespace gaittune {

class GainSchedule {
 public:
  GainSchedule() = default;
  // speeds rising, one parameter set each (a grid of forward speeds); InputError otherwise.
  GainSchedule(std::vector<double> speeds, std::vector<ControllerParams> params);
  // One parameter set per point, in any order; the points must be every combination of each axis's distinct
  // values exactly once (a full grid); InputError naming the missing or repeated point otherwise (file: the file
  // they came from, for the error).
  static GainSchedule grid(const std::vector<CommandPoint>& points, std::vector<ControllerParams> params,
                           const std::string& file = "");
  // Every stage of a tune result (best.yaml, a stage's command from speed_m_s, lateral_m_s, yaw_rate_rad_s) or an
  // export (ROS 2 YAML, JSON: a grid of speeds); a file of one stage or a parameter file gives a schedule of one set.
  // InputError(path, field, expected) for bad input.
  static GainSchedule load(const std::string& path);

  int size() const { return static_cast<int>(params_.size()); }
  // The grid's values along v_x, v_y and omega_z (each rising; one value on an axis the schedule does not span).
  const std::vector<double>& axis(int k) const { return axes_[static_cast<size_t>(k)]; }
  const std::vector<double>& speeds() const { return axes_[0]; }
  // Stage i: the grid point (ix, iy, iw) at i = (ix * ny + iy) * nw + iw.
  const ControllerParams& stage(int i) const { return params_[static_cast<size_t>(i)]; }
  CommandPoint point(int i) const;
  // The parameters at command (vx, vy, wz), written into out (no allocation).
  void at(double vx, double vy, double wz, ControllerParams& out) const;
  void at(double v, ControllerParams& out) const { at(v, 0, 0, out); }
  ControllerParams at(double v, double vy = 0, double wz = 0) const;

 private:
  std::array<std::vector<double>, 3> axes_;
  std::vector<ControllerParams> params_;  // grid order
};

}  // namespace gaittune
