// The fixed point x* = P(x*) of a stride map by Ceres (Levenberg-Marquardt on r(x) = S^-1 (P(x) - x)), the map's
// Jacobian by central differences, and its eigenvalues, the Floquet multipliers of the periodic orbit.
//
// Legend: S = diag(s) the coordinate scales (stride_map.hpp); y = S^-1 (x - x0) the scaled unknowns Ceres sees;
// J = dP/dx; the multipliers are the eigenvalues lambda of J (invariant under the diagonal scaling), |lambda| < 1
// for all of them is a stable orbit and max |lambda| its margin: a perturbation shrinks by about that factor per
// stride. Finite-difference step h_i = stepFraction * s_i: the simulated map is piecewise smooth (events fall on
// 1 ms steps), so h must be large against the jumps that event timing causes and small against the curvature.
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
  double stepFraction = 0.5;  // finite-difference step as a fraction of each coordinate's scale
  double tolerance = 1e-4;    // stop when the scaled residual's largest entry is below this
  std::function<void(int iteration, double cost, double seconds)> progress;  // after every Ceres iteration
};

struct FixedPointResult {
  bool ok = false;  // Ceres ended with a usable solution and every map evaluation on the way succeeded enough
  std::string message;
  Eigen::VectorXd x;                                           // x*
  Eigen::VectorXd residual;                                    // P(x*) - x* (physical units)
  double residualScaledMax = 0, residualScaledMaxInitial = 0;  // max_i |r_i| / s_i at x* and at the start
  double strideDuration = 0;                                   // s, at x*
  int iterations = 0, mapEvaluations = 0;
  double seconds = 0;
  std::string ceresSummary;  // Ceres' one-line report
};

FixedPointResult findFixedPoint(const StrideMap& map, const Eigen::VectorXd& x0, const FixedPointOptions& options = {});

// Central-difference Jacobian dP/dx at x (2 n map evaluations). False (with message) if an evaluation fails.
bool mapJacobian(const StrideMap& map, const Eigen::VectorXd& x, double stepFraction, Eigen::MatrixXd& J,
                 std::string* message = nullptr);
// The same with a step per coordinate (physical units).
bool mapJacobianSteps(const StrideMap& map, const Eigen::VectorXd& x, const Eigen::VectorXd& steps, Eigen::MatrixXd& J,
                      std::string* message = nullptr);

// Least-squares Jacobian from `pairs` random symmetric perturbations x +- d_k, d_k = stepFraction * S g_k with g_k
// standard normal (seeded): J minimises sum_k |P(x + d_k) - P(x - d_k) - 2 J d_k|^2. With pairs >> n the scatter of
// the piecewise-smooth map averages out (error ~ noise / sqrt(pairs)) where central differences see every jump.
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
FloquetResult floquetMultipliers(const StrideMap& map, const Eigen::VectorXd& xStar, double stepFraction = 0.5,
                                 int dominantComponents = 3, int pairs = 0);
// The multipliers of a given Jacobian J = dP/dx (physical units).
FloquetResult floquetFromJacobian(const StrideMap& map, Eigen::MatrixXd J, int dominantComponents = 3);

}  // namespace gaittune::cycle
