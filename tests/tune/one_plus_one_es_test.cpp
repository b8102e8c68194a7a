// The (1+1)-ES: it finds the minimum of functions whose minimum is known, stays in the box, spends exactly its
// budget, follows the success rule, and repeats itself for a seed.
#include "gaittune/tune/one_plus_one_es.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using namespace gaittune::tune;

namespace {
// A shifted, scaled sphere in 10-D: minimum 0 at c.
double sphere(const std::vector<double>& x) {
  double s = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double c = 0.1 + 0.08 * static_cast<double>(i);
    s += (1 + static_cast<double>(i)) * (x[i] - c) * (x[i] - c);
  }
  return s;
}
}  // namespace

TEST(OnePlusOneEs, FindsTheMinimumOfAShiftedSphereAndStaysInTheBox) {
  EsOptions o;
  o.maxCalls = 3000;
  o.coordinates = 3;
  o.minStep = 1e-6;
  int calls = 0, outside = 0;
  auto f = [&](const std::vector<double>& x) {
    ++calls;
    for (double v : x) outside += v < 0 || v > 1;
    return sphere(x);
  };
  const EsSummary s = minimiseOnePlusOneEs(f, std::vector<double>(10, 0.9), o);
  EXPECT_EQ(calls, 3000);
  EXPECT_EQ(s.calls, 3000);
  EXPECT_EQ(outside, 0);
  EXPECT_LT(s.bestValue, 1e-6);
  EXPECT_DOUBLE_EQ(s.bestValue, sphere(s.best));
  for (size_t i = 0; i < s.best.size(); ++i) EXPECT_NEAR(s.best[i], 0.1 + 0.08 * static_cast<double>(i), 1e-3);
}

TEST(OnePlusOneEs, MinimumOnTheBoundIsReached) {
  // f = sum x: the minimum is the corner 0, which the clamped steps reach exactly.
  EsOptions o;
  o.maxCalls = 600;
  auto f = [](const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    return s;
  };
  const EsSummary s = minimiseOnePlusOneEs(f, std::vector<double>(4, 0.5), o);
  EXPECT_EQ(s.bestValue, 0.0);
}

TEST(OnePlusOneEs, SameSeedSamePathOtherSeedOtherPath) {
  auto path = [](std::uint64_t seed) {
    std::vector<std::vector<double>> seen;
    EsOptions o;
    o.maxCalls = 50;
    o.seed = seed;
    minimiseOnePlusOneEs(
        [&](const std::vector<double>& x) {
          seen.push_back(x);
          return sphere(x);
        },
        std::vector<double>(10, 0.5), o);
    return seen;
  };
  EXPECT_EQ(path(3), path(3));
  EXPECT_NE(path(3), path(4));
}

TEST(OnePlusOneEs, StepFollowsTheSuccessRuleAndPerturbsTheRequestedCoordinates) {
  // Every call a success (a flat function: ties are accepted): the step grows by `grow` per call to its ceiling;
  // every call a failure (only the start is finite): it shrinks by `shrink` to its floor. Each candidate differs
  // from the current point in at most `coordinates` coordinates.
  EsOptions o;
  o.maxCalls = 40;
  o.coordinates = 2;
  std::vector<double> last;
  int maxChanged = 0;
  const EsSummary flat = minimiseOnePlusOneEs(
      [&](const std::vector<double>& x) {
        if (!last.empty()) {
          int changed = 0;
          for (size_t i = 0; i < x.size(); ++i) changed += x[i] != last[i];
          maxChanged = std::max(maxChanged, changed);
        }
        last = x;
        return 1.0;
      },
      std::vector<double>(6, 0.5), o);
  EXPECT_EQ(flat.successes, 39);
  EXPECT_DOUBLE_EQ(flat.finalStep, o.maxStep);  // 0.04 * 1.2^39 is far above 0.3
  EXPECT_LE(maxChanged, 2);
  EXPECT_GE(maxChanged, 1);
  bool first = true;
  const EsSummary cliff = minimiseOnePlusOneEs(
      [&](const std::vector<double>&) {
        const double v = first ? 0.0 : NAN;  // NaN is never accepted
        first = false;
        return v;
      },
      std::vector<double>(6, 0.5), o);
  EXPECT_EQ(cliff.successes, 0);
  EXPECT_NEAR(cliff.finalStep, std::max(o.minStep, o.initialStep * std::pow(o.shrink, 39)), 1e-14);
  EXPECT_EQ(cliff.best, std::vector<double>(6, 0.5));
}

// Racing: the search passes its current value as the cutoff (+inf for the start), and an f that answers a worse
// candidate with any value above the cutoff, instead of the exact one, leaves every step of the path as it was.
TEST(OnePlusOneEs, CutoffIsTheCurrentValueAndABoundAboveItLeavesThePathUnchanged) {
  EsOptions o;
  o.maxCalls = 120;
  o.seed = 5;
  std::vector<std::vector<double>> exactPath, racedPath;
  const EsSummary exact = minimiseOnePlusOneEs(
      [&](const std::vector<double>& x) {
        exactPath.push_back(x);
        return sphere(x);
      },
      std::vector<double>(10, 0.5), o);
  // Each cutoff must be the value of the last kept candidate (the start's: +inf).
  double current = std::numeric_limits<double>::infinity();
  int bounded = 0, wrongCutoffs = 0;
  const EsSummary raced = minimiseOnePlusOneEs(
      CutoffObjective([&](const std::vector<double>& x, double cutoff) {
        racedPath.push_back(x);
        wrongCutoffs += cutoff != current;
        const double v = sphere(x);
        if (v > cutoff) {
          ++bounded;
          return cutoff + 1e-9 * (v - cutoff);  // a bound barely above the cutoff: still a rejection
        }
        current = v;
        return v;
      }),
      std::vector<double>(10, 0.5), o);
  EXPECT_EQ(racedPath, exactPath);
  EXPECT_EQ(raced.best, exact.best);
  EXPECT_EQ(raced.bestValue, exact.bestValue);
  EXPECT_EQ(raced.successes, exact.successes);
  EXPECT_EQ(wrongCutoffs, 0);
  EXPECT_GT(bounded, 40) << "most candidates are rejected on a sphere: the bound must have been used";
}
