// Stride maps with known answers for the cycle tests (fixed_point_test.cpp, cycle_score_test.cpp): an affine map
// (exact fixed point and multipliers) and a damped spring-mass hopper simulated step by step (closed form).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "gaittune/cycle/stride_map.hpp"

namespace gaittune::cycle::testmaps {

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

}  // namespace gaittune::cycle::testmaps
