// Fixed point and Floquet multipliers on maps with known answers: an affine map (exact), and a damped spring-mass
// hopper simulated step by step through the same StrideMap interface as the trot, whose fixed point and
// multipliers follow in closed form.
#include "gaittune/cycle/fixed_point.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "cycle/test_maps.hpp"

using namespace gaittune::cycle;
using gaittune::cycle::testmaps::AffineMap;
using gaittune::cycle::testmaps::HopperMap;

TEST(FixedPoint, AffineMapExact) {
  AffineMap map;
  map.A = Eigen::MatrixXd::Zero(3, 3);
  // Eigenvalues 0.5 +- 0.3i and 0.9, in a rotated basis.
  Eigen::Matrix3d B;
  B << 0.5, -0.3, 0, 0.3, 0.5, 0, 0, 0, 0.9;
  Eigen::Matrix3d T;
  T << 1, 0.2, -0.1, 0.3, 1, 0.4, -0.2, 0.1, 1;
  map.A = T * B * T.inverse();
  map.c = Eigen::Vector3d(0.3, -1.2, 2.0);
  const FixedPointResult fp = findFixedPoint(map, Eigen::Vector3d(1, 1, 1));
  ASSERT_TRUE(fp.ok) << fp.message;
  EXPECT_LT((fp.x - map.c).cwiseAbs().maxCoeff(), 1e-8);
  const FloquetResult fl = floquetMultipliers(map, fp.x);
  ASSERT_TRUE(fl.ok);
  ASSERT_EQ(fl.multipliers.size(), 3u);
  EXPECT_NEAR(fl.maxMagnitude, 0.9, 1e-9);
  EXPECT_NEAR(fl.multipliers[1].magnitude, std::hypot(0.5, 0.3), 1e-9);
  EXPECT_NEAR(std::abs(fl.multipliers[1].value.imag()), 0.3, 1e-9);
}

TEST(FixedPoint, DampedHopperMatchesClosedForm) {
  HopperMap map;
  const double w = std::sqrt(map.k / map.m), wd = w * std::sqrt(1 - map.zeta * map.zeta);
  const double e = std::exp(-map.zeta * w * M_PI / wd);
  const double vStar = map.dv / (1 - e);
  const double hStar = map.L0 + vStar * vStar / (2 * map.g);
  const double rho = std::exp(-map.beta * M_PI / wd);
  const FixedPointResult fp = findFixedPoint(map, Eigen::Vector2d(hStar + 0.3, map.ut + 0.5));
  ASSERT_TRUE(fp.ok) << fp.message;
  EXPECT_NEAR(fp.x[0], hStar, 1e-5 * hStar);
  EXPECT_NEAR(fp.x[1], map.ut, 1e-6);
  EXPECT_LT(fp.residualScaledMax, 1e-4);
  const FloquetResult fl = floquetMultipliers(map, fp.x);
  ASSERT_TRUE(fl.ok);
  EXPECT_NEAR(fl.multipliers[0].magnitude, std::max(e, rho), 2e-4);
  EXPECT_NEAR(fl.multipliers[1].magnitude, std::min(e, rho), 2e-4);
  EXPECT_EQ(fl.multipliers[0].dominant.front().first, e > rho ? "h_m" : "u_m_s");
  // The decay of a perturbation of h follows e^k.
  Eigen::VectorXd x = fp.x;
  x[0] += 0.05;
  double d = 0.05;
  for (int k = 0; k < 5; ++k) {
    x = map.apply(x).x;
    const double dn = std::abs(x[0] - fp.x[0]);
    EXPECT_NEAR(dn / d, e, 0.02);
    d = dn;
  }
}

// An affine map with a jump of half a scale in every output where x0 crosses a threshold just beside the point:
// the central difference over the jump is wrong by jump / (2h); the jump-aware one recovers A.
class JumpMap final : public StrideMap {
 public:
  AffineMap affine;
  double threshold = 0;
  int dimension() const override { return affine.dimension(); }
  std::vector<std::string> names() const override { return affine.names(); }
  Eigen::VectorXd scale() const override { return affine.scale(); }
  StrideStep apply(const Eigen::VectorXd& x) const override {
    StrideStep s = affine.apply(x);
    if (x[0] > threshold) s.x.array() += 0.25;  // 0.5 s
    return s;
  }
};

TEST(FixedPoint, JacobianStepsAroundAJump) {
  JumpMap map;
  map.affine.A = Eigen::Matrix2d{{0.5, 0.2}, {-0.1, 0.8}};
  map.affine.c = Eigen::Vector2d(0.1, 0.2);
  const Eigen::Vector2d x(0.3, -0.4);
  for (double gap : {2e-4, 2e-6}) {  // the jump between h / 10 and h, and within h / 100, of x (h = 1e-3 s)
    map.threshold = x[0] + gap;
    Eigen::MatrixXd plain, aware;
    JacobianInfo info;
    ASSERT_TRUE(mapJacobian(map, x, 1e-3, plain, nullptr, nullptr, false));
    ASSERT_TRUE(mapJacobian(map, x, 1e-3, aware, nullptr, &info));
    EXPECT_GT((plain - map.affine.A).cwiseAbs().maxCoeff(), 10.0);  // 0.25 / (2 * 5e-4)
    EXPECT_LT((aware - map.affine.A).cwiseAbs().maxCoeff(), 1e-8) << aware;
    EXPECT_GE(info.shrunk, 1);
    EXPECT_EQ(info.oneSided, gap < 1e-5 ? 1 : 0);
  }
}

TEST(FixedPoint, FailingMapIsReportedNotThrown) {
  HopperMap map;
  const FixedPointResult fp = findFixedPoint(map, Eigen::Vector2d(0.5, 2.0));  // below the leg: no stride
  EXPECT_FALSE(fp.ok);
  EXPECT_NE(fp.message.find("no stride"), std::string::npos);
}
