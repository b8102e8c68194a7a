// The tuning objective: per run (one scenario, one perturbation seed) a weighted sum of terms computed from the
// simulation summary, then aggregated over the runs of one evaluation (mean or worst case), plus a penalty when
// a constraint (must not fall) is violated. Every term is finite and capped, so NLopt never sees NaN and a run
// that falls early (its gait scores undefined) gets the cap instead.
//
// Terms (problems/README.md has the same table):
//   survival           1 - t_survived / T                        graded: a falling controller still has a slope
//   speed_error        |mean v_x - v_cmd|               m/s      cap max(1, |v_cmd|)
//   speed_rms          RMS(v_x - v_cmd)                 m/s      cap max(1, |v_cmd|)
//   lateral_drift      RMS v_y                          m/s      cap 1
//   yaw                RMS yaw rate                     rad/s    cap 2
//   roll_pitch         sqrt((e_roll^2 + e_pitch^2)/2)   deg      stance tracking RMS errors, cap 10
//   tof_height         sqrt((mean h_tof - h_d)^2 + (range/2)^2)  m   h_d = gait.height_tof, cap 0.2
//   cost_of_transport  positive work / (m g distance)   1        cap 5
//   friction_cone      cone violations per scored control step (summed over feet), cap 4
//   friction_slip      fraction of contact foot-steps slipping, cap 1
//   torque_saturation  fraction of control steps with a joint at its effort limit, cap 1
//   velocity_limit     fraction of control steps with a motor torque cut by its velocity limit, cap 1
//   limit_cycle        the cycle score : max |lambda| if the trot is a period-1 cycle, else > 1, cap 10
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gaittune/sim/simulate.hpp"
#include "gaittune/tune/problem.hpp"

namespace gaittune::tune {

enum Term {
  kSurvival,
  kSpeedError,
  kSpeedRms,
  kLateralDrift,
  kYaw,
  kRollPitch,
  kTofHeight,
  kCostOfTransport,
  kFrictionCone,
  kFrictionSlip,
  kTorqueSaturation,
  kVelocityLimit,
  kLimitCycle,
  kTermCount
};
using Terms = std::array<double, kTermCount>;

const char* termName(int term);  // "survival", ... (the problem file's objective keys)
double termWeight(const ObjectiveWeights& w, int term);

// What the terms need besides the summary.
struct RunContext {
  double duration = 0;        // s asked
  double commandedSpeed = 0;  // m/s
  double tofTarget = 0;       // m, gait.height_tof of the evaluated parameters
  double controlRate = 1000;  // Hz
  double limitCycle = 0;      // the scorer's value (NaN: unavailable -> cap)
  bool steered = false;       // Scenario::steered: the speed, lateral and yaw terms score tracking of the commands
};

Terms computeTerms(const sim::SimulateSummary& s, const RunContext& c);
double weightedSum(const Terms& t, const ObjectiveWeights& w);

}  // namespace gaittune::tune
