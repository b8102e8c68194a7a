// What the trot is asked to do: body-velocity commands (v_x, v_y, omega_z), forward and lateral speed in the
// heading frame and yaw rate, the paper's step-controller commands (Sec. 5), or a heading to hold (heading mode:
// the yaw-rate command follows the heading error, gait.k_heading, up to gait.yaw_rate_max). A run's commands are a
// schedule of steps in time; the controller ramps from one step's values to the next at its acceleration limits
// (gait.accel for speeds, gait.yaw_accel for yaw rate), so a step in the file is a ramp on the robot.
//
// File (YAML, problems/courses/README.md):
//   name: turn-90                 # optional
//   duration_s: 16                # optional: how long the course runs (simulate and replay default to it)
//   commands:
//     - {t: 0, vx: 2}             # s from the start; m/s, m/s, rad/s; absent speeds are 0
//     - {t: 6, vx: 2, heading_deg: 90}
// Each step gives vx and any of vy, wz or heading_deg (not both of the last two); times start at 0 and rise.
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace gaittune {

struct CommandStep {
  double t = 0;          // s after the run's start
  double vx = 0;         // m/s, forward (heading frame)
  double vy = 0;         // m/s, lateral (heading frame, +y left)
  double wz = 0;         // rad/s, yaw rate (rate mode)
  double heading = NAN;  // rad, world yaw to hold (heading mode); NaN: rate mode
  bool headingMode() const { return !std::isnan(heading); }
};

class CommandSchedule {
 public:
  CommandSchedule() : steps_(1) {}      // stand still: one step of zeros
  explicit CommandSchedule(double vx);  // one forward speed from the start
  CommandSchedule(std::vector<CommandStep> steps, std::string name = "", double duration = NAN);

  // InputError(file, field, expected) for a malformed file, an unknown key, a value out of range or a NaN.
  static CommandSchedule load(const std::string& path);
  static CommandSchedule fromYamlString(const std::string& text, const std::string& file);

  // The step in effect t s after the run's start (the last one whose time has come).
  int indexAt(double t) const;
  const CommandStep& step(int i) const { return steps_[static_cast<size_t>(i)]; }
  std::span<const CommandStep> steps() const { return steps_; }
  const std::string& name() const { return name_; }
  double duration() const { return duration_; }  // s, NaN when the file does not say
  // One forward speed and nothing else (the problems' single-speed scenarios).
  bool straight() const;
  double forwardSpeed() const { return steps_.front().vx; }  // the first step's (a gain schedule's stage key)
  CommandSchedule mirrored() const;                          // left <-> right: vy, wz and heading change sign

 private:
  std::vector<CommandStep> steps_;
  std::string name_;
  double duration_ = NAN;
};

}  // namespace gaittune
