// What a run leaves behind (shared by simulate, tune and replay): the summary as JSON with fixed keys, and the
// gait plots — the paper's Fig. 9 (forward velocity, height, roll and pitch with their stance set-points over
// the last strides) and the same four panels over the whole run.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "gaittune/sim/simulate.hpp"

namespace gaittune::sim {

// The summary's metrics under the keys `simulate` writes to summary.json (NaN scores become null).
nlohmann::ordered_json summaryJson(const SimulateSummary& summary, double commandedSpeed);

// Writes DIR/gait.csv (time_s, vx_m_s, vx_cmd_m_s, height_m, roll_deg, roll_des_deg, pitch_deg, pitch_des_deg,
// torso_control) from a recorded trajectory and renders DIR/gait.png (whole run) and DIR/fig9.png (the last
// `zoomSeconds` of the run, Fig. 9 style). Returns false if a plot could not be rendered (the CSV is kept).
bool writeGaitPlots(const std::string& dir, const Trajectory& trajectory, double commandedSpeed,
                    double zoomSeconds = 0.75);

}  // namespace gaittune::sim
