// The limit-cycle analysis of a trot (issue 6): settle, fixed point of the stride map (Ceres), Floquet multipliers,
// the fixed point's reproduction over further strides, the measured decay of a perturbation against the decay the
// multipliers predict, and the steady orbit's Fourier fit (period, stride length, duty factor).
//
// Legend: x* the fixed point, J = dP/dx at x*, lambda its eigenvalues; d_k = |S^-1 (x_k - x*)| (Euclidean) the
// scaled distance of the k-th stride of a perturbed start from x* (started along the dominant eigenvector v); the noise
// band is the mean d of the unperturbed strides from x* (the map is piecewise smooth: events fall on 1 ms steps,
// so iterates scatter about x*); the measured rate is exp of the least-squares slope of log(d_k / d_0), averaged over
// four starts, over the strides before it falls below twice the band, the prediction the same of |J^k v| / |v|.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaittune/cycle/fixed_point.hpp"
#include "gaittune/cycle/orbit_fit.hpp"
#include "gaittune/cycle/trot_stride_map.hpp"

namespace gaittune::cycle {

struct CycleAnalysisOptions {
  TrotCycleOptions trot;
  FixedPointOptions fixedPoint;
  double stepFraction = 0.5;     // finite-difference step (fraction of each scale), Ceres and Floquet; docs/cycle.md
  double noiseStepFactor = 2.0;  // steps at least this many times each coordinate's scatter about x*
  int jacobianPairs = 0;         // > 0: the regression Jacobian (fixed_point.hpp) with this many pairs
  int reproduceStrides = 20;     // strides from x* that must stay at x*
  int decayStrides = 15;         // strides of the perturbed start
  double perturbation = 10.0;    // largest scaled component of the decay test's initial perturbation
  std::uint64_t perturbSeed = 1;
  bool orbit = true;   // fit the Fourier orbit
  bool quick = false;  // tuning: no Ceres solve (the settled TOF point), no reproduction/decay/orbit
  std::function<void(const std::string&)> progress;
};

struct CycleAnalysis {
  bool cycle = false;   // a periodic orbit was found (fixed point usable)
  bool stable = false;  // and every multiplier inside the unit circle
  std::string verdict;  // one line for people
  double speed = 0, settledSpeed = 0;
  std::vector<std::string> names;
  Eigen::VectorXd scale, start;
  FixedPointResult fixedPoint;
  FloquetResult floquet;
  Eigen::VectorXd jacobianSteps;  // the finite-difference step of each coordinate (physical units)
  double floquetSeconds = 0;
  std::vector<double> reproduce;           // scaled distance of P^k(x*) from x*, k = 1..reproduceStrides
  Eigen::VectorXd spread;                  // largest |P^k(x*) - x*| per coordinate over those strides
  std::vector<double> decay, decayLinear;  // mean d_k / d_0 and |J^k v| / |v|, k = 0..decayStrides
  double decayRateMeasured = NAN, decayRatePredicted = NAN, noiseBand = 0, decayFloor = 0;
  int decayStarts = 0;  // perturbed starts that completed every decay stride
  OrbitFit orbit;
  double strideLength = NAN, dutyFactor = NAN;  // m per step (one stance + flight), stance fraction of a foot
  std::vector<StrideSample> orbitSamples;       // two steps from x* (plots)
  nlohmann::ordered_json toJson() const;
};

// Throws nothing for a gait that falls: then cycle = false and the verdict says why.
CycleAnalysis analyseTrotCycle(const Model& model, const RobotConfig& config, const ControllerParams& params,
                               StanceMode mode, double speed, const CycleAnalysisOptions& options = {});

// Writes cycle.json, multipliers.csv/.png (unit circle), decay.csv/.png (return-map convergence), orbit.csv/.png
// (fitted orbit over the simulated one) into dir.
void writeCycleOutputs(const CycleAnalysis& a, const std::string& dir, bool plots = true);

}  // namespace gaittune::cycle
