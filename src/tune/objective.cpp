#include "gaittune/tune/objective.hpp"

#include <algorithm>
#include <cmath>

namespace gaittune::tune {

namespace {
// A finite, capped term: NaN (nothing scored) or anything beyond the cap becomes the cap.
double capped(double v, double cap) { return std::isfinite(v) ? std::clamp(v, 0.0, cap) : cap; }
}  // namespace

const char* termName(int t) {
  static const char* n[kTermCount] = {"survival",      "speed_error",   "speed_rms",         "lateral_drift",
                                      "yaw",           "roll_pitch",    "tof_height",        "cost_of_transport",
                                      "friction_cone", "friction_slip", "torque_saturation", "velocity_limit",
                                      "limit_cycle"};
  return n[t];
}

double termWeight(const ObjectiveWeights& w, int t) {
  switch (t) {
    case kSurvival:
      return w.survival;
    case kSpeedError:
      return w.speedError;
    case kSpeedRms:
      return w.speedRms;
    case kLateralDrift:
      return w.lateralDrift;
    case kYaw:
      return w.yaw;
    case kRollPitch:
      return w.rollPitch;
    case kTofHeight:
      return w.tofHeight;
    case kCostOfTransport:
      return w.costOfTransport;
    case kFrictionCone:
      return w.frictionCone;
    case kFrictionSlip:
      return w.frictionSlip;
    case kTorqueSaturation:
      return w.torqueSaturation;
    case kVelocityLimit:
      return w.velocityLimit;
    case kLimitCycle:
      return w.limitCycle;
  }
  return 0;
}

Terms computeTerms(const sim::SimulateSummary& s, const RunContext& c) {
  Terms t{};
  // A run that did not fall scores exactly 0 (no round-off of survived / duration).
  t[kSurvival] = s.fell && c.duration > 0 ? std::clamp(1.0 - s.survivedSeconds / c.duration, 0.0, 1.0) : 0.0;
  const double vcap = std::max(1.0, std::abs(c.commandedSpeed));
  // Straight: the forward speed against its command, sideways speed and yaw rate against zero (world frame).
  // Steered: the heading-frame velocities and the yaw rate against the commands as ramped.
  t[kSpeedError] = capped(std::abs(c.steered ? s.trackVxMean : s.meanSpeedX - c.commandedSpeed), vcap);
  t[kSpeedRms] = capped(c.steered ? s.trackVxRms : s.speedErrRms, vcap);
  t[kLateralDrift] = capped(c.steered ? s.trackVyRms : s.rmsSpeedY, 1);
  t[kYaw] = capped(c.steered ? s.trackWzRms : s.rmsYawRate, 2);
  t[kRollPitch] = capped(std::sqrt(0.5 * (s.stanceRollErrRmsDeg * s.stanceRollErrRmsDeg +
                                          s.stancePitchErrRmsDeg * s.stancePitchErrRmsDeg)),
                         10);
  const double halfRange = 0.5 * (s.tofHeightMax - s.tofHeightMin);
  t[kTofHeight] = s.tofCount > 0 ? capped(std::hypot(s.tofHeightMean - c.tofTarget, halfRange), 0.2) : 0.2;
  t[kCostOfTransport] = capped(s.costOfTransport, 5);
  const double scoredSteps = std::max(0.0, (s.survivedSeconds - s.scoreFrom) * c.controlRate);
  t[kFrictionCone] = scoredSteps >= 1 ? capped(s.frictionConeViolations / scoredSteps, 4) : 4;
  t[kFrictionSlip] = capped(s.frictionSlipFraction, 1);
  t[kTorqueSaturation] = capped(s.torqueSaturationFraction, 1);
  t[kVelocityLimit] = capped(s.velocityLimitFraction, 1);
  t[kLimitCycle] = capped(c.limitCycle, 10);
  return t;
}

double weightedSum(const Terms& t, const ObjectiveWeights& w) {
  double j = 0;
  for (int k = 0; k < kTermCount; ++k) {
    const double wk = termWeight(w, k);
    if (wk != 0) j += wk * t[k];
  }
  return j;
}

}  // namespace gaittune::tune
