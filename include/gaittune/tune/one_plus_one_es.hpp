// A (1+1) evolution strategy on the unit box: gaittune's own search beside NLopt's (optimizer.algorithm
// ES_ONE_PLUS_ONE). Each call perturbs a few coordinates of the current point by a Gaussian step, keeps the
// candidate when it is no worse (ties accepted, so the search drifts across flat regions), and adapts the step
// by the success rule in its per-call form (Kern et al. 2004, "Learning probability distributions in continuous
// evolutionary algorithms", Sec. 3.1: x grow on success, x shrink on failure; with 1.2 and 0.95 the step holds
// still at a success rate of ln(1/0.95) / ln(1.2 / 0.95) = 0.22, Rechenberg's one fifth).
//
// Why it is here: the trot's objective is piecewise (a cycle score that jumps above 1 when the strides stop
// converging, fall penalties), and the stable cycles at 3.6 m/s have small basins (problems/README.md, "The default
// search"). NLopt's local algorithms build simplices or models from a few points and stall on such plateaus and
// cliffs; its global ones (CRS2, ISRES, ESCH, DIRECT) spend their budget spread over the box. No Debian package
// carries an ES or CMA-ES library for C++. A few coordinates at a time keeps each probe near the last success, where
// the basin is.
//
// Determinism: the random draws come from a splitmix64 stream seeded by EsOptions::seed, and the Gaussian from
// Box-Muller on it, so a seed gives the same path on every platform and a resumed study (whose stored calls
// return their stored values) follows the same path as an uninterrupted one.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace gaittune::tune {

// Its name in optimizer.algorithm.
inline constexpr const char* kOnePlusOneEs = "ES_ONE_PLUS_ONE";

struct EsOptions {
  int maxCalls = 100;         // objective calls, the first (the start point) included
  double initialStep = 0.04;  // standard deviation of a coordinate's step, in units of the box
  double minStep = 0.005;     // floor and ceiling of the adapted step
  double maxStep = 0.3;
  double grow = 1.2;     // step factor after a success
  double shrink = 0.95;  // after a failure
  int coordinates = 5;   // coordinates perturbed per call (all when >= the dimension)
  std::uint64_t seed = 1;
};

struct EsSummary {
  std::vector<double> best;  // the current point at the end (the best, since ties and successes replace it)
  double bestValue = 0;
  int calls = 0, successes = 0;
  double finalStep = 0;
};

// Minimises f over [0, 1]^n from x0 (clamped into the box). f may throw to stop the search: the exception
// propagates, and what f saw so far is all there is (the tuner keeps its own best through its callback).
EsSummary minimiseOnePlusOneEs(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                               const EsOptions& options);

// The same search with the current best passed to f as a cutoff (+inf for the start point): a candidate is kept
// only if its value is <= the cutoff, so f may stop early and return any value > cutoff once it knows the exact
// value would be above it (racing: the tuner stops an evaluation's runs when their sum already exceeds the
// best). The path is the one of the exact f: every comparison the search makes comes out the same.
using CutoffObjective = std::function<double(const std::vector<double>& x, double cutoff)>;
EsSummary minimiseOnePlusOneEs(const CutoffObjective& f, std::vector<double> x0, const EsOptions& options);

// Look-ahead for evaluating calls in parallel: a failure changes only the step (by the known factor shrink) and the
// draws come from the stream whatever the outcome, so the candidates of the next calls are known in advance as long
// as the pending ones fail (the reject path; an accepted call is the exception, about 1 in 40 in the tuning
// searches). Before each call the search passes `prefetch` that call's candidate followed by up to `depth` further
// ones of the reject path, all with the current cutoff, so that they can be evaluated meanwhile; after an accepted
// call it calls `discard` (the passed candidates after it will not be asked for). f is still called for every
// candidate in order, and the path is the one without look-ahead.
struct EsLookahead {
  int depth = 0;
  std::function<void(const std::vector<std::vector<double>>& candidates, double cutoff)> prefetch;
  std::function<void()> discard;
};
EsSummary minimiseOnePlusOneEs(const CutoffObjective& f, std::vector<double> x0, const EsOptions& options,
                               const EsLookahead& lookahead);

}  // namespace gaittune::tune
