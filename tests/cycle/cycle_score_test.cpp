// The tuning's cycle score (cycle_score.hpp) on maps with known answers: a start on or converging to a stable
// period-1 cycle scores the cycle's largest multiplier (the damped hopper's closed form; a start 5 cm off
// converges within the tolerance, one 1 m/s off converges by contraction); an affine map contracting by 0.9 per
// stride converges by the contraction rule, one contracting by 0.97 (0.97^24 = 0.48 > 0.3) does not and scores
// 1 + 0.25 log10(1 + rho / 0.01) > 1, as does every start of a chaotic map (the logistic map at r = 4, whose local
// |f'| is < 1 on part of its band) and iterates that contract towards an invariant circle; an unstable fixed point
// scores its multiplier (> 1); a stride that fails scores NaN.
#include "gaittune/cycle/cycle_score.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "cycle/test_maps.hpp"

using namespace gaittune::cycle;
using gaittune::cycle::testmaps::AffineMap;
using gaittune::cycle::testmaps::HopperMap;

namespace {

// The non-converging score as the tuning docs define it (problems/README.md).
double bandScore(double rho) { return 1 + 0.25 * std::log10(1 + rho / 0.01); }

// d_k = |S^-1 (x_k - x_{k-1})|, k = 1..n, iterated here.
std::vector<double> distances(const StrideMap& map, Eigen::VectorXd x, int n) {
  std::vector<double> d;
  for (int k = 0; k < n; ++k) {
    const StrideStep st = map.apply(x);
    EXPECT_TRUE(st.ok);
    d.push_back((st.x - x).cwiseQuotient(map.scale()).norm());
    x = st.x;
  }
  return d;
}
// The largest of d over [from, from + w).
double windowMax(const std::vector<double>& d, int from, int w) {
  return *std::max_element(d.begin() + from, d.begin() + from + w);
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
  EXPECT_EQ(cs.iterates.window, CycleScoreOptions{}.window);
  EXPECT_LT(cs.iterates.rho, 0.05);
  EXPECT_LT(cs.iterates.rhoFirst, 0.05);
  EXPECT_TRUE(cs.iterates.converging);
  EXPECT_NEAR(cs.score, std::max(cf.e, cf.rho), 2e-4);
  EXPECT_EQ(cs.score, cs.floquet.maxMagnitude);
  EXPECT_LT(cs.score, 1.0);
}

TEST(CycleScore, StartOffAStableCycleConvergesAndScoresItsMultiplier) {
  const HopperMap map;
  const HopperClosedForm cf(map);
  const CycleScoreOptions o;
  // 5 cm above the apex height: the first strides move h by about (1 - e) 5 cm, far more than the tolerance; the
  // last window, 24 strides later, has contracted by about e^24 = 5e-4, to within the tolerance.
  {
    const Eigen::Vector2d x0(cf.hStar + 0.05, map.ut);
    const CycleScore cs = quickCycleScore(map, x0);
    ASSERT_TRUE(cs.ok) << cs.message;
    const std::vector<double> d = distances(map, x0, o.strides);
    EXPECT_NEAR(cs.iterates.rhoFirst, windowMax(d, 0, o.window), 1e-12 * cs.iterates.rhoFirst);
    EXPECT_NEAR(cs.iterates.rho, windowMax(d, o.strides - o.window, o.window), 1e-12);
    EXPECT_NEAR(cs.iterates.rhoFirst, (1 - cf.e) * 0.05 / 0.01, 0.02 * cs.iterates.rhoFirst);
    EXPECT_GT(cs.iterates.rhoFirst, 20 * o.periodicTolerance);  // the old 6-stride rule: not periodic
    EXPECT_LT(cs.iterates.rho, o.periodicTolerance);
    EXPECT_TRUE(cs.iterates.converging);
    // x_30 is within micrometres of the fixed point: its local multiplier is the cycle's (u's, rho = 0.855).
    EXPECT_LT(cs.score, 1.0);
    EXPECT_EQ(cs.score, cs.floquet.maxMagnitude);
    EXPECT_NEAR(cs.score, std::max(cf.e, cf.rho), 2e-4);
  }
  // 1 m/s off in forward speed, the slower mode (0.855 per stride, 0.855^24 = 0.023): after 30 strides the last
  // window is still above the tolerance but has contracted well below 0.3 of the first, so the iteration goes on,
  // 12 strides at a time (each contracting by 0.855^12 = 0.15 < sqrt(0.3)), until it is within the tolerance.
  {
    const Eigen::Vector2d x0(cf.hStar, map.ut + 1.0);
    const CycleScore cs = quickCycleScore(map, x0);
    ASSERT_TRUE(cs.ok) << cs.message;
    const std::vector<double> d30 = distances(map, x0, o.strides);
    EXPECT_GT(windowMax(d30, o.strides - o.window, o.window), o.periodicTolerance);
    EXPECT_EQ(cs.iterates.strides, o.strides + (o.strides - o.window) / 2);
    const std::vector<double> d = distances(map, x0, cs.iterates.strides);
    EXPECT_NEAR(cs.iterates.rho, windowMax(d, cs.iterates.strides - o.window, o.window), 1e-12);
    EXPECT_NEAR(cs.iterates.rhoFirst, (1 - cf.rho) * 1.0 / 0.01, 0.02 * cs.iterates.rhoFirst);
    EXPECT_LE(cs.iterates.rho, o.periodicTolerance);
    EXPECT_NEAR(cs.iterates.rho / cs.iterates.rhoFirst, std::pow(cf.rho, cs.iterates.strides - o.window), 0.02);
    EXPECT_TRUE(cs.iterates.converging);
    EXPECT_EQ(cs.score, cs.floquet.maxMagnitude);
    EXPECT_NEAR(cs.score, std::max(cf.e, cf.rho), 2e-4);  // u - u_t = 0.855^30 m/s = 9 mm/s, u's map is linear
  }
}

TEST(CycleScore, ContractionRuleSeparatesFastAndSlowConvergence) {
  // x -> a (x - c) + c: d_k = |a|^(k-1) d_1 exactly, so after n strides rho / rhoFirst = |a|^(n - W). Contracting
  // fast enough (|a|^12 <= sqrt(0.3) per half), the iteration goes on 12 strides at a time from N = 30 until rho is
  // within the tolerance: n is the first 30 + 12 m with |a|^(n - W) d_1 <= 0.05.
  const CycleScoreOptions o;
  for (double a : {0.9, -0.9, 0.97}) {
    AffineMap map;
    map.A = Eigen::MatrixXd::Constant(1, 1, a);
    map.c = Eigen::VectorXd::Constant(1, 0.2);
    const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 0.2 + 10.0);  // d_1 = (1 - a) 10 / 0.5
    const CycleScore cs = quickCycleScore(map, x0);
    ASSERT_TRUE(cs.ok) << cs.message;
    const double d1 = std::abs(1 - a) * 10 / 0.5;
    const double ratio = std::pow(std::abs(a), o.strides - o.window);
    EXPECT_NEAR(cs.iterates.rhoFirst, d1, 1e-9) << a;
    EXPECT_GT(ratio * d1, o.periodicTolerance) << a;  // after 30 strides only the contraction rule can accept it
    EXPECT_NEAR(cs.floquet.maxMagnitude, std::abs(a), 1e-9);
    if (ratio <= o.contraction) {  // 0.9^24 = 0.080
      int n = o.strides;
      while (std::pow(std::abs(a), n - o.window) * d1 > o.periodicTolerance) n += (o.strides - o.window) / 2;
      EXPECT_EQ(cs.iterates.strides, n) << a;  // 42 for 0.9 (d_1 2), 78 for -0.9 (d_1 38)
      EXPECT_NEAR(cs.iterates.rho, std::pow(std::abs(a), n - o.window) * d1, 1e-9) << a;
      EXPECT_TRUE(cs.iterates.converging) << a;
      EXPECT_EQ(cs.score, cs.floquet.maxMagnitude);
    } else {  // 0.97^24 = 0.48: too slow to tell from a band; conservative
      EXPECT_EQ(cs.iterates.strides, o.strides);
      EXPECT_NEAR(cs.iterates.rho, ratio * d1, 1e-9) << a;
      EXPECT_FALSE(cs.iterates.converging) << a;
      EXPECT_NEAR(cs.score, bandScore(cs.iterates.rho), 1e-12);
      EXPECT_GT(cs.score, 1.0);
    }
  }
}

// x -> R(2 rad) x (1 + 0.92 (|x| - 1)) / |x| in the plane: the radius approaches 1 by 0.92 per stride while the
// point turns by 2 rad, so there is no fixed point near the iterates, only an invariant circle. From radius 10 the
// stride-to-stride distances (proportional to the radius) contract by about 0.46 and 0.52 over the two halves of 30
// strides, which passes the two-halves rule, and the map's local max |lambda| at x_30 (the tangential factor
// (1 + 0.92 (r - 1)) / r at r = 2.1) is < 1; but the distances then level off at the circle's chord (2 sin 1 =
// 1.68), far above the tolerance, so the further strides stop when a stretch of 12 contracts them by less than 0.95,
// and the score is the band's, > 1.
TEST(CycleScore, IteratesApproachingAnInvariantCircleDoNotScoreAsACycle) {
  class CircleMap final : public StrideMap {
   public:
    int dimension() const override { return 2; }
    std::vector<std::string> names() const override { return {"x", "y"}; }
    Eigen::VectorXd scale() const override { return Eigen::VectorXd::Ones(2); }
    StrideStep apply(const Eigen::VectorXd& x) const override {
      const double r = x.norm(), f = (1 + 0.92 * (r - 1)) / r;
      StrideStep s;
      s.ok = true;
      s.x = Eigen::Rotation2Dd(2.0).toRotationMatrix() * x * f;
      s.duration = 1;
      return s;
    }
  } map;
  const CycleScoreOptions o;
  const Eigen::Vector2d x0(10, 0);
  const std::vector<double> d = distances(map, x0, o.maxStrides);
  ASSERT_LT(windowMax(d, 12, 6), std::sqrt(o.contraction) * windowMax(d, 0, 6));   // the case: both halves of 30
  ASSERT_LT(windowMax(d, 24, 6), std::sqrt(o.contraction) * windowMax(d, 12, 6));  // strides contract
  const double r30 = 1 + 9 * std::pow(0.92, 30);
  ASSERT_LT((1 + 0.92 * (r30 - 1)) / r30, 1.0);  // and the local multipliers at x_30 are inside the unit circle
  // Where the further strides stop: the first stretch of 12 that contracts the last window by less than 0.95.
  int n = o.strides;
  double rho = windowMax(d, n - 6, 6), next = windowMax(d, n + 6, 6);
  while (next <= o.stall * rho) {
    n += 12;
    rho = next;
    next = windowMax(d, n + 6, 6);
  }
  n += 12;
  ASSERT_LE(n, o.maxStrides);
  ASSERT_GT(next, 1.0);
  const CycleScore cs = quickCycleScore(map, x0);
  ASSERT_TRUE(cs.ok) << cs.message;
  EXPECT_EQ(cs.iterates.strides, n);
  EXPECT_FALSE(cs.iterates.converging);
  EXPECT_NEAR(cs.iterates.rho, next, 1e-12);
  EXPECT_NEAR(cs.score, bandScore(next), 1e-12);
  EXPECT_GT(cs.score, 1.0);
}

// A stable fixed point whose slow mode contracts by 0.97 per stride (0.97^12 = 0.69 per stretch, which the
// two-halves rule alone would not accept), behind a faster transient (0.7 per stride) that makes the two halves of
// the first 30 strides pass: the further strides go on until rho is within the tolerance, and the score is the
// slow multiplier.
TEST(CycleScore, SlowModeAfterAFastTransientIsIteratedToTheTolerance) {
  AffineMap map;
  map.A = Eigen::Matrix2d{{0.7, 0}, {0, 0.97}};
  map.c = Eigen::Vector2d(0.2, -0.1);
  const Eigen::Vector2d x0(0.2 + 20, -0.1 + 3);  // scale 0.5: the fast part of d_1 12, the slow 0.18
  const CycleScoreOptions o;
  const CycleScore cs = quickCycleScore(map, x0);
  ASSERT_TRUE(cs.ok) << cs.message;
  const std::vector<double> d = distances(map, x0, o.maxStrides);
  const double half = std::sqrt(o.contraction);
  ASSERT_LT(windowMax(d, 12, 6), half * windowMax(d, 0, 6));  // the two halves of 30 strides pass
  ASSERT_LT(windowMax(d, 24, 6), half * windowMax(d, 12, 6));
  ASSERT_GT(windowMax(d, 24, 6), o.periodicTolerance);  // not within the tolerance after 30 strides
  int n = o.strides;
  while (windowMax(d, n - 6, 6) > o.periodicTolerance) n += 12;
  EXPECT_EQ(cs.iterates.strides, n);
  EXPECT_TRUE(cs.iterates.converging);
  EXPECT_LE(cs.iterates.rho, o.periodicTolerance);
  EXPECT_NEAR(cs.score, 0.97, 1e-9);
}

TEST(CycleScore, ChaoticMapNeverScoresBelowOneWhereTheLocalMultiplierDoes) {
  const LogisticMap map;
  const CycleScoreOptions o;
  int locallyContracting = 0;
  for (int i = 0; i < 60; ++i) {
    const double x0 = 0.013 + 0.0161 * i;  // in (0, 1), avoiding the fixed point 3/4 and the orbit of 0
    const CycleScore cs = quickCycleScore(map, Eigen::VectorXd::Constant(1, x0));
    ASSERT_TRUE(cs.ok) << cs.message;
    const std::vector<double> d = distances(map, Eigen::VectorXd::Constant(1, x0), o.strides);
    EXPECT_FALSE(cs.iterates.converging) << "x0 " << x0 << " rhoFirst " << cs.iterates.rhoFirst << " rho "
                                         << cs.iterates.rho;
    EXPECT_GT(cs.score, 1.0) << "x0 " << x0;
    EXPECT_NEAR(cs.score, bandScore(windowMax(d, o.strides - o.window, o.window)), 1e-12);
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
  EXPECT_TRUE(cs.iterates.converging);
  EXPECT_NEAR(cs.score, 2.0, 1e-9);

  AffineMap affine;  // a saddle: eigenvalues 1.5 and 0.2
  affine.A = Eigen::Matrix2d{{1.5, 0.3}, {0, 0.2}};
  affine.c = Eigen::Vector2d(0.4, -0.1);
  const CycleScore ca = quickCycleScore(affine, affine.c);
  ASSERT_TRUE(ca.ok) << ca.message;
  EXPECT_TRUE(ca.iterates.converging);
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
  EXPECT_FALSE(cs.iterates.converging);
  EXPECT_NE(cs.message.find("stride 1"), std::string::npos) << cs.message;
}
