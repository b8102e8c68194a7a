// Contact points away from a frame's origin (ContactSet::offsetsWorld): a foot sphere whose frame is its centre
// touches the ground at -r n. Checked against a closed-form rolling sphere (the pinned point must be the contact
// point, not the centre), and Tables 1-2 with offsets against the closed forms and against physics (ABA with the
// forces at the contact points; the KKT solve with those points pinned).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <tuple>

#include "gaittune/dynamics/aba.hpp"
#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/jacobians.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/osc_closed_form.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/dynamics/rnea.hpp"
#include "random_trees.hpp"

using namespace gaittune;
using namespace gaittune::testing;

namespace {

// A free solid sphere (mass m, radius r, I = 2/5 m r^2), its frame at the centre.
Model sphereModel(double m, double r) {
  Model s;
  s.name = "sphere";
  s.sourceFile = "<sphere>";
  Body b;
  b.name = "ball";
  b.inertia = Inertia::fromMassComInertia(m, Vec3::Zero(), Mat3::Identity() * (0.4 * m * r * r));
  s.bodies.push_back(b);
  s.frames.push_back({"centre", 0, Transform{}});
  s.finalize();
  return s;
}

// A sphere resting on flat ground, turned arbitrarily (a symmetric body: the physics does not change), pushed by a
// horizontal force F at its centre and a torque T about a horizontal axis. Rolling without slipping (Newton-Euler
// with the contact force at the lowest point): m a = F + f, I alpha = T + (-r z) x f, a = alpha x (r z) give, for F
// and T along the x and y axes, a_x = (F_x + T_y / r) / (m + I / r^2), alpha_y = a_x / r, and the same about the
// other axis. The closed chain pinned at the lowest point reproduces it (up to its O(1/M) model error); pinned at
// the centre it holds the centre still. Measured: rel. error 4.5e-8 at the lowest point (Table 2's O(1/M) error at
// M = 1e7 m), 1.06 at the centre.
TEST(ContactPoint, PinnedAtTheLowestPointARestingSphereRolls) {
  const double m = 2.0, r = 0.1, I = 0.4 * m * r * r;
  const Model ball = sphereModel(m, r);
  DynamicsWorkspace ws(ball);
  RobotState s = RobotState::neutral(ball);
  std::mt19937 rng(7);
  const Mat3 R_WB = randomRotation(rng);
  s.setBaseOrientation(Quat(R_WB));
  s.q.head<3>() = Vec3(0.3, -0.2, r);
  const Vec3 F_W(3.0, -2.0, 0), T_W(0.4, 0.25, 0);  // N at the centre, N*m
  // The expected rolling accelerations (world), from the formulas above.
  const double a_x = (F_W.x() + T_W.y() / r) / (m + I / (r * r)), a_y = (F_W.y() - T_W.x() / r) / (m + I / (r * r));
  const Vec3 a_W(a_x, a_y, 0), alpha_W(-a_y / r, a_x / r, 0);
  // Task force on the base in its own coordinates, [n; f] about its origin (the centre).
  Vec6 f_t;
  f_t.head<3>() = R_WB.transpose() * T_W;
  f_t.tail<3>() = R_WB.transpose() * F_W;
  Vec6 expected;
  expected.head<3>() = R_WB.transpose() * alpha_W;
  expected.tail<3>() = R_WB.transpose() * a_W;
  const std::vector<int> frames{0};
  const std::vector<Vec3> lowest{Vec3(0, 0, -r)}, centre{Vec3::Zero()};
  // (Table 2 only: a pinned free body keeps 3 of its 6 task freedoms, so the closed form's Lambda~ does not exist;
  // at a finite ground mass M Table 2's is large but regular.)
  auto predict = [&](const std::vector<Vec3>& offsets) {
    OperationalSpace os(ball.nv);
    oscClosedRecursive(ball, ws, s.q, s.nu, ContactSet{frames, {}, offsets}, 1e7 * m, os);
    return Vec6(os.Lambda.fullPivLu().solve(f_t - os.b));  // Lambda~ xdd + b~ = f_t (Eq. 48, no joints)
  };
  const Vec6 rolled = predict(lowest);
  const double err = (rolled - expected).norm() / expected.norm();
  std::printf("  rolling sphere: pinned at the lowest point rel. error %.3g\n", err);
  EXPECT_LT(err, 1e-6) << "predicted " << rolled.transpose() << "\nexpected " << expected.transpose();
  const Vec6 held = predict(centre);
  const double errCentre = (held - expected).norm() / expected.norm();
  std::printf("  rolling sphere: pinned at the centre rel. error %.3g\n", errCentre);
  EXPECT_GT(errCentre, 0.5) << "the centre held still: " << held.transpose();
  EXPECT_LT(held.tail<3>().norm(), 1e-5 * a_W.norm()) << "the centre does not move";
}

// Legged random trees with a "foot sphere" of radius r at every tip frame: contact points at -r n for a tilted unit
// ground normal n (as on a slope).
struct Case {
  Model model;
  std::vector<int> contacts;
  std::vector<Vec3> offsets;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  const Vec3 n = Vec3(0.15, -0.1, 1).normalized();
  for (const auto& [legs, seed, count] : {std::tuple{4, 51u, 2}, std::tuple{6, 52u, 3}}) {
    Case c{legged(legs, 3, seed), {}, {}};
    for (int f = 0; f < static_cast<int>(c.model.frames.size()) && static_cast<int>(c.contacts.size()) < count; ++f)
      if (c.model.frames[f].name.rfind("tip", 0) == 0) c.contacts.push_back(f);
    c.offsets.assign(c.contacts.size(), -0.04 * n);
    out.push_back(std::move(c));
  }
  return out;
}

// World point Jacobians and biases of the contact points.
void contactJacobians(const Model& m, const DynamicsWorkspace& ws, const Case& c, Eigen::MatrixXd& Jc,
                      Eigen::VectorXd& JcdNu) {
  const int k = 3 * static_cast<int>(c.contacts.size());
  Jc.resize(k, m.nv);
  JcdNu.resize(k);
  for (size_t j = 0; j < c.contacts.size(); ++j) {
    const int body = m.frames[c.contacts[j]].body;
    const Vec3 p = framePointOnBody(m, ws, c.contacts[j], c.offsets[j]);
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, m.nv);
    bodyPointJacobianWorld(m, ws, body, p, J);
    Jc.middleRows(3 * j, 3) = J;
    if (ws.haveVelocity) JcdNu.segment<3>(3 * j) = bodyPointBiasAccelerationWorld(m, ws, body, p);
  }
}

// A random state with the contact points (not the frame origins) at rest, its contact legs well conditioned (the
// big-ground-inertia error grows without bound at a leg singularity: docs/dynamics.md).
RobotState pinnedAtContactPoints(const Case& c, std::mt19937& rng) {
  const Model& m = c.model;
  DynamicsWorkspace ws(m);
  Eigen::MatrixXd Jc;
  Eigen::VectorXd unused;
  RobotState s;
  for (double worst = 0; worst < 0.15;) {
    s = randomState(m, rng, 0.5);
    forwardKinematics(m, ws, s.q);
    contactJacobians(m, ws, c, Jc, unused);
    worst = 1e300;
    for (size_t j = 0; j < c.contacts.size(); ++j) {
      Mat3 leg;
      int col = 0;
      for (int b = m.frames[c.contacts[j]].body; b > 0 && col < 3; b = m.bodies[b].parent)
        leg.col(col++) = Jc.block<3, 1>(3 * j, m.bodies[b].vIndex);
      const Vec3 sv = Eigen::JacobiSVD<Mat3>(leg).singularValues();
      worst = std::min(worst, sv[2] / sv[0]);
    }
  }
  s.nu = (Eigen::MatrixXd::Identity(m.nv, m.nv) - Jc.completeOrthogonalDecomposition().pseudoInverse() * Jc) * s.nu;
  return s;
}

// Measured worst: Table 1's b with offsets 2.6e-15 from the closed form (round-off), physics residual 7.5e-15; with
// the offsets dropped b is off by 1.7e-2 (the moments rho x F), the check that the offsets are used.
TEST(ContactPoint, OpenChainForcesActAtTheContactPoints) {
  std::mt19937 rng(61);
  double worstB = 0, worstPhys = 0, droppedB = 1e300;
  for (const Case& c : cases()) {
    const Model& m = c.model;
    DynamicsWorkspace ws(m);
    ClosedFormWorkspace cf(m, 6);
    for (int t = 0; t < 5; ++t) {
      const RobotState s = randomState(m, rng);
      std::vector<Vec3> forces;
      for (size_t k = 0; k < c.contacts.size(); ++k) forces.push_back(Vec3::Random() * 200 + Vec3(0, 0, 400));
      const ContactSet cs{c.contacts, forces, c.offsets}, atOrigins{c.contacts, forces};
      OperationalSpace rec(m.nv), ref(m.nv), direct(m.nv), origins(m.nv);
      oscOpenRecursive(m, ws, s.q, s.nu, cs, rec);
      oscOpenClosedForm(m, cf, s.q, s.nu, cs, ref);
      oscOpenDirect(m, ws, s.q, s.nu, cs, direct);
      oscOpenRecursive(m, ws, s.q, s.nu, atOrigins, origins);
      EXPECT_LT(relErr(rec.Lambda, ref.Lambda), 1e-12);
      EXPECT_LT(relErr(rec.JbarT, ref.JbarT), 1e-12);
      EXPECT_LT(relErr(direct.b, ref.b), 1e-12);
      worstB = std::max(worstB, relErr(rec.b, ref.b));
      droppedB = std::min(droppedB, relErr(origins.b, ref.b));
      // Physics: ABA with each force applied at its contact point.
      Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv), nudot(m.nv);
      tau.tail(m.nv - 6) = 20 * Eigen::VectorXd::Random(m.nv - 6);
      forwardKinematics(m, ws, s.q);
      for (auto& f : ws.fext) f.setZero();
      for (size_t k = 0; k < c.contacts.size(); ++k) {
        const int body = m.frames[c.contacts[k]].body;
        const Vec3 p = framePointOnBody(m, ws, c.contacts[k], c.offsets[k]);
        const Vec3 f_b = ws.X0[body].E * forces[k];
        ws.fext[body].head<3>() += p.cross(f_b);
        ws.fext[body].tail<3>() += f_b;
      }
      aba(m, ws, s.q, s.nu, tau, nudot, true);
      Vec6 xdd = nudot.head<6>();
      xdd.tail<3>() += s.nu.head<3>().cross(s.nu.segment<3>(3));  // Eq. 39
      const Vec6 rhs = rec.JbarT * tau;
      worstPhys = std::max(worstPhys, (rec.Lambda * xdd + rec.b - rhs).norm() / std::max(1.0, rhs.norm()));
    }
  }
  std::printf("  open chain with offsets: b rel. error %.3g, physics residual %.3g, offsets dropped %.3g\n", worstB,
              worstPhys, droppedB);
  EXPECT_LT(worstB, 2e-13);
  EXPECT_LT(worstPhys, 5e-13);
  EXPECT_GT(droppedB, 1e-3) << "the offsets change b";
}

// Table 2 with offsets against the closed form at Eq. 58's ground mass (its O(1/M) model error, as in
// operational_space_test.cpp), and against the KKT solve of the forward dynamics with the contact points pinned.
// Pinning the frame origins instead is a different constraint. Measured worst: Lambda~ / J~T / b~ rel. error
// 1.7e-8 / 7.7e-8 / 5.3e-9, KKT residual 7.3e-8; with the frame origins pinned the KKT residual is 9.0e-3.
TEST(ContactPoint, ClosedChainPinsTheContactPoints) {
  std::mt19937 rng(62);
  double wL = 0, wJ = 0, wB = 0, wKkt = 0, origins = 1e300;
  for (const Case& c : cases()) {
    const Model& m = c.model;
    const int n = m.nv, k = 3 * static_cast<int>(c.contacts.size());
    DynamicsWorkspace ws(m);
    ClosedFormWorkspace cf(m, 6);
    const double M = groundMassHeuristic(m);
    for (int t = 0; t < 5; ++t) {
      const RobotState s = pinnedAtContactPoints(c, rng);
      const ContactSet cs{c.contacts, {}, c.offsets};
      OperationalSpace rec(n), ref(n), atOrigins(n);
      oscClosedRecursive(m, ws, s.q, s.nu, cs, M, rec);
      oscClosedClosedForm(m, cf, s.q, s.nu, cs, ref);
      oscClosedRecursive(m, ws, s.q, s.nu, c.contacts, M, atOrigins);
      wL = std::max(wL, relErr(rec.Lambda, ref.Lambda));
      wJ = std::max(wJ, relErr(rec.JbarT, ref.JbarT));
      wB = std::max(wB, relErr(rec.b, ref.b));
      // KKT: [H -Jc^T; Jc 0][nudot; F] = [tau - C - G; -Jcdot nu] with the contact points' Jacobians.
      Eigen::VectorXd CG(n);
      nonlinearEffects(m, ws, s.q, s.nu, CG);
      crba(m, ws, s.q, true);
      Eigen::MatrixXd Jc;
      Eigen::VectorXd JcdNu;
      contactJacobians(m, ws, c, Jc, JcdNu);
      Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
      tau.tail(n - 6) = 20 * Eigen::VectorXd::Random(n - 6);
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
      K.topLeftCorner(n, n) = ws.H;
      K.topRightCorner(n, k) = -Jc.transpose();
      K.bottomLeftCorner(k, n) = Jc;
      Eigen::VectorXd rhs(n + k);
      rhs << tau - CG, -JcdNu;
      const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
      Vec6 xdd = sol.head<6>();
      xdd.tail<3>() += s.nu.head<3>().cross(s.nu.segment<3>(3));
      const Vec6 f = rec.JbarT * tau;
      wKkt = std::max(wKkt, (rec.Lambda * xdd + rec.b - f).norm() / std::max(1.0, f.norm()));
      const Vec6 fo = atOrigins.JbarT * tau;
      origins = std::min(origins, (atOrigins.Lambda * xdd + atOrigins.b - fo).norm() / std::max(1.0, fo.norm()));
    }
  }
  std::printf("  closed chain with offsets: Lambda~ %.3g J~T %.3g b~ %.3g KKT %.3g; frame origins pinned KKT %.3g\n",
              wL, wJ, wB, wKkt, origins);
  EXPECT_LT(wL, 1e-6);
  EXPECT_LT(wJ, 1e-6);
  EXPECT_LT(wB, 1e-6);
  EXPECT_LT(wKkt, 1e-6);
  EXPECT_GT(origins, 1e-3) << "pinning the frame origins is a different constraint";
}

}  // namespace
