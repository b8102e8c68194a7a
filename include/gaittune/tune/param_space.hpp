// The unit box NLopt searches: each tuned parameter p in [lo, hi] maps to u in [0, 1], linearly
// (u = (p - lo) / (hi - lo)) or logarithmically (u = ln(p / lo) / ln(hi / lo), lo > 0), so the optimiser's steps
// and tolerances mean the same for a gain of 1e4 and a time of 0.05 s.
#pragma once

#include <vector>

#include "gaittune/tune/problem.hpp"

namespace gaittune::tune {

class ParamSpace {
 public:
  explicit ParamSpace(std::vector<TunedParam> params);
  int size() const { return static_cast<int>(params_.size()); }
  const std::vector<TunedParam>& params() const { return params_; }

  // Physical -> unit box and back. fromUnit clamps u to [0, 1] first and the result to [lo, hi] (round-off of the
  // exponential never leaves the box).
  double toUnit(int i, double p) const;
  double fromUnit(int i, double u) const;
  std::vector<double> toUnit(const std::vector<double>& p) const;
  std::vector<double> fromUnit(const std::vector<double>& u) const;

 private:
  std::vector<TunedParam> params_;
};

}  // namespace gaittune::tune
