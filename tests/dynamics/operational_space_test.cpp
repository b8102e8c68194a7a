// The recursive operational-space algorithms (Tables 1, 2) against the closed-form formulas (Eqs. 10-27) and
// against physics: the constrained forward dynamics solved as a KKT system.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>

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

struct Case {
  Model model;
  std::vector<int> contacts;
};

std::vector<int> tipFrames(const Model& m, int count) {
  std::vector<int> out;
  for (int f = 0; f < static_cast<int>(m.frames.size()) && static_cast<int>(out.size()) < count; ++f)
    // legs of three joints: a pinned point foot needs three to leave the torso all six freedoms
    if (m.frames[f].name.rfind("tip", 0) == 0 && m.bodies[m.frames[f].body].depth >= 4) out.push_back(f);
  return out;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  Model quad = legged(4, 3, 31);
  out.push_back({quad, tipFrames(quad, 2)});  // a trot's diagonal pair
  Model hexa = legged(6, 3, 32);
  out.push_back({hexa, tipFrames(hexa, 3)});  // a tripod
  Model branched = randomTree({0, 1, 1, 3, 0, 5, 6, 6, 0, 9, 10}, 33, false);
  out.push_back({branched, tipFrames(branched, 2)});
  return out;
}

// Smallest over the contact legs of sigma_min/sigma_max of the leg's own 3x3 foot Jacobian: the
// big-ground-inertia error grows without bound at a leg singularity (docs/dynamics.md), so the accuracy
// tests sample well-conditioned stances, as the paper's trot ranges do.
double legConditioning(const Model& m, DynamicsWorkspace& ws, const std::vector<int>& contacts) {
  double worst = 1e300;
  for (const int f : contacts) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, m.nv);
    pointJacobianWorld(m, ws, f, J);
    Eigen::MatrixXd leg(3, 0);
    for (int b = m.frames[f].body; b > 0; b = m.bodies[b].parent) {
      leg.conservativeResize(3, leg.cols() + 1);
      leg.col(leg.cols() - 1) = J.col(m.bodies[b].vIndex);
    }
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(leg).singularValues();
    worst = std::min(worst, sv(sv.size() - 1) / sv(0));
  }
  return worst;
}

// A well-conditioned state with the contact points at rest: nu projected onto the null space of J_c.
RobotState pinnedState(const Model& m, const std::vector<int>& contacts, std::mt19937& rng) {
  DynamicsWorkspace ws(m);
  for (int attempt = 0;; ++attempt) {
    if (attempt > 100000)
      throw std::runtime_error("no well-conditioned stance found, last " +
                               std::to_string(legConditioning(m, ws, contacts)) + " contacts " +
                               std::to_string(contacts.size()));
    RobotState s = randomState(m, rng, 0.5);
    forwardKinematics(m, ws, s.q);
    if (legConditioning(m, ws, contacts) < 0.15) continue;
    Eigen::MatrixXd Jc(3 * contacts.size(), m.nv);
    for (size_t k = 0; k < contacts.size(); ++k) {
      Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, m.nv);
      pointJacobianWorld(m, ws, contacts[k], J);
      Jc.middleRows(3 * k, 3) = J;
    }
    const Eigen::MatrixXd N =
        Eigen::MatrixXd::Identity(m.nv, m.nv) - Jc.completeOrthogonalDecomposition().pseudoInverse() * Jc;
    s.nu = N * s.nu;
    return s;
  }
}

// The worst relative error of each compared quantity over all cases and states, checked once against its
// tolerance (about 100x the worst measured, stated beside it, so a regression of two orders of magnitude fails).
struct Worst {
  const char* name;
  double tolerance;
  double value = 0;
  void add(double e) { value = std::max(value, e); }
};
void expectWithin(const std::vector<Worst*>& ws) {
  for (const Worst* w : ws) {
    EXPECT_LT(w->value, w->tolerance) << w->name;
    std::printf("  %-28s worst %.3g (tolerance %.3g)\n", w->name, w->value, w->tolerance);
  }
}

// Measured worst over these states (GCC 12 -O3, x86-64): Table 1 1.3e-15 / 1.3e-15 / 2.2e-15, the direct
// Eqs. 10-27 1.5e-15 / 1.1e-15 / 2.2e-15 (Lambda / JbarT / b): round-off only.
TEST(OperationalSpace, OpenChainRecursiveMatchesClosedForm) {
  std::mt19937 rng(41);
  Worst rL{"Table 1 Lambda", 1e-13}, rJ{"Table 1 JbarT", 1e-13}, rB{"Table 1 b", 2e-13}, dL{"direct Lambda", 1e-13},
      dJ{"direct JbarT", 1e-13}, dB{"direct b", 2e-13};
  for (const Case& c : cases()) {
    const Model& m = c.model;
    DynamicsWorkspace ws(m);
    ClosedFormWorkspace cf(m, 6);
    for (int t = 0; t < 10; ++t) {
      const RobotState s = randomState(m, rng);
      std::vector<Vec3> forces;
      for (size_t k = 0; k < c.contacts.size(); ++k) forces.push_back(Vec3::Random() * 300 + Vec3(0, 0, 400));
      const ContactSet cs{c.contacts, forces};
      OperationalSpace rec(m.nv), ref(m.nv), direct(m.nv);
      oscOpenRecursive(m, ws, s.q, s.nu, cs, rec);
      oscOpenClosedForm(m, cf, s.q, s.nu, cs, ref);
      oscOpenDirect(m, ws, s.q, s.nu, cs, direct);
      rL.add(relErr(rec.Lambda, ref.Lambda));
      rJ.add(relErr(rec.JbarT, ref.JbarT));
      rB.add(relErr(rec.b, ref.b));
      dL.add(relErr(direct.Lambda, ref.Lambda));
      dJ.add(relErr(direct.JbarT, ref.JbarT));
      dB.add(relErr(direct.b, ref.b));
    }
  }
  expectWithin({&rL, &rJ, &rB, &dL, &dJ, &dB});
}

// Physics check of the open chain, independent of Eqs. 10-27: with the contact forces applied as external
// forces, ABA gives the task acceleration, and Lambda xdd + b must equal JbarT S^T tau.
// Measured worst relative residual 1.0e-15.
TEST(OperationalSpace, OpenChainPredictsForwardDynamics) {
  std::mt19937 rng(42);
  Worst w{"open-chain residual", 1e-13};
  for (const Case& c : cases()) {
    const Model& m = c.model;
    DynamicsWorkspace ws(m);
    const RobotState s = randomState(m, rng);
    std::vector<Vec3> forces;
    for (size_t k = 0; k < c.contacts.size(); ++k) forces.push_back(Vec3::Random() * 200);
    OperationalSpace os(m.nv);
    oscOpenRecursive(m, ws, s.q, s.nu, {c.contacts, forces}, os);
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv), nudot(m.nv);
    tau.tail(m.nv - 6).setRandom();
    tau.tail(m.nv - 6) *= 20;
    forwardKinematics(m, ws, s.q);
    for (auto& f : ws.fext) f.setZero();
    for (size_t k = 0; k < c.contacts.size(); ++k) {
      const Frame& fr = m.frames[c.contacts[k]];
      const Vec3 f_b = ws.X0[fr.body].E * forces[k];
      ws.fext[fr.body].head<3>() += fr.X_body.r.cross(f_b);
      ws.fext[fr.body].tail<3>() += f_b;
    }
    aba(m, ws, s.q, s.nu, tau, nudot, true);
    Vec6 xdd = nudot.head<6>();
    xdd.tail<3>() += s.nu.head<3>().cross(s.nu.segment<3>(3));  // Eq. 39
    const Vec6 lhs = os.Lambda * xdd + os.b;
    const Vec6 rhs = os.JbarT * tau;
    w.add((lhs - rhs).norm() / std::max(1.0, rhs.norm()));
  }
  expectWithin({&w});
}

// Measured worst: Table 2 1.8e-6 / 1.9e-6 / 3.3e-6 (Lambda~ / J~T / b~), the direct closed form 5.0e-14 / 4.0e-14 /
// 4.1e-14. Table 2's error here is not round-off but the big-ground-inertia model's O(1/M) error at the heuristic
// mass on these random trees (the quadruped's mid-stance state reaches 1e-9 at Eq. 58, tests/cli), a deterministic
// function of the states that round-off moves by ~1e-9 of itself: a 3-5x margin is safe there, and 100x would
// loosen the old 1e-5. The direct form is round-off: ~100x.
TEST(OperationalSpace, ClosedChainRecursiveMatchesClosedFormAtHeuristicGroundMass) {
  std::mt19937 rng(43);
  Worst rL{"Table 2 Lambda~", 1e-5}, rJ{"Table 2 J~T", 1e-5}, rB{"Table 2 b~", 1e-5}, dL{"direct Lambda~", 5e-12},
      dJ{"direct J~T", 4e-12}, dB{"direct b~", 4e-12};
  for (const Case& c : cases()) {
    const Model& m = c.model;
    DynamicsWorkspace ws(m);
    ClosedFormWorkspace cf(m, 6);
    const double M = groundMassHeuristic(m);
    for (int t = 0; t < 10; ++t) {
      const RobotState s = pinnedState(m, c.contacts, rng);
      OperationalSpace rec(m.nv), ref(m.nv), direct(m.nv);
      oscClosedRecursive(m, ws, s.q, s.nu, c.contacts, M, rec);
      oscClosedClosedForm(m, cf, s.q, s.nu, c.contacts, ref);
      oscClosedDirect(m, ws, s.q, s.nu, c.contacts, direct);
      rL.add(relErr(rec.Lambda, ref.Lambda));
      rJ.add(relErr(rec.JbarT, ref.JbarT));
      rB.add(relErr(rec.b, ref.b));
      dL.add(relErr(direct.Lambda, ref.Lambda));
      dJ.add(relErr(direct.JbarT, ref.JbarT));
      dB.add(relErr(direct.b, ref.b));
    }
  }
  expectWithin({&rL, &rJ, &rB, &dL, &dJ, &dB});
}

// Fig. 7: the approximation error falls like 1/M until rounding takes over.
TEST(OperationalSpace, ClosedChainErrorFallsWithGroundMass) {
  std::mt19937 rng(44);
  const Case c = cases()[0];
  const Model& m = c.model;
  DynamicsWorkspace ws(m);
  ClosedFormWorkspace cf(m, 6);
  const RobotState s = pinnedState(m, c.contacts, rng);
  OperationalSpace ref(m.nv), rec(m.nv);
  oscClosedClosedForm(m, cf, s.q, s.nu, c.contacts, ref);
  double previous = 1e300;
  for (double M : {1e0, 1e1, 1e2, 1e3, 1e4, 1e5}) {
    oscClosedRecursive(m, ws, s.q, s.nu, c.contacts, M * m.totalMass(), rec);
    const double err = relErr(rec.Lambda, ref.Lambda);
    EXPECT_LT(err, 0.5 * previous) << "ground mass " << M;
    previous = err;
  }
}

// Physics check of the closed chain: with the feet pinned, solve the constrained forward dynamics as a KKT
// system [H -Jc^T; Jc 0][nudot; F] = [tau - C - G; -Jcdot nu] and confirm Lambda~ xdd + b~ = J~^T S^T tau.
// Measured worst relative residual 2.3e-7 (the same O(1/M) model error as above; tolerance kept at 1e-5, 44x).
TEST(OperationalSpace, ClosedChainPredictsConstrainedForwardDynamics) {
  std::mt19937 rng(45);
  Worst w{"closed-chain residual", 1e-5};
  for (const Case& c : cases()) {
    const Model& m = c.model;
    DynamicsWorkspace ws(m);
    const RobotState s = pinnedState(m, c.contacts, rng);
    const int n = m.nv, k = 3 * static_cast<int>(c.contacts.size());
    Eigen::VectorXd CG(n);
    nonlinearEffects(m, ws, s.q, s.nu, CG);
    crba(m, ws, s.q, true);
    Eigen::MatrixXd Jc(k, n);
    Eigen::VectorXd JcdNu(k);
    for (size_t j = 0; j < c.contacts.size(); ++j) {
      Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n);
      pointJacobianWorld(m, ws, c.contacts[j], J);
      Jc.middleRows(3 * j, 3) = J;
      JcdNu.segment<3>(3 * j) = pointBiasAccelerationWorld(m, ws, c.contacts[j]);
    }
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
    tau.tail(n - 6) = 20 * Eigen::VectorXd::Random(n - 6);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
    K.topLeftCorner(n, n) = ws.H;
    K.topRightCorner(n, k) = -Jc.transpose();
    K.bottomLeftCorner(k, n) = Jc;
    Eigen::VectorXd r(n + k);
    r << tau - CG, -JcdNu;
    const Eigen::VectorXd sol = K.fullPivLu().solve(r);
    Vec6 xdd = sol.head<6>();
    xdd.tail<3>() += s.nu.head<3>().cross(s.nu.segment<3>(3));
    OperationalSpace os(n);
    oscClosedRecursive(m, ws, s.q, s.nu, c.contacts, groundMassHeuristic(m), os);
    const Vec6 rhs = os.JbarT * tau;
    w.add((os.Lambda * xdd + os.b - rhs).norm() / std::max(1.0, rhs.norm()));
  }
  expectWithin({&w});
}

}  // namespace
