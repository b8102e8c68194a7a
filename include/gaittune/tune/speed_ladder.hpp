// The stages of the top-speed mode (`gaittune problem init --speed max`): forward speeds rising by a constant ratio
// up to the top speed, each stage of the tune warm-started from the one below. The first stage is the fastest rung
// at which the controller's defaults, scaled to the robot, already trot: a robot whose proportions differ from the
// reference robot's may fall on the scaled defaults at the Froude number they were set for (the second quadruped
// falls at 1 m/s, a Froude number of 0.2), and a stage whose start falls everywhere leaves its search no slope to
// follow. The probe is a simulation, a few seconds of wall time: two perturbed starts per rung, from the top down.
#pragma once

#include <string>
#include <vector>

#include "gaittune/control/controller_params.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/model/robot.hpp"

namespace gaittune::tune {

struct SpeedLadderOptions {
  double ratio = 1.2;          // between consecutive stages' speeds: small steps keep each warm start near
  double lowestFroude = 0.02;  // v^2 / (g l) of the lowest rung probed
  double probeTime = 10;       // s of trot per probe
  int probeStarts = 2;         // perturbed starts (seeds 1..n) that must all survive
};

struct SpeedLadder {
  std::vector<double> speeds;  // m/s, rising; the last is the top speed
  bool startTrots = false;     // the scaled defaults survived the probes at speeds.front()
  std::string report() const;  // a line for people: where the stages start and why
  double fellAt = 0;           // the slowest rung above the start whose probe fell (0: none)
  // When no rung trots: how the first probe at speeds.front() fell (its time and SimulateSummary::fallCause), so that
  // the user learns what to change before spending a tune on it.
  std::string lowestFall;
};

// Rungs top / ratio^k down to the lowest Froude number; the stages are the rungs from the fastest one the scaled
// defaults survive up to the top (all of them from the lowest rung when they survive none).
// first: the tune's first point in the reference robot's units (the defaults with the problem's base values), scaled
// to the robot for the probes; mode: the problem's stance controller, which the probes run.
SpeedLadder speedLadder(const Robot& robot, const ControllerParams& first, StanceMode mode, double top,
                        const SpeedLadderOptions& options = {});

}  // namespace gaittune::tune
