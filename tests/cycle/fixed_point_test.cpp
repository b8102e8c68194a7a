// Fixed point and Floquet multipliers on maps with known answers: an affine map (exact), and a damped spring-mass
// hopper simulated step by step through the same StrideMap interface as the trot, whose fixed point and
// multipliers follow in closed form.
#include "gaittune/cycle/fixed_point.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <random>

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

// A map that may run on threads: affine with a jump beside x in x0 (as JumpMap), and failing wherever a listed
// coordinate moves up by more than 0.1 scale: the threaded Jacobian must report what a serial loop reports.
class ThreadedMap final : public StrideMap {
 public:
  AffineMap affine;
  double threshold = 1e9;
  std::vector<int> failing;  // coordinates whose + step fails
  Eigen::VectorXd at;        // the point the Jacobian is taken at
  int dimension() const override { return affine.dimension(); }
  std::vector<std::string> names() const override { return affine.names(); }
  Eigen::VectorXd scale() const override { return affine.scale(); }
  bool concurrentApply() const override { return true; }
  StrideStep apply(const Eigen::VectorXd& x) const override {
    StrideStep s = affine.apply(x);
    if (x[0] > threshold) s.x.array() += 0.25;
    for (int j : failing)
      if (x[j] > at[j]) {
        s.ok = false;
        s.message = "no stride at coordinate " + std::to_string(j);
      }
    return s;
  }
};

TEST(FixedPoint, JacobianColumnsOnThreadsGiveWhatOneThreadGives) {
  const int n = 12;
  ThreadedMap map;
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  map.affine.A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return 0.3 * g(rng); });
  map.affine.c = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
  map.at = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
  map.threshold = map.at[0] + 2e-6;  // column 0 ends one-sided after two shrinks
  auto jacobian = [&](int threads, Eigen::MatrixXd& J, std::string& why, JacobianInfo& info) {
    tbb::task_arena arena(threads);
    return arena.execute([&] { return mapJacobian(map, map.at, 1e-3, J, &why, &info); });
  };
  // Two threads (more would exceed TBB's worker limit on a 2-core machine and only time-slice).
  Eigen::MatrixXd J1, J3;
  std::string w1, w3;
  JacobianInfo i1, i3;
  ASSERT_TRUE(jacobian(1, J1, w1, i1));
  ASSERT_TRUE(jacobian(2, J3, w3, i3));
  EXPECT_EQ(std::memcmp(J1.data(), J3.data(), sizeof(double) * n * n), 0) << "the same bits";
  EXPECT_LT((J1 - map.affine.A).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(i1.shrunk, 2);
  EXPECT_EQ(i1.oneSided, 1);
  EXPECT_EQ(i3.shrunk, i1.shrunk);
  EXPECT_EQ(i3.oneSided, i1.oneSided);
  // Columns 7 and 4 fail: the message names 4, the first in column order, on 1 and 2 threads.
  map.failing = {7, 4};
  for (int threads : {1, 2}) {
    Eigen::MatrixXd J;
    std::string why;
    JacobianInfo info;
    EXPECT_FALSE(jacobian(threads, J, why, info));
    EXPECT_NE(why.find("difference step of x4: no stride at coordinate 4"), std::string::npos)
        << threads << ": " << why;
    EXPECT_EQ(info.shrunk, 2) << "counted up to the failing column, as a serial loop does";
  }
}

TEST(FixedPoint, FailingMapIsReportedNotThrown) {
  HopperMap map;
  const FixedPointResult fp = findFixedPoint(map, Eigen::Vector2d(0.5, 2.0));  // below the leg: no stride
  EXPECT_FALSE(fp.ok);
  EXPECT_NE(fp.message.find("no stride"), std::string::npos);
}
