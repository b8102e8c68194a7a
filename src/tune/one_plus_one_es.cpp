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
  const int n = static_cast<int>(x0.size());
  for (double& v : x0) v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.5;
  EsSummary s;
  s.best = x0;
  s.finalStep = std::clamp(o.initialStep, o.minStep, o.maxStep);
  if (o.maxCalls < 1 || n == 0) return s;
  s.bestValue = f(s.best, std::numeric_limits<double>::infinity());
  s.calls = 1;
  Stream rng{{o.seed * 0x2545f4914f6cdd1dULL + 0x6a09e667f3bcc909ULL}};
  const int k = std::clamp(o.coordinates, 1, n);
  std::vector<int> order(n);
  std::vector<double> candidate(n);
  while (s.calls < o.maxCalls) {
    // k distinct coordinates: the first k of a partial Fisher-Yates shuffle.
    std::iota(order.begin(), order.end(), 0);
    for (int i = 0; i < k; ++i) std::swap(order[i], order[i + static_cast<int>(rng.uniform() * (n - i))]);
    candidate = s.best;
    for (int i = 0; i < k; ++i) {
      double& c = candidate[order[i]];
      c = std::clamp(c + s.finalStep * rng.gaussian(), 0.0, 1.0);
    }
    const double value = f(candidate, s.bestValue);
    ++s.calls;
    if (value <= s.bestValue) {  // NaN compares false: a failed call is a failure
      s.best = candidate;
      s.bestValue = value;
      ++s.successes;
      s.finalStep = std::min(o.maxStep, s.finalStep * o.grow);
    } else {
      s.finalStep = std::max(o.minStep, s.finalStep * o.shrink);
    }
  }
  return s;
}

}  // namespace gaittune::tune
