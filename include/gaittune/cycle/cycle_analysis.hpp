// The limit-cycle analysis of a trot: settle, fixed point of the stride map (Ceres), Floquet multipliers
// (with a check of the finite-difference step), the fixed point's reproduction over further strides, the measured
// growth or decay of a small perturbation against the rate the multipliers predict, and the steady orbit's Fourier
// fit (period, stride length, duty factor).
//
// Legend: x* the fixed point, r = |S^-1 (P(x*) - x*)| its scaled residual (Euclidean), J = dP/dx at x* (central
// differences, step h_i = stepFraction * s_i), lambda its eigenvalues; y_k = P^k(x*) the unperturbed iterates and
// d_k = |S^-1 (y_k - x*)| their scaled distance from x* (the reproduction; their band = mean d_k); a perturbed start
// x_0 = x* + S amp v along the dominant eigenvector v (largest component 1) gives e_k = |S^-1 (x_k - y_k)|, kept
// while x_k and y_k are within linearLimit of x* (the linear regime); the measured rate is exp of the
// least-squares slope of log(mean over the starts of e_k / e_0), the predicted one the same of |J^k v| / |v|.
// Both modes also iterate convergenceStrides = N strides from the settled point x_0: rhoFirst and rho the largest
// d_k = |S^-1 (x_k - x_{k-1})| over the first and the last convergenceWindow strides, converging iff
// rho <= periodicTolerance or rho <= contraction * rhoFirst (cycle_score.hpp). Quick mode (the tuning's scorer) is only
// that, the local Jacobian at the last iterate x_N and the cycle score; the full analysis reports them beside its
// own results (Ceres still starts from x_0).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gaittune/cycle/cycle_score.hpp"
#include "gaittune/cycle/fixed_point.hpp"
#include "gaittune/cycle/orbit_fit.hpp"
#include "gaittune/cycle/trot_stride_map.hpp"

namespace gaittune::cycle {

struct CycleAnalysisOptions {
  TrotCycleOptions trot;
  FixedPointOptions fixedPoint;
  double stepFraction = 1e-3;     // finite-difference step (fraction of each scale), Ceres and Floquet; docs/cycle.md
  bool stepCheck = true;          // also the Jacobian at stepFraction / 10 (not in quick mode)
  double smoothTolerance = 0.05;  // ||J_h - J_h/10||_F / ||J_h||_F above this: the map is not smooth at h
  int jacobianPairs = 0;          // > 0: the regression Jacobian (fixed_point.hpp) with this many pairs
  int reproduceStrides = 20;      // strides from x*
  int decayStrides = 15;          // strides of a perturbed start at most
  double perturbation = 1e-6;     // largest scaled component of the perturbed starts (+-1 and +-2 times it)
  double linearLimit = 1e-2;      // a start's series ends once it (or y_k) is farther than this from x* (scaled)
  bool orbit = true;              // fit the Fourier orbit
  // Strides from the settled point, both modes; converging iff rho (the last window's) <= periodicTolerance or
  // <= contraction * rhoFirst (scaled, Euclidean; cycle_score.hpp).
  int convergenceStrides = 30;
  int convergenceWindow = 6;
  double periodicTolerance = 0.05;
  double contraction = 0.3;
  // Tuning: no Ceres solve, nothing else: the convergenceStrides iterates, the local multipliers at the last one (step
  // stepFraction, central differences; jacobianPairs is not used) and the cycle score (cycle_score.hpp).
  bool quick = false;
  bool quickMultipliersWhenNotConverging = true;  // CycleScoreOptions::multipliersWhenNotConverging
  std::function<void(const std::string&)> progress;
};

struct CycleAnalysis {
  bool cycle = false;    // a periodic orbit was found (fixed point usable)
  bool stable = false;   // and every multiplier inside the unit circle (quick: and converging)
  std::string headline;  // the first line for people: stable or not, what it means for the robot, what to try
  std::string verdict;   // the details behind it (multipliers, residual, reproduction)
  bool quick = false;    // the quick analysis (then cycleScore is set)
  // From the settled point: strides iterated, the window, rhoFirst and rho (max d_k over the first and the last
  // window), converging (rho <= the tolerance or <= contraction * rhoFirst; false if a stride failed).
  int settledStrides = 0, convergenceWindow = 0;
  double settledRhoFirst = NAN, settledRhoMid = NAN, settledRho = NAN, periodicTolerance = NAN, contraction = NAN;
  bool converging = false;
  std::string settledFailure;  // why a stride from the settled point failed ("" if none did)
  double cycleScore = NAN;     // quick: max|lambda| if converging, else 1 + 0.25 log10(1 + rho / 0.01); NaN: none
  double speed = 0, settledSpeed = 0;
  double lateralSpeed = 0, yawRate = 0;  // the held steering command (TrotCycleOptions)
  bool stanceSection = false;  // a trot without flight, cut at the torso's apex in stance (trot_stride_map.hpp)
  std::vector<std::string> names;
  Eigen::VectorXd scale, start;
  FixedPointResult fixedPoint;
  FloquetResult floquet;
  double stepFraction = NAN, perturbation = NAN, linearLimit = NAN;  // the options used
  Eigen::VectorXd jacobianSteps;  // the finite-difference step of each coordinate (physical units)
  double floquetSeconds = 0;
  // The step check: J at h / 10, its max |lambda|, ||J_h - J_h/10||_F / ||J_h||_F of the scaled Jacobians.
  bool stepChecked = false, smooth = true;
  JacobianInfo jacobianInfo, jacobianInfoStepOver10;  // columns that crossed a jump (fixed_point.hpp)
  double maxMagnitudeStepOver10 = NAN, stepRelativeDifference = NAN;
  double residualScaled = NAN;             // r: Euclidean norm of S^-1 (P(x*) - x*)
  std::vector<double> reproduce;           // d_k, k = 1..reproduceStrides (fewer if a stride failed)
  std::string reproduceFailure;            // why a reproduction stride failed ("" if none did)
  Eigen::VectorXd spread;                  // largest |P^k(x*) - x*| per coordinate over those strides
  double band = 0, reproduceMax = 0;       // mean and max of d_k
  double reproduceBound = NAN;             // 2 max_k |S^-1 sum_{i<k} J^i r| + 1e-9 (stable only): the residual's drift
  bool reproduces = false;                 // stable and max d_k <= the bound
  std::vector<double> decay, decayLinear;  // mean e_k / e_0 and |J^k v| / |v|, k = 0..decayStrides (linear regime)
  double decayRateMeasured = NAN, decayRatePredicted = NAN;
  int decayStarts = 0;  // perturbed starts averaged (each ran at least decay.size() - 1 strides in the linear regime)
  OrbitFit orbit;
  double strideLength = NAN, dutyFactor = NAN;  // m per step (one stance + flight), stance fraction of a foot
  std::vector<StrideSample> orbitSamples;       // two steps from x* (plots)
  nlohmann::ordered_json toJson() const;
};

// The plain first line of a verdict: "stable: a push that changes the stride dies out by a factor x per
// stride ..." or "not a stable cycle: ...; try ...". No NaN is printed: what was not measured is left out.
std::string plainVerdict(const CycleAnalysis& a);

// Half-width of the multiplier plot's square axes: the unit circle and every multiplier in view,
// max(1.2, 1.1 max |lambda|).
double multiplierPlotHalfWidth(const FloquetResult& f);

// Throws nothing for a gait that falls: then cycle = false and the verdict says why.
CycleAnalysis analyseTrotCycle(const Model& model, const RobotConfig& config, const ControllerParams& params,
                               StanceMode mode, double speed, const CycleAnalysisOptions& options = {});

// Writes cycle.json, multipliers.csv/.png (unit circle), decay.csv/.png (return-map convergence), orbit.csv/.png
// (fitted orbit over the simulated one) into dir.
void writeCycleOutputs(const CycleAnalysis& a, const std::string& dir, bool plots = true);

}  // namespace gaittune::cycle
