// The tuning hook's cycle score (objective limit_cycle, constraint max_multiplier; docs/cycle.md "As a tuning
// objective"): iterate the stride map a few strides from a start, decide whether the start has converged to a
// period-1 cycle, and score it: the local max |lambda| at the last iterate if periodic, else a value > 1 that grows
// with the stride-to-stride distance.
//
// Legend: x_0 the start (the settled TOF point), x_{k+1} = P(x_k), S = diag(s) the scales; rho = max over
// k = 0..N-1 of |S^-1 (x_{k+1} - x_k)| (Euclidean) over N strides; periodic: rho <= periodicTolerance; J the local
// Jacobian at x_N (central differences, step stepFraction * s, jump-aware: fixed_point.hpp), lambda its
// eigenvalues. Score = max |lambda| if periodic, 1 + 0.25 log10(1 + rho / 0.01) if not.
//
// Why: a trot that has not converged after the settling run (all our trots: iterated from the settled point the
// stride map wanders chaotically in a band, rho 1..50) sits at an arbitrary point of its band, where the local
// max |lambda| is an erratic number (0.8 .. 4000 measured), sometimes < 1 by chance. Only at a converged point
// (rho tiny) is it the cycle's margin. The non-periodic score never satisfies max_multiplier <= 1 and still
// ranks less chaotic trots better (a slope for the optimiser).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "gaittune/cycle/fixed_point.hpp"
#include "gaittune/cycle/stride_map.hpp"

namespace gaittune::cycle {

struct CycleScoreOptions {
  int strides = 6;                  // N
  double periodicTolerance = 0.05;  // periodic iff rho <= this (scaled, Euclidean)
  double stepFraction = 1e-3;       // the Jacobian's step (fraction of each scale)
};

// N strides from x_0: rho, periodic, x_N (fewer strides and a failure message if one fails; rho then covers the
// strides done, periodic is false).
struct StrideIterates {
  int strides = 0;   // strides done
  double rho = NAN;  // max stride-to-stride scaled distance over them (NaN if none)
  bool periodic = false;
  Eigen::VectorXd last;  // x_N (the last iterate reached)
  std::string failure;   // why a stride failed ("" if none did)
};
StrideIterates iterateStrides(const StrideMap& map, const Eigen::VectorXd& x0, int strides, double periodicTolerance);

// The score from rho and the local max |lambda| (a NaN input where it is used gives NaN).
double cycleScore(bool periodic, double rho, double maxMagnitude);

struct CycleScore {
  bool ok = false;            // every stride and the Jacobian succeeded
  std::string message;        // why not ok
  StrideIterates iterates;    // from x_0; the Jacobian is at iterates.last
  Eigen::VectorXd residual;   // P(x_N) - x_N (physical units; one more stride, not counted in rho)
  double strideDuration = 0;  // s, of that stride
  FloquetResult floquet;      // at x_N
  JacobianInfo jacobianInfo;  // its columns across jumps
  double score = NAN;         // cycleScore(periodic, rho, floquet.maxMagnitude); NaN if not ok
};

CycleScore quickCycleScore(const StrideMap& map, const Eigen::VectorXd& x0, const CycleScoreOptions& options = {});

}  // namespace gaittune::cycle
