// CRBA, RNEA, ABA and the Jacobians cross-checked against each other, energy and finite differences.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "gaittune/dynamics/aba.hpp"
#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/jacobians.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/rnea.hpp"
#include "random_trees.hpp"

using namespace gaittune;
using namespace gaittune::testing;

namespace {

std::vector<Model> trees() {
  return {randomTree({0, 1, 2, 3, 4, 5, 6}, 11),                   // serial chain with a prismatic joint
          randomTree({0, 1, 2, 0, 4, 5, 0, 7, 8, 0, 10, 11}, 12),  // quadruped-shaped
          randomTree({0, 1, 1, 3, 0, 5, 6, 6, 0}, 13)};            // irregular branching
}

TEST(Spatial, InertiaTransformMatchesMatrixCongruence) {
  std::mt19937 rng(1);
  const Inertia I = randomInertia(rng, 2.0);
  const Transform X = Transform::fromPose(randomRotation(rng), Vec3(0.3, -0.2, 0.5));
  const Mat6 ref = X.matrix().transpose() * I.matrix() * X.matrix();
  EXPECT_LT(relErr(I.transformedToParent(X).matrix(), ref), 1e-14);
  const Transform Y = Transform::fromPose(randomRotation(rng), Vec3(-0.1, 0.4, 0.2));
  EXPECT_LT(relErr((X * Y).matrix(), X.matrix() * Y.matrix()), 1e-14);
  EXPECT_LT(relErr(X.inverse().matrix(), X.matrix().inverse()), 1e-13);
}

TEST(RigidBody, KineticEnergyFromMassMatrixEqualsSumOverBodies) {
  std::mt19937 rng(2);
  for (const Model& m : trees()) {
    DynamicsWorkspace ws(m);
    for (int t = 0; t < 5; ++t) {
      const RobotState s = randomState(m, rng);
      crba(m, ws, s.q);
      forwardKinematics(m, ws, s.q, s.nu);
      const double T = kineticEnergy(m, ws);
      EXPECT_NEAR(0.5 * s.nu.dot(ws.H * s.nu), T, 1e-12 * std::max(1.0, T));
      EXPECT_LT((ws.H - ws.H.transpose()).norm(), 1e-12 * ws.H.norm());
    }
  }
}

TEST(RigidBody, RneaEqualsMassMatrixTimesAccelerationPlusBias) {
  std::mt19937 rng(3);
  for (const Model& m : trees()) {
    DynamicsWorkspace ws(m);
    for (int t = 0; t < 5; ++t) {
      const RobotState s = randomState(m, rng);
      Eigen::VectorXd nudot = Eigen::VectorXd::Random(m.nv), tau(m.nv), CG(m.nv);
      rnea(m, ws, s.q, s.nu, nudot, tau);
      nonlinearEffects(m, ws, s.q, s.nu, CG);
      crba(m, ws, s.q);
      EXPECT_LT(relErr(ws.H * nudot + CG, tau), 1e-12);
    }
  }
}

TEST(RigidBody, AbaInvertsRneaAndMatchesMassMatrixSolve) {
  std::mt19937 rng(4);
  for (const Model& m : trees()) {
    DynamicsWorkspace ws(m);
    for (int t = 0; t < 5; ++t) {
      const RobotState s = randomState(m, rng);
      Eigen::VectorXd tau = 10 * Eigen::VectorXd::Random(m.nv), nudot(m.nv), CG(m.nv), back(m.nv);
      aba(m, ws, s.q, s.nu, tau, nudot);
      nonlinearEffects(m, ws, s.q, s.nu, CG);
      crba(m, ws, s.q);
      const Eigen::VectorXd ref = ws.H.llt().solve(tau - CG);
      EXPECT_LT(relErr(nudot, ref), 1e-10);
      rnea(m, ws, s.q, s.nu, nudot, back);
      EXPECT_LT(relErr(back, tau), 1e-10);
    }
  }
}

TEST(RigidBody, ExternalForcesEnterAsJacobianTransposeTimesForce) {
  std::mt19937 rng(5);
  const Model m = randomTree({0, 1, 2, 0, 4, 5}, 21);
  DynamicsWorkspace ws(m);
  const RobotState s = randomState(m, rng);
  const int frame = m.frameIndex("tip3");
  const Vec3 F_W(3, -2, 7);
  forwardKinematics(m, ws, s.q, s.nu);
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, m.nv);
  pointJacobianWorld(m, ws, frame, J);
  // the same force as a body-frame spatial force on the tip's body
  const Frame& fr = m.frames[frame];
  for (auto& f : ws.fext) f.setZero();
  const Vec3 f_b = ws.X0[fr.body].E * F_W;
  ws.fext[fr.body] << fr.X_body.r.cross(f_b), f_b;
  Eigen::VectorXd nudot = Eigen::VectorXd::Random(m.nv), tauExt(m.nv), tau(m.nv);
  rnea(m, ws, s.q, s.nu, nudot, tauExt, true);
  rnea(m, ws, s.q, s.nu, nudot, tau, false);
  EXPECT_LT(relErr(tau - tauExt, J.transpose() * F_W), 1e-12);
}

TEST(Jacobians, PointJacobianAndBiasMatchFiniteDifferences) {
  std::mt19937 rng(6);
  for (const Model& m : trees()) {
    DynamicsWorkspace ws(m), wsp(m), wsm(m);
    const RobotState s = randomState(m, rng);
    const int frame = static_cast<int>(m.frames.size()) - 1;
    forwardKinematics(m, ws, s.q, s.nu);
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, m.nv), Jp(3, m.nv), Jm(3, m.nv);
    pointJacobianWorld(m, ws, frame, J);
    const double h = 1e-6;
    forwardKinematics(m, wsp, integrateConfiguration(m, s.q, s.nu, h));
    forwardKinematics(m, wsm, integrateConfiguration(m, s.q, s.nu, -h));
    const Vec3 fd = (framePositionWorld(m, wsp, frame) - framePositionWorld(m, wsm, frame)) / (2 * h);
    EXPECT_LT((J * s.nu - fd).norm(), 1e-7 * std::max(1.0, fd.norm()));
    EXPECT_LT((frameVelocityWorld(m, ws, frame) - J * s.nu).norm(), 1e-12);
    // Jdot nu: derivative of J(q) nu along nu with nudot = 0 (nu held constant in body coordinates)
    forwardKinematics(m, wsp, integrateConfiguration(m, s.q, s.nu, h), s.nu);
    forwardKinematics(m, wsm, integrateConfiguration(m, s.q, s.nu, -h), s.nu);
    pointJacobianWorld(m, wsp, frame, Jp);
    pointJacobianWorld(m, wsm, frame, Jm);
    const Vec3 fdBias = (Jp - Jm) * s.nu / (2 * h);
    EXPECT_LT((pointBiasAccelerationWorld(m, ws, frame) - fdBias).norm(), 1e-6 * std::max(1.0, fdBias.norm()));
  }
}

TEST(Jacobians, BodyJacobianGivesBodyVelocity) {
  std::mt19937 rng(7);
  for (const Model& m : trees()) {
    DynamicsWorkspace ws(m);
    const RobotState s = randomState(m, rng);
    forwardKinematics(m, ws, s.q, s.nu);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, m.nv);
    for (int b = 0; b < m.numBodies(); ++b) {
      bodyJacobian(m, ws, b, J);
      EXPECT_LT((J * s.nu - ws.v[b]).norm(), 1e-12 * std::max(1.0, ws.v[b].norm()));
    }
  }
}

}  // namespace
