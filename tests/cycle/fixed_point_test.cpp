// Fixed point and Floquet multipliers on maps with known answers: an affine map (exact), and a damped spring-mass
// hopper simulated step by step through the same StrideMap interface as the trot, whose fixed point and
// multipliers follow in closed form.
#include "gaittune/cycle/fixed_point.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

using namespace gaittune::cycle;

namespace {

class AffineMap final : public StrideMap {
 public:
  Eigen::MatrixXd A;
  Eigen::VectorXd c;
  int dimension() const override { return static_cast<int>(c.size()); }
  std::vector<std::string> names() const override {
    std::vector<std::string> n;
    for (int i = 0; i < dimension(); ++i) n.push_back("x" + std::to_string(i));
    return n;
  }
  Eigen::VectorXd scale() const override { return Eigen::VectorXd::Constant(dimension(), 0.5); }
  StrideStep apply(const Eigen::VectorXd& x) const override {
    StrideStep s;
    s.ok = true;
    s.x = A * (x - c) + c;
    s.duration = 1;
    return s;
  }
};

// A point mass bouncing on a damped linear spring leg: apex -> ballistic fall to touchdown height L0 -> stance
// (linear spring-damper, gravity neglected against the leg force: a stiff leg) until the leg is back at L0 ->
// a velocity kick dv at liftoff (the "thrust") -> ballistic rise to the next apex. Horizontally the stance drags
// the forward speed u toward u_t (rate beta). State at apex: (h, u). Integrated numerically (RK4, 20 us) with
// event times interpolated, like the trot's 1 ms simulation with its section crossing.
// Closed form: stance time pi / w_d, restitution e = exp(-zeta w pi / w_d); v' = e v + dv, so v* = dv / (1 - e),
// h* = L0 + v*^2 / 2g, and dh'/dh = e v' / v = e at the fixed point; u' - u_t = rho (u - u_t), rho =
// exp(-beta pi / w_d).
class HopperMap final : public StrideMap {
 public:
  double m = 1, k = 1e4, zeta = 0.1, g = 9.81, L0 = 1, dv = 1.0, ut = 2.0, beta = 5, dt = 2e-5;
  int dimension() const override { return 2; }
  std::vector<std::string> names() const override { return {"h_m", "u_m_s"}; }
  Eigen::VectorXd scale() const override { return Eigen::Vector2d(0.01, 0.01); }
  StrideStep apply(const Eigen::VectorXd& x) const override {
    StrideStep out;
    double y = x[0], vy = 0, u = x[1];
    if (y <= L0) return out;
    const double w = std::sqrt(k / m);
    // Flight down (RK4 is exact for constant acceleration; the event is interpolated).
    for (;;) {
      const double yn = y + vy * dt - 0.5 * g * dt * dt, vn = vy - g * dt;
      if (yn <= L0) {
        const double a = (y - L0) / (y - yn);
        vy = vy + a * (vn - vy);
        y = L0;
        break;
      }
      y = yn, vy = vn;
    }
    // Stance: xc = L0 - y compression, xc'' = -2 zeta w xc' - w^2 xc; u' = -beta (u - ut).
    double xc = 0, xv = -vy;
    auto f = [&](double p, double v) { return -2 * zeta * w * v - w * w * p; };
    for (int i = 0;; ++i) {
      const double k1p = xv, k1v = f(xc, xv);
      const double k2p = xv + 0.5 * dt * k1v, k2v = f(xc + 0.5 * dt * k1p, xv + 0.5 * dt * k1v);
      const double k3p = xv + 0.5 * dt * k2v, k3v = f(xc + 0.5 * dt * k2p, xv + 0.5 * dt * k2v);
      const double k4p = xv + dt * k3v, k4v = f(xc + dt * k3p, xv + dt * k3v);
      const double pn = xc + dt / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
      const double vn = xv + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (i > 0 && pn <= 0) {
        const double a = xc / (xc - pn);
        xv = xv + a * (vn - xv);
        u = ut + (u - ut) * std::exp(-beta * a * dt);
        break;
      }
      u = ut + (u - ut) * std::exp(-beta * dt);
      xc = pn, xv = vn;
    }
    vy = -xv + dv;
    // Flight up to the apex: vy = 0.
    out.x = Eigen::Vector2d(L0 + vy * vy / (2 * g), u);
    out.ok = true;
    return out;
  }
};

}  // namespace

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
