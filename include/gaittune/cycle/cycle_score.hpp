// The tuning's cycle score (objective limit_cycle, constraint max_multiplier; docs/cycle.md "As a tuning
// objective"): iterate the stride map N strides from a start, decide whether the iterates converge to a period-1
// cycle, and score it: the local max |lambda| at the last iterate if converging, else a value > 1 that grows with
// the stride-to-stride distance.
//
// Legend: x_0 the start (the settled TOF point), x_{k+1} = P(x_k), S = diag(s) the scales, d_k =
// |S^-1 (x_k - x_{k-1})| (Euclidean), k = 1..N; W the window; rhoFirst = max of d_1..d_W, rho = max of
// d_{N-W+1}..d_N (the last W strides), rhoMid the same over the middle W; converging iff rho <= periodicTolerance
// (already periodic) or each half contracts, rhoMid <= sqrt(contraction) rhoFirst and rho <= sqrt(contraction)
// rhoMid (still approaching, but contracting) and, if rho is still above the tolerance, then reaches it within
// maxStrides strides, iterated (N - W)/2 at a time, each stretch contracting rho by at least `stall` (rhoMid and rho
// become the window before and the last window; N the strides done); J the local Jacobian at x_N (central
// differences, step stepFraction * s, jump-aware: fixed_point.hpp), lambda its eigenvalues. Score = max |lambda|
// if converging, 1 + 0.25 log10(1 + rho / 0.01) if not (rho of the last window).
//
// Why: a chaotic trot (iterated from the settled point the stride map wanders in a band of several scaled units)
// sits at an arbitrary point of its band, where the local max |lambda| is an erratic number, sometimes < 1 by
// chance; its max over W strides stays about the same however long it is iterated, so it fails both tests. A stable
// cycle need not have converged after the settling run: the settling simulation runs the control grid freely, not
// restarted at every TOF as the stride map does, so it settles on a slightly different orbit, a few scaled units
// from x*. Iterated by the map itself it contracts: with max |lambda| <= 0.95 the last window's distances are
// 0.95^(N - W) = 0.29 (N = 30, W = 6) of the first's or less (0.54 per half), so contraction = 0.3 accepts it, and x_N
// is close enough to x* for its local max |lambda| to be the cycle's margin. Iterates that approach an invariant
// circle around an unstable x* (a complex pair just outside the unit circle) contract too while far from it, then
// stall at its size: hence the further strides (cycle_score.cpp). The non-converging score never satisfies
// max_multiplier <= 1 and still ranks less chaotic trots better (a slope for the optimiser).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "gaittune/cycle/fixed_point.hpp"
#include "gaittune/cycle/stride_map.hpp"

namespace gaittune::cycle {

struct CycleScoreOptions {
  int strides = 30;                 // N
  int window = 6;                   // W (clamped to N)
  double periodicTolerance = 0.05;  // converging if rho <= this (scaled, Euclidean) ...
  double contraction = 0.3;         // ... or if rho <= contraction * rhoFirst
  int maxStrides = 120;             // contracting but rho above the tolerance: iterate on, up to this many in all,
  double stall = 0.95;              // while each (N - W)/2 strides contract rho by at least this factor
  double stepFraction = 1e-3;       // the Jacobian's step (fraction of each scale)
  // The multipliers at the last iterate also when the iterates do not converge (the score does not use them
  // then: it is the band's). The tuning's scorer skips them: most candidates of a search from a falling start do not
  // converge, and their Jacobian (2 n strides) was most of their evaluation (docs/throughput.md).
  bool multipliersWhenNotConverging = true;
};

// N strides from x_0: rhoFirst, rho, converging, x_N (fewer strides and a failure message if one fails; the windows
// then cover the strides done, converging is false).
struct StrideIterates {
  int strides = 0;                                 // strides done
  int window = 0;                                  // W used (min(W, strides done))
  double rhoFirst = NAN, rhoMid = NAN, rho = NAN;  // max d_k over the first and the last window (NaN if no stride)
  bool converging = false;
  Eigen::VectorXd last;  // x_N (the last iterate reached)
  std::string failure;   // why a stride failed ("" if none did)
};
StrideIterates iterateStrides(const StrideMap& map, const Eigen::VectorXd& x0, const CycleScoreOptions& options = {});

// The score from converging, rho (the last window's) and the local max |lambda| (a NaN input where it is used gives
// NaN).
double cycleScore(bool converging, double rho, double maxMagnitude);

struct CycleScore {
  bool ok = false;            // every stride and the Jacobian succeeded
  std::string message;        // why not ok
  StrideIterates iterates;    // from x_0; the Jacobian is at iterates.last
  Eigen::VectorXd residual;   // P(x_N) - x_N (physical units; one more stride, not counted in rho)
  double strideDuration = 0;  // s, of that stride
  FloquetResult floquet;      // at x_N
  JacobianInfo jacobianInfo;  // its columns across jumps
  double score = NAN;         // cycleScore(converging, rho, floquet.maxMagnitude); NaN if not ok
};

CycleScore quickCycleScore(const StrideMap& map, const Eigen::VectorXd& x0, const CycleScoreOptions& options = {});

}  // namespace gaittune::cycle
