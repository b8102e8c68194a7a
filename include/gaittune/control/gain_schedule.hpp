// A gain schedule over the commanded forward speed: parameter sets at rising speeds (the stages of a tuned schedule,
// problems/schedule.yaml), between which the trot controller interpolates every number linearly in its ramped speed
// command, so that no gain jumps when a command crosses from one stage to the next; below the first speed and above
// the last it holds the end's set. On/off parameters come from the nearer stage.
#pragma once

#include <string>
#include <vector>

#include "gaittune/control/controller_params.hpp"

namespace gaittune {

class GainSchedule {
 public:
  GainSchedule() = default;
  // speeds rising, one parameter set each; InputError otherwise.
  GainSchedule(std::vector<double> speeds, std::vector<ControllerParams> params);
  // Every stage of a tune result (best.yaml) or an export (ROS 2 YAML, JSON); a file of one speed or a parameter
  // file gives a schedule of one set. InputError(path, field, expected) for bad input.
  static GainSchedule load(const std::string& path);

  int size() const { return static_cast<int>(speeds_.size()); }
  const std::vector<double>& speeds() const { return speeds_; }
  const ControllerParams& stage(int i) const { return params_[static_cast<size_t>(i)]; }
  // The parameters at commanded forward speed v, written into out (no allocation).
  void at(double v, ControllerParams& out) const;
  ControllerParams at(double v) const;

 private:
  std::vector<double> speeds_;
  std::vector<ControllerParams> params_;
};

}  // namespace gaittune
