// What a run leaves behind (shared by simulate, tune and replay): the summary as JSON with fixed keys, and the
// gait plots — the paper's Fig. 9 (forward velocity, height, roll and pitch with their stance set-points over
// the last strides) and the same four panels over the whole run.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "gaittune/sim/simulate.hpp"

namespace gaittune::sim {

// The summary's metrics under the keys `simulate` writes to summary.json (NaN scores become null).
nlohmann::ordered_json summaryJson(const SimulateSummary& summary, double commandedSpeed);

// The settings of a `simulate` run that its summary.json records before the metrics.
struct SimulateRunInfo {
  std::string controller, model;
  std::string params;  // the parameter file, "" without one
  SimOptions sim;
  double duration = 0, controlRate = 1000, speed = 0;  // s, Hz, m/s
  std::uint64_t perturbSeed = 0;                       // the start's (StartOptions), 0: none
};
// The whole summary.json of `gaittune simulate` (and of the Python module's simulate): the settings, summaryJson's
// metrics, then the parameter file when there is one.
nlohmann::ordered_json simulateSummaryJson(const SimulateRunInfo& run, const SimulateSummary& summary);

// Writes DIR/gait.csv (time, forward speed and command, lateral speed, height, roll and pitch with their stance
// set-points, torso_control, and the LF/RH ground reaction forces when recorded) from a trajectory and renders
// DIR/gait.png (whole run), DIR/fig9.png (paper Fig. 9: the last 2.5 steps, or the last `zoomSeconds` without a
// step count) and DIR/fig11.png (paper Fig. 11: the GRFs of the last complete LF+RH stance, trot controllers).
// Returns false if a plot could not be rendered (the CSV is kept).
bool writeGaitPlots(const std::string& dir, const Trajectory& trajectory, double commandedSpeed,
                    double zoomSeconds = 0.75);

// Writes DIR/course.csv and renders DIR/course.png for a run whose controller reports its commands: the path seen
// from above (actual and commanded, CommandedPath), and the heading-frame v_x, v_y, the yaw rate and the heading
// against their commands. Returns false without the command columns or when the plot could not be rendered.
bool writeCoursePlots(const std::string& dir, const Trajectory& trajectory);

// The time windows of those plots, shared with the browser report so both show the same strides.
struct TimeWindow {
  double t0 = 0, t1 = 0;
  bool valid = false;
};
// Fig. 9: the last 2.5 steps (touchdowns counted in the `steps` column), else the last zoomSeconds.
TimeWindow fig9Window(const Trajectory& trajectory, double zoomSeconds = 0.75);
// Fig. 11: the last complete stance of pair 0 (LF+RH: `pair0_phase` enters 2 (touchdown), later returns to 0
// (swing)); invalid when the run has none or the columns are missing.
TimeWindow fig11Window(const Trajectory& trajectory);

}  // namespace gaittune::sim
