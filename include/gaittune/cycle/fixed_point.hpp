// The fixed point x* = P(x*) of a stride map by Ceres (Levenberg-Marquardt on r(x) = S^-1 (P(x) - x)), the map's
// Jacobian by central differences, and its eigenvalues, the Floquet multipliers of the periodic orbit.
//
// Legend: S = diag(s) the coordinate scales (stride_map.hpp); y = S^-1 (x - x0) the scaled unknowns Ceres sees;
// J = dP/dx; the multipliers are the eigenvalues lambda of J (invariant under the diagonal scaling), |lambda| < 1
// for all of them is a stable orbit and max |lambda| its margin: a perturbation shrinks by about that factor per
// stride. Finite-difference step h_i = stepFraction * s_i, default 1e-3: the simulated map is deterministic and
// locally smooth (event times are interpolated), while steps of 0.01 s_i and more cross nonlinearities (actuator
// rate-limit saturation) and give a secant slope, not the local J (docs/cycle.md); between the jumps
// that events moving across 1 ms control ticks cause, which mapJacobianSteps detects and steps around.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gaittune/cycle/stride_map.hpp"

namespace gaittune::cycle {

struct FixedPointOptions {
  int maxIterations = 15;
  double stepFraction = 1e-3;  // finite-difference step as a fraction of each coordinate's scale
  // A first solve with a secant Jacobian over steps of this fraction (0: none), until the scaled residual's norm is
  // below coarseStopBelow; then the solve with stepFraction from its result (findFixedPoint explains why).
  double coarseStepFraction = 0.5;
  double coarseStopBelow = 1e-4;
  double stopBelow = 1e-9;  // the fine solve stops once the scaled residual's norm is below this
  double tolerance = 1e-4;  // "converged" when the scaled residual's largest entry is below this
  std::function<void(int iteration, double cost, double seconds)> progress;  // after every Ceres iteration
};

struct FixedPointResult {
  bool ok = false;  // Ceres ended with a usable solution and every map evaluation on the way succeeded enough
  std::string message;
  Eigen::VectorXd x;                                             // x*
  Eigen::VectorXd residual;                                      // P(x*) - x* (physical units)
  double residualScaledMax = 0, residualScaledMaxInitial = 0;    // max_i |r_i| / s_i at x* and at the start
  double strideDuration = 0;                                     // s, at x*
  int iterations = 0, coarseIterations = 0, mapEvaluations = 0;  // iterations: both solves
  double seconds = 0;
  std::string ceresSummary;  // Ceres' one-line report
};

FixedPointResult findFixedPoint(const StrideMap& map, const Eigen::VectorXd& x0, const FixedPointOptions& options = {});

// How a Jacobian's columns were obtained: columns whose forward and backward differences disagreed (a jump
// within the step on one side) were retried at h / 10 (`shrunk` counts the retries) and, if still disagreeing at
// h / 100, taken one-sided from the side without the jump (`oneSided`).
struct JacobianInfo {
  int shrunk = 0, oneSided = 0;
};

// Central-difference Jacobian dP/dx at x (2 n + 1 map evaluations, more for columns that cross a jump: the
// simulated P is smooth between jumps of O(0.5 s) where an event moves across a 1 ms control tick). False (with
// message) if an evaluation fails. detectJumps = false: plain central differences (a secant over the step).
bool mapJacobian(const StrideMap& map, const Eigen::VectorXd& x, double stepFraction, Eigen::MatrixXd& J,
                 std::string* message = nullptr, JacobianInfo* info = nullptr, bool detectJumps = true);
// The same with a step per coordinate (physical units).
bool mapJacobianSteps(const StrideMap& map, const Eigen::VectorXd& x, const Eigen::VectorXd& steps, Eigen::MatrixXd& J,
                      std::string* message = nullptr, JacobianInfo* info = nullptr, bool detectJumps = true);

// Least-squares Jacobian from `pairs` random symmetric perturbations x +- d_k, d_k = stepFraction * S g_k with g_k
// standard normal (seeded): J minimises sum_k |P(x + d_k) - P(x - d_k) - 2 J d_k|^2. With pairs >> n the scatter of
// the map's curvature over the sampled region averages (a secant fit, not the local J; kept as a diagnostic).
bool mapJacobianRegression(const StrideMap& map, const Eigen::VectorXd& x, double stepFraction, int pairs,
                           std::uint64_t seed, Eigen::MatrixXd& J, std::string* message = nullptr);

struct Multiplier {
  std::complex<double> value;
  double magnitude = 0;
  // The largest components of its eigenvector in scaled coordinates (|component| normalised to the largest = 1).
  std::vector<std::pair<std::string, double>> dominant;
};

struct FloquetResult {
  bool ok = false;
  std::string message;
  Eigen::MatrixXd J;                    // dP/dx (physical units)
  std::vector<Multiplier> multipliers;  // by decreasing magnitude
  double maxMagnitude = 0;
};

// pairs > 0: the regression Jacobian with that many pairs (seed 1); 0: central differences.
FloquetResult floquetMultipliers(const StrideMap& map, const Eigen::VectorXd& xStar, double stepFraction = 1e-3,
                                 int dominantComponents = 3, int pairs = 0);
// The multipliers of a given Jacobian J = dP/dx (physical units).
FloquetResult floquetFromJacobian(const StrideMap& map, Eigen::MatrixXd J, int dominantComponents = 3);

}  // namespace gaittune::cycle
