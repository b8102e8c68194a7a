#include "gaittune/tune/param_space.hpp"

#include <algorithm>
#include <cmath>

namespace gaittune::tune {

ParamSpace::ParamSpace(std::vector<TunedParam> params) : params_(std::move(params)) {}

double ParamSpace::toUnit(int i, double p) const {
  const TunedParam& t = params_[i];
  if (t.hi == t.lo) return 0;
  if (t.scale == Scale::Log) return std::log(p / t.lo) / std::log(t.hi / t.lo);
  return (p - t.lo) / (t.hi - t.lo);
}

double ParamSpace::fromUnit(int i, double u) const {
  const TunedParam& t = params_[i];
  // The bounds themselves exactly (exp(ln(hi/lo)) * lo is not always hi in floating point).
  if (!(u > 0)) return t.lo;
  if (!(u < 1)) return t.hi;
  const double p = t.scale == Scale::Log ? t.lo * std::exp(u * std::log(t.hi / t.lo)) : t.lo + u * (t.hi - t.lo);
  return std::clamp(p, t.lo, t.hi);
}

std::vector<double> ParamSpace::toUnit(const std::vector<double>& p) const {
  std::vector<double> u(p.size());
  for (size_t i = 0; i < p.size(); ++i) u[i] = toUnit(static_cast<int>(i), p[i]);
  return u;
}

std::vector<double> ParamSpace::fromUnit(const std::vector<double>& u) const {
  std::vector<double> p(u.size());
  for (size_t i = 0; i < u.size(); ++i) p[i] = fromUnit(static_cast<int>(i), u[i]);
  return p;
}

}  // namespace gaittune::tune
