#include "gaittune/tune/one_plus_one_es.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "gaittune/common/splitmix.hpp"

namespace gaittune::tune {

namespace {
struct Stream {
  SplitMix64 rng;
  double uniform() { return rng.unit(); }  // [0, 1)
  double gaussian() {
    // Box-Muller; 1 - u is in (0, 1], so the log is finite.
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
  }
};
}  // namespace

EsSummary minimiseOnePlusOneEs(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                               const EsOptions& o) {
  return minimiseOnePlusOneEs(CutoffObjective([&f](const std::vector<double>& x, double) { return f(x); }),
                              std::move(x0), o);
}

EsSummary minimiseOnePlusOneEs(const CutoffObjective& f, std::vector<double> x0, const EsOptions& o) {
  return minimiseOnePlusOneEs(f, std::move(x0), o, EsLookahead{});
}

namespace {
// The search's random state between calls: what a candidate is drawn from.
struct Walk {
  Stream rng;
  double step;
  // The next candidate from `best` (k distinct coordinates, the first k of a partial Fisher-Yates shuffle, each
  // moved by a Gaussian step), advancing the stream.
  void draw(const std::vector<double>& best, int k, std::vector<int>& order, std::vector<double>& candidate) {
    const int n = static_cast<int>(best.size());
    std::iota(order.begin(), order.end(), 0);
    for (int i = 0; i < k; ++i) std::swap(order[i], order[i + static_cast<int>(rng.uniform() * (n - i))]);
    candidate = best;
    for (int i = 0; i < k; ++i) {
      double& c = candidate[order[i]];
      c = std::clamp(c + step * rng.gaussian(), 0.0, 1.0);
    }
  }
};
}  // namespace

EsSummary minimiseOnePlusOneEs(const CutoffObjective& f, std::vector<double> x0, const EsOptions& o,
                               const EsLookahead& look) {
  const int n = static_cast<int>(x0.size());
  for (double& v : x0) v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.5;
  EsSummary s;
  s.best = x0;
  s.finalStep = std::clamp(o.initialStep, o.minStep, o.maxStep);
  if (o.maxCalls < 1 || n == 0) return s;
  s.bestValue = f(s.best, std::numeric_limits<double>::infinity());
  s.calls = 1;
  Walk walk{Stream{{o.seed * 0x2545f4914f6cdd1dULL + 0x6a09e667f3bcc909ULL}}, s.finalStep};
  const int k = std::clamp(o.coordinates, 1, n);
  std::vector<int> order(n);
  std::vector<double> candidate(n);
  std::vector<std::vector<double>> ahead;
  while (s.calls < o.maxCalls) {
    if (look.depth > 0 && look.prefetch) {
      // This call's candidate and the reject path after it, from a copy of the walk (the real one draws the same).
      Walk w = walk;
      const int m = std::min(look.depth + 1, o.maxCalls - s.calls);
      ahead.resize(m);
      for (int j = 0; j < m; ++j) {
        w.draw(s.best, k, order, ahead[j]);
        w.step = std::max(o.minStep, w.step * o.shrink);
      }
      look.prefetch(ahead, s.bestValue);
    }
    walk.draw(s.best, k, order, candidate);
    const double value = f(candidate, s.bestValue);
    ++s.calls;
    if (value <= s.bestValue) {  // NaN compares false: a failed call is a failure
      s.best = candidate;
      s.bestValue = value;
      ++s.successes;
      walk.step = std::min(o.maxStep, walk.step * o.grow);
      if (look.discard) look.discard();
    } else {
      walk.step = std::max(o.minStep, walk.step * o.shrink);
    }
    s.finalStep = walk.step;
  }
  return s;
}

}  // namespace gaittune::tune
