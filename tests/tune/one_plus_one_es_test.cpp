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

// The look-ahead (EsLookahead): the candidates passed before a call are that call's and, while the calls fail, the
// next ones in order; an accepted call is followed by a discard; and the search's calls and result are the same
// bits as without it.
TEST(OnePlusOneEs, LookAheadPassesTheCandidatesTheSearchThenAsksForAndLeavesItsPathAlone) {
  EsOptions o;
  o.maxCalls = 400;
  o.coordinates = 3;
  o.seed = 11;
  std::vector<std::pair<std::vector<double>, double>> plain, looked;
  const EsSummary a = minimiseOnePlusOneEs(CutoffObjective([&](const std::vector<double>& x, double c) {
                                             plain.emplace_back(x, c);
                                             return sphere(x);
                                           }),
                                           std::vector<double>(10, 0.9), o);
  struct Pass {
    int call;  // the number of f calls made when it was passed
    std::vector<std::vector<double>> candidates;
    double cutoff;
  };
  std::vector<Pass> passes;
  std::vector<int> discards;  // f calls made when discard came
  EsLookahead look;
  look.depth = 3;
  look.prefetch = [&](const std::vector<std::vector<double>>& c, double cutoff) {
    passes.push_back({static_cast<int>(looked.size()), c, cutoff});
  };
  look.discard = [&] { discards.push_back(static_cast<int>(looked.size())); };
  const EsSummary b = minimiseOnePlusOneEs(CutoffObjective([&](const std::vector<double>& x, double c) {
                                             looked.emplace_back(x, c);
                                             return sphere(x);
                                           }),
                                           std::vector<double>(10, 0.9), o, look);
  ASSERT_EQ(plain.size(), looked.size());
  for (size_t k = 0; k < plain.size(); ++k) {
    ASSERT_EQ(plain[k].first, looked[k].first) << "call " << k;
    ASSERT_EQ(plain[k].second, looked[k].second) << "call " << k;
  }
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.bestValue, b.bestValue);
  EXPECT_EQ(a.successes, b.successes);
  ASSERT_GT(a.successes, 10) << "the test needs accepted calls";
  EXPECT_EQ(static_cast<int>(discards.size()), b.successes);
  ASSERT_EQ(passes.size(), looked.size() - 1) << "one pass before every call after the start point";
  int checked = 0;
  for (const Pass& p : passes) {
    ASSERT_FALSE(p.candidates.empty());
    ASSERT_LE(p.candidates.size(), 4u);
    EXPECT_EQ(p.cutoff, looked[p.call].second);
    // Entry j is call p.call + j's candidate unless an accepted call came between (a discard at or after p.call + 1).
    for (size_t j = 0; j < p.candidates.size() && p.call + static_cast<int>(j) < static_cast<int>(looked.size()); ++j) {
      const bool acceptedBetween = std::any_of(discards.begin(), discards.end(),
                                               [&](int d) { return d > p.call && d <= p.call + static_cast<int>(j); });
      if (acceptedBetween) break;
      EXPECT_EQ(p.candidates[j], looked[p.call + j].first) << "pass before call " << p.call << ", entry " << j;
      ++checked;
    }
  }
  EXPECT_GT(checked, 2 * static_cast<int>(passes.size())) << "most passes name several calls that came";
  // The last passes stop at the budget.
  EXPECT_EQ(passes.back().candidates.size(), 1u);
}
