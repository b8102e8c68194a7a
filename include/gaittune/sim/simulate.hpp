// The control loop: a Controller called at a fixed rate (default 1 kHz, the paper's) stepping a Simulation,
// with fall detection, a trajectory record and a summary (survival, foot drift, GRF/mg, real-time factor).
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "gaittune/model/robot_io.hpp"
#include "gaittune/sim/simulation.hpp"

namespace gaittune::sim {

struct SimulateOptions {
  double duration = 5;        // s of simulated time
  double controlRate = 1000;  // Hz; a whole number of simulation steps per control step
  bool stopOnFall = true;
  bool record = true;                  // fill the Trajectory
  int recordEvery = 1;                 // control steps between recorded rows
  double fallAngle = 30 * M_PI / 180;  // |roll| or |pitch| beyond this is a fall (issue 4)
  double fallHeightFraction = 0.5;     // base below this fraction of its initial height above ground: a fall
  // Called after each control step (progress display, extra checks); may be empty. Return false to stop.
  std::function<bool(const Simulation&)> onStep;
};

// Rows of numbers with named columns (units in the names), one row per recorded control step.
struct Trajectory {
  std::vector<std::string> columns;
  std::vector<double> data;  // row-major
  int rows() const { return columns.empty() ? 0 : static_cast<int>(data.size() / columns.size()); }
  double at(int row, int col) const { return data[static_cast<size_t>(row) * columns.size() + col]; }
  int column(const std::string& name) const;  // -1 if absent
};

struct SimulateSummary {
  bool fell = false;
  std::string fallReason;      // "body contact", "roll/pitch", "height", or ""
  double survivedSeconds = 0;  // simulated time until the fall or the end
  int controlSteps = 0;
  double wallSeconds = 0, bulletSeconds = 0, controllerSeconds = 0;
  double realTimeFactor = 0;                    // simulated s per wall s, whole loop
  double footDriftMax = 0;                      // m, largest horizontal displacement of a foot while in contact
  double grfZOverMg = 0;                        // mean summed vertical ground force over m g
  double maxPenetration = 0;                    // m, deepest foot penetration seen
  double maxBodyHeight = 0, minBodyHeight = 0;  // base origin height above ground (m)
};

// Runs controller on sim from its current state for options.duration. record may be null.
SimulateSummary simulate(Simulation& sim, Controller& controller, const SimulateOptions& options,
                         Trajectory* record = nullptr);

// Roll, pitch, yaw (Z-Y-X Euler angles, rad) of a world <- base rotation.
Vec3 rollPitchYaw(const Quat& q);

// Writes the trajectory as CSV (17 significant digits, bit-exact round trip) through a temporary + rename.
void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory);

}  // namespace gaittune::sim
