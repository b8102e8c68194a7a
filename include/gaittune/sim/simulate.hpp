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
  double fallAngle = 30 * M_PI / 180;  // |roll| or |pitch| beyond this is a fall
  double fallHeightFraction = 0.5;     // base below this fraction of its initial height above ground: a fall
  // Gait scores (means, RMS) use only the time after this (s from the start), so the start-up transient is not
  // scored; runs not longer than it score from their start (SimulateSummary::scoreFrom says which).
  double scoreAfter = 5;
  double commandedSpeed = 0;  // m/s, forward speed the controller was asked for (speed error)
  // The thresholds below are the reference robot's (the built-in 76 kg quadruped); simulate() scales them to the
  // simulated robot as the gains are scaled (model/robot.hpp thresholdScale: speeds by sqrt(l / l_ref), times by
  // the same factor, the Froude time).
  double slipSpeed = 0.05;  // m/s: a foot in contact sliding faster than this counts as a friction slip
  // Touchdowns of different feet within this long of a group's first one form one group (a trot's diagonal pair;
  // the other pair lands a flight and a stance later).
  double touchdownGroupWindow = 0.03;  // s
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
  std::string fallReason;  // "body contact", "roll/pitch", "height", or ""
  // What a fall looked like, for people: the body that touched the ground, the attitude and height, and the joints
  // at their effort or position limits (and whether the motors were cut by their velocity limits) in the second
  // before it; "" without a fall.
  std::string fallCause;
  double survivedSeconds = 0;  // simulated time until the fall or the end
  int controlSteps = 0;
  double wallSeconds = 0, bulletSeconds = 0, controllerSeconds = 0;
  double realTimeFactor = 0;                    // simulated s per wall s, whole loop
  double footDriftMax = 0;                      // m, largest horizontal displacement of a foot while in contact
  double grfZOverMg = 0;                        // mean summed vertical ground force over m g
  double maxPenetration = 0;                    // m, deepest foot penetration seen
  double maxBodyHeight = 0, minBodyHeight = 0;  // base origin height above ground (m)

  // Gait scores over [scoreFrom, end] (NaN when nothing was scored). Controller telemetry (Controller::telemetry)
  // supplies steps, TOF events, torso-control activity and the desired roll/pitch.
  double scoreFrom = 0;              // s after the start
  int steps = 0, noFlightSteps = 0;  // touchdowns over the whole run; those without a flight before them
  double meanSpeedX = NAN, speedErrMean = NAN, speedErrRms = NAN;                 // world x velocity of the base (m/s)
  double meanSpeedY = NAN, rmsSpeedY = NAN, meanYawRate = NAN, rmsYawRate = NAN;  // m/s, rad/s
  int tofCount = 0;
  double tofHeightMean = NAN, tofHeightMin = NAN, tofHeightMax = NAN;  // m, base height at TOF
  double stanceRollErrRmsDeg = NAN, stanceRollErrMaxDeg = NAN, stancePitchErrRmsDeg = NAN, stancePitchErrMaxDeg = NAN;
  double stanceRollRmsDeg = NAN, stanceRollMaxDeg = NAN, stancePitchRmsDeg = NAN, stancePitchMaxDeg = NAN;
  double peakGrf = 0, peakGrfZ = 0;       // N, largest per-foot |F| and F_z
  long frictionSlipSteps = 0;             // foot-steps in contact sliding faster than SimulateOptions::slipSpeed
  double frictionSlipFraction = NAN;      // of all foot-steps in contact
  long frictionConeViolations = 0;        // foot-steps with |F_t| > mu_s F_n (1 % margin)
  double costOfTransport = NAN;           // positive actuator work / (m g distance_x)
  double torqueSaturationFraction = NAN;  // control steps with some joint at its effort limit
  double velocityLimitFraction = NAN;     // control steps with a motor torque cut by its velocity limit
  // The same two over the whole run, the start and a fall before the scored window included.
  double torqueSaturationFractionRun = NAN, velocityLimitFractionRun = NAN;
  double distanceX = NAN;  // m, scored window
  // Command tracking over the scored window (controllers that report their commands, control/command.hpp): RMS of
  // the heading-frame velocity errors against the ramped commands (m/s, m/s, rad/s); the heading error (deg) and
  // the horizontal distance from the commanded path (m), its largest and at the end. The commanded path starts at
  // the start pose and integrates the commands (the heading mode's target as its heading).
  double trackVxMean = NAN, trackVxRms = NAN, trackVyRms = NAN, trackWzRms = NAN;
  double headingErrMaxDeg = NAN, headingErrEndDeg = NAN, pathDeviationMax = NAN, pathDeviationEnd = NAN;
  // Touchdown groups in the scored window (SimulateOptions::touchdownGroupWindow; groups of one foot not counted).
  // Why it is measured: a pair whose feet land a few ms apart takes the first foot's impact alone, and its moment
  // rolls the torso about the support diagonal, an axis the stance pair cannot torque once both feet are down
  // (every force acts on it): the stance roll error of a trot follows this spread (docs/control.md).
  int touchdownGroups = 0;
  double touchdownSpreadMeanMs = NAN, touchdownSpreadMaxMs = NAN;  // last minus first touchdown of a group
  // Groups of two: the rear foot's touchdown minus the fore foot's (torso x at touchdown), mean; > 0: fore first.
  double touchdownForeLeadMeanMs = NAN;
};

// The path a run's commands describe (tracking metrics, course plots): a heading, the heading mode's target when
// there is one, else the integral of the commanded yaw rate; a position integrating the commanded heading-frame
// velocities along it. Starts at the run's start pose.
struct CommandedPath {
  bool started = false;
  double heading = 0;  // rad
  Vec3 position = Vec3::Zero();
  // One control step of dt with these commands (NaN heading: rate mode); the first call starts at (psi0, p0).
  void step(double vx, double vy, double wz, double headingTarget, double dt, double psi0, const Vec3& p0) {
    if (!started) started = true, heading = psi0, position = p0;
    heading = std::isfinite(headingTarget) ? headingTarget : heading + wz * dt;
    position +=
        Vec3(std::cos(heading) * vx - std::sin(heading) * vy, std::sin(heading) * vx + std::cos(heading) * vy, 0) * dt;
  }
};

// Runs controller on sim from its current state for options.duration. record may be null.
SimulateSummary simulate(Simulation& sim, Controller& controller, const SimulateOptions& options,
                         Trajectory* record = nullptr);

// Roll, pitch, yaw (Z-Y-X Euler angles, rad) of a world <- base rotation.
Vec3 rollPitchYaw(const Quat& q);

// Writes the trajectory as CSV (17 significant digits, bit-exact round trip) through a temporary + rename.
void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory);

}  // namespace gaittune::sim
