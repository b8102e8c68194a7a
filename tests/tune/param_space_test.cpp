// Unit-box scaling: linear and log maps round-trip, hit the bounds at 0 and 1, and put the box centre at the
// arithmetic (linear) or geometric (log) mean of the bounds.
#include "gaittune/tune/param_space.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gaittune::tune {
namespace {

ParamSpace space() {
  return ParamSpace({{"stance.k_roll", 900, 100, 5000, Scale::Log},
                     {"step.k_vx", 0.1, 0.0, 0.3, Scale::Linear},
                     {"gait.stance_time", 0.3, 0.08, 0.6, Scale::Log}});
}

TEST(ParamSpace, EndpointsAndCentres) {
  const ParamSpace s = space();
  EXPECT_EQ(s.fromUnit(0, 0.0), 100.0);
  EXPECT_EQ(s.fromUnit(0, 1.0), 5000.0);
  EXPECT_NEAR(s.fromUnit(0, 0.5), std::sqrt(100.0 * 5000.0), 1e-9);  // geometric mean
  EXPECT_NEAR(s.fromUnit(1, 0.5), 0.15, 1e-15);                      // arithmetic mean
  EXPECT_NEAR(s.fromUnit(2, 0.5), std::sqrt(0.08 * 0.6), 1e-15);
  // Outside the box is clamped to it.
  EXPECT_EQ(s.fromUnit(0, -0.2), 100.0);
  EXPECT_EQ(s.fromUnit(1, 1.7), 0.3);
}

TEST(ParamSpace, RoundTripsLogAndLinear) {
  const ParamSpace s = space();
  for (double u = 0; u <= 1.0; u += 1.0 / 64)
    for (int i = 0; i < s.size(); ++i) {
      const double p = s.fromUnit(i, u);
      EXPECT_GE(p, s.params()[i].lo);
      EXPECT_LE(p, s.params()[i].hi);
      EXPECT_NEAR(s.toUnit(i, p), u, 1e-13) << "parameter " << i << " u " << u;
    }
  const std::vector<double> phys = {1234.5, 0.2, 0.17};
  const std::vector<double> back = s.fromUnit(s.toUnit(phys));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], phys[i], 1e-12 * phys[i]);
}

TEST(ParamSpace, LogSpacingIsUniformInRatio) {
  // Equal unit steps multiply a log parameter by the same factor (hi/lo)^(1/k).
  const ParamSpace s = space();
  const double r = std::pow(5000.0 / 100.0, 0.25);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.fromUnit(0, (k + 1) / 4.0) / s.fromUnit(0, k / 4.0), r, 1e-12);
}

}  // namespace
}  // namespace gaittune::tune
