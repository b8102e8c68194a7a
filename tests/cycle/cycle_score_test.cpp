// The tuning hook's cycle score (cycle_score.hpp) on maps with known answers: a start that has converged to a stable
// period-1 cycle scores the cycle's largest multiplier (the damped hopper's closed form); a start that has not
// converged, and every point of a chaotic map (the logistic map at r = 4, whose local |f'| is < 1 on part of its
// band), score 1 + 0.25 log10(1 + rho / 0.01) > 1; an unstable fixed point scores its multiplier (> 1); a stride
// that fails scores NaN.
#include "gaittune/cycle/cycle_score.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "cycle/test_maps.hpp"

using namespace gaittune::cycle;
using gaittune::cycle::testmaps::AffineMap;
using gaittune::cycle::testmaps::HopperMap;

namespace {

// The non-periodic score as the tuning docs define it (problems/README.md).
double bandScore(double rho) { return 1 + 0.25 * std::log10(1 + rho / 0.01); }

// rho over n strides from x, iterated here (max of |S^-1 (x_{k+1} - x_k)|).
double rhoOf(const StrideMap& map, Eigen::VectorXd x, int n) {
  double rho = 0;
  for (int k = 0; k < n; ++k) {
    const StrideStep st = map.apply(x);
    EXPECT_TRUE(st.ok);
    rho = std::max(rho, (st.x - x).cwiseQuotient(map.scale()).norm());
    x = st.x;
  }
  return rho;
}

// x -> r x (1 - x) on [0, 1], r = 4: chaotic; f'(x) = r (1 - 2 x), |f'| < 1 for x in (3/8, 5/8).
class LogisticMap final : public StrideMap {
 public:
  double r = 4;
  int dimension() const override { return 1; }
  std::vector<std::string> names() const override { return {"x"}; }
  Eigen::VectorXd scale() const override { return Eigen::VectorXd::Constant(1, 0.1); }
  StrideStep apply(const Eigen::VectorXd& x) const override {
    StrideStep s;
    s.ok = true;
    s.x = Eigen::VectorXd::Constant(1, r * x[0] * (1 - x[0]));
    s.duration = 1;
    return s;
  }
};

struct HopperClosedForm {
  double hStar, e, rho;
  explicit HopperClosedForm(const HopperMap& m) {
    const double w = std::sqrt(m.k / m.m), wd = w * std::sqrt(1 - m.zeta * m.zeta);
    e = std::exp(-m.zeta * w * M_PI / wd);
    const double vStar = m.dv / (1 - e);
    hStar = m.L0 + vStar * vStar / (2 * m.g);
    rho = std::exp(-m.beta * M_PI / wd);
  }
};

}  // namespace

TEST(CycleScore, ConvergedStableCycleScoresItsLargestMultiplier) {
  const HopperMap map;
  const HopperClosedForm cf(map);
  ASSERT_LT(std::max(cf.e, cf.rho), 1.0);
  // The closed-form fixed point: the simulated map's differs from it only by the integration error.
  const CycleScore cs = quickCycleScore(map, Eigen::Vector2d(cf.hStar, map.ut));
  ASSERT_TRUE(cs.ok) << cs.message;
  EXPECT_EQ(cs.iterates.strides, CycleScoreOptions{}.strides);
  EXPECT_LT(cs.iterates.rho, 0.05);
  EXPECT_TRUE(cs.iterates.periodic);
  EXPECT_NEAR(cs.score, std::max(cf.e, cf.rho), 2e-4);
  EXPECT_EQ(cs.score, cs.floquet.maxMagnitude);
  EXPECT_LT(cs.score, 1.0);
}

TEST(CycleScore, UnconvergedStartOfAStableCycleScoresAboveOneByTheBandFormula) {
  const HopperMap map;
  const HopperClosedForm cf(map);
  // 5 cm above the apex height: the first stride moves h by (1 - e) 5 cm, far more than the tolerance.
  const Eigen::Vector2d x0(cf.hStar + 0.05, map.ut);
  const CycleScore cs = quickCycleScore(map, x0);
  ASSERT_TRUE(cs.ok) << cs.message;
  const double rho = rhoOf(map, x0, 6);
  EXPECT_NEAR(cs.iterates.rho, rho, 1e-12 * rho);
  EXPECT_NEAR(rho, (1 - cf.e) * 0.05 / 0.01, 0.02 * rho);
  EXPECT_FALSE(cs.iterates.periodic);
  // The local multipliers still say "stable", the score does not pretend the start is on the cycle.
  EXPECT_LT(cs.floquet.maxMagnitude, 1.0);
  EXPECT_GT(cs.score, 1.0);
  EXPECT_NEAR(cs.score, bandScore(rho), 1e-12);
  // A looser tolerance accepts the same start: then the score is the local max |lambda|.
  CycleScoreOptions loose;
  loose.periodicTolerance = 2 * rho;
  const CycleScore cl = quickCycleScore(map, x0, loose);
  ASSERT_TRUE(cl.ok) << cl.message;
  EXPECT_TRUE(cl.iterates.periodic);
  EXPECT_EQ(cl.score, cl.floquet.maxMagnitude);
}

TEST(CycleScore, ChaoticMapNeverScoresBelowOneWhereTheLocalMultiplierDoes) {
  const LogisticMap map;
  int locallyContracting = 0;
  for (int i = 0; i < 60; ++i) {
    const double x0 = 0.013 + 0.0161 * i;  // in (0, 1), avoiding the fixed point 3/4 and the orbit of 0
    const CycleScore cs = quickCycleScore(map, Eigen::VectorXd::Constant(1, x0));
    ASSERT_TRUE(cs.ok) << cs.message;
    EXPECT_FALSE(cs.iterates.periodic) << "x0 " << x0;
    EXPECT_GT(cs.score, 1.0) << "x0 " << x0;
    EXPECT_NEAR(cs.score, bandScore(rhoOf(map, Eigen::VectorXd::Constant(1, x0), 6)), 1e-12);
    // The local multiplier at the last iterate is f' there (central differences are exact on a quadratic).
    const double xN = cs.iterates.last[0];
    EXPECT_NEAR(cs.floquet.maxMagnitude, std::abs(4 * (1 - 2 * xN)), 1e-9);
    locallyContracting += cs.floquet.maxMagnitude < 1;
  }
  // Some last iterates lie where |f'| < 1: max |lambda| alone would have called those chaotic points stable.
  EXPECT_GT(locallyContracting, 0);
}

TEST(CycleScore, UnstableFixedPointScoresItsMultiplier) {
  const LogisticMap map;
  // x* = 3/4 (exact in binary; P(x*) = x* bit for bit), f'(x*) = -2.
  const CycleScore cs = quickCycleScore(map, Eigen::VectorXd::Constant(1, 0.75));
  ASSERT_TRUE(cs.ok) << cs.message;
  EXPECT_EQ(cs.iterates.rho, 0.0);
  EXPECT_TRUE(cs.iterates.periodic);
  EXPECT_NEAR(cs.score, 2.0, 1e-9);

  AffineMap affine;  // a saddle: eigenvalues 1.5 and 0.2
  affine.A = Eigen::Matrix2d{{1.5, 0.3}, {0, 0.2}};
  affine.c = Eigen::Vector2d(0.4, -0.1);
  const CycleScore ca = quickCycleScore(affine, affine.c);
  ASSERT_TRUE(ca.ok) << ca.message;
  EXPECT_TRUE(ca.iterates.periodic);
  EXPECT_NEAR(ca.score, 1.5, 1e-9);
}

TEST(CycleScore, FormulaAndFailures) {
  EXPECT_EQ(cycleScore(true, 0.01, 0.7), 0.7);
  double previous = 1;
  for (double rho : {1e-9, 0.051, 0.5, 1.0, 10.0, 50.0}) {
    const double s = cycleScore(false, rho, 0.3);
    EXPECT_GT(s, previous) << rho;  // > 1 and increasing in rho
    EXPECT_DOUBLE_EQ(s, bandScore(rho));
    previous = s;
  }
  EXPECT_NEAR(cycleScore(false, 0.09, 0.3), 1.25, 1e-12);  // log10(10) = 1
  EXPECT_TRUE(std::isnan(cycleScore(false, NAN, 0.3)));
  EXPECT_TRUE(std::isnan(cycleScore(true, 0.0, NAN)));

  const HopperMap map;
  const CycleScore cs = quickCycleScore(map, Eigen::Vector2d(0.5, 2.0));  // below the leg: no stride
  EXPECT_FALSE(cs.ok);
  EXPECT_TRUE(std::isnan(cs.score));
  EXPECT_EQ(cs.iterates.strides, 0);
  EXPECT_FALSE(cs.iterates.periodic);
  EXPECT_NE(cs.message.find("stride 1"), std::string::npos) << cs.message;
}
