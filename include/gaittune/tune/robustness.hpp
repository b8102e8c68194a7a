// Robustness limits of a trot: for each kind of disturbance, the largest magnitude the trot survives,
// found by bracketing (doubling from max/16 up to a documented maximum) and bisection on the simulation. Each
// probe is a tune::Scenario (the nominal one plus the disturbance) run by the tuner's Evaluator, so a probe is
// exactly what a problem file's scenario with those fields simulates.
//
// Legend: d >= 0 the distance of a probe from the nominal along one side of an axis (d = 0: the nominal), value =
// v0 + s d the physical value simulated (v0 the nominal value, s = +-1 the side), d_max the documented maximum;
// a probe survives when no run (one per start seed) falls within warm-up + duration. The bracket [d_lo, d_hi]
// always has a survived probe at d_lo and a fallen one at d_hi; bisection stops when d_hi - d_lo <= tol * d_hi
// (or below d_max / 1024). Survival need not be monotonic in d (the trot is chaotic): a bisection finds one
// boundary, not necessarily the smallest fallen magnitude. The doubling grid d_max/16 * 2^k is probed up to d_max
// even after the first fall, so a larger magnitude that survives again is reported (survivedBeyond).
//
// Deterministic for a given input on any number of threads: each side's probes are sequential, only independent
// sides and seeds run in parallel (TBB), and results are combined in a fixed order.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaittune/control/controller_params.hpp"
#include "gaittune/tune/problem.hpp"

namespace gaittune::tune {

enum class DisturbanceKind { LateralPush, ForeAftPush, Heavier, Lighter, Friction, Uphill, Downhill, Rough };

// One axis of the analysis. Pushes act for pushDuration from the end of the warm-up; the other kinds hold for the
// whole run.
struct DisturbanceAxis {
  DisturbanceKind kind;
  const char* name;         // "lateral_push" (--kinds, JSON)
  const char* description;  // "lateral push (world y, 0.1 s)"
  const char* unit;         // of value: "N", "mass scale", "friction scale", "rad", "m"
  double nominal;           // v0
  double maxDistance;       // d_max (the reference robot's; analyseRobustness scales it, RobustnessOptions)
  std::vector<int> sides;   // +1 and -1 for the pushes (both signs), else the one side
};
const std::vector<DisturbanceAxis>& disturbanceAxes();
const DisturbanceAxis& disturbanceAxis(DisturbanceKind kind);
// By name; InputError("", field, the list of names) if unknown.
DisturbanceKind disturbanceKindFromName(const std::string& name, const std::string& field = "--kinds");

struct RobustnessOptions {
  std::vector<DisturbanceKind> kinds;   // empty: all, in disturbanceAxes() order
  double duration = 6;                  // s simulated after the warm-up (the push's start)
  double tolerance = 0.05;              // relative bisection tolerance on d
  // For the reference robot (the built-in 76 kg quadruped): analyseRobustness scales the push duration and the
  // rough ground's wavelength by the robot's Froude time and leg length, and the maxima of the pushes and of the
  // rough ground's height by its weight and leg length (model/robot.hpp thresholdScale), so that one set of
  // brackets fits a 3 kg and a 90 kg robot.
  double pushDuration = 0.1;            // s
  double roughWavelength = 0.3;         // m
  std::vector<std::uint64_t> seeds{0};  // start perturbations each probe must survive (0: unperturbed)
  int threads = 0;                      // <= 0: all cores
  int maxProbesPerSide = 40;
};

struct RobustnessProbe {
  double distance = 0, value = 0;  // d and the simulated value
  bool survived = false;
  double fellAt = NAN;     // s after the start, earliest over the seeds that fell
  std::string fallReason;  // of that earliest fall
  int fellSeeds = 0;
};

struct RobustnessSide {
  int sign = 1;
  double limit = 0;                     // value at d_lo: the largest survived magnitude found
  double bracketLo = 0;                 // value at d_lo (survived)
  double bracketHi = NAN;               // value at d_hi (fell); NaN when the maximum survived
  bool atMax = false;                   // the maximum survived: the limit is ">= max"
  double survivedBeyond = NAN;          // the largest probe of the doubling grid above d_hi that survived (NaN: none)
  std::vector<RobustnessProbe> probes;  // in the order simulated
  double wallSeconds = 0;
};

struct RobustnessKindResult {
  DisturbanceAxis axis;
  std::vector<RobustnessSide> sides;
  int worst = 0;  // index of the side with the smaller survived distance (the reported one)
  double limit() const { return sides[worst].limit; }
  bool atMax() const { return sides[worst].atMax; }
  int evaluations() const;  // probes over all sides (each probe: one run per seed)
  double wallSeconds = 0;   // summed over the sides
};

struct RobustnessSummary {
  double speed = 0, warmup = 0, duration = 0, tolerance = 0, pushDuration = 0;
  double simulatedMass = 0;                        // kg, the robot's nominal mass (push -> velocity change)
  double frictionStatic = 0, frictionKinetic = 0;  // nominal coefficients
  std::vector<std::uint64_t> seeds;
  std::string controller;
  RobustnessProbe nominal;  // d = 0 of every axis
  bool nominalFell = false;
  std::vector<RobustnessKindResult> kinds;  // in the options' order
  int runs = 0;                             // simulations in all
  double wallSeconds = 0;
  int threads = 1;

  std::string briefReport() const;  // one line per kind
  std::string markdown() const;     // robustness.md: a table, 4 significant digits
  nlohmann::ordered_json toJson() const;
};

// The robustness baseline of a stage of a problem: its first scenario at the stage's speed with its warm-up,
// initial condition and perturbation half-widths, but no pushes, nominal mass and friction, flat ground.
Scenario robustnessNominal(const Problem& problem, int stage = 0);

// The scenario of one probe: nominal + the disturbance of `axis` at `value`, lasting warm-up + duration.
Scenario robustnessProbeScenario(const Scenario& nominal, DisturbanceKind kind, double value,
                                 const RobustnessOptions& options);

// Runs the analysis of params (complete set) on problem's robot, controller and simulation settings (its
// objective, scenarios and schedule are not used). progress (may be empty) is called as each kind finishes,
// one call at a time. Throws InputError on bad options.
RobustnessSummary analyseRobustness(const Problem& problem, const ControllerParams& params, const Scenario& nominal,
                                    const RobustnessOptions& options,
                                    const std::function<void(const RobustnessKindResult&)>& progress = {});

// robustness.json, robustness.md, probes_<kind>.csv and robustness.png (unless plots is false) into outDir.
void writeRobustnessOutputs(const RobustnessSummary& summary, const std::string& outDir, bool plots = true);

}  // namespace gaittune::tune
