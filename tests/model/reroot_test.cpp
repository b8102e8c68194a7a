// Re-rooting (paper Sec. 4.3): the re-rooted tree is the same mechanism. Checked through physics that does not
// depend on the numbering: total mass, kinetic and potential energy, world poses of every frame and, with the
// same joint torques, the same joint accelerations (forward dynamics); and re-rooting back restores the model.
#include "gaittune/model/reroot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/aba.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/reroot_state.hpp"
#include "gaittune/model/urdf.hpp"

namespace gaittune {
namespace {

const std::string kModels = std::string(GAITTUNE_SOURCE_DIR) + "/models/";

RobotState randomState(const Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1), p(-1, 1);
  std::normal_distribution<double> n(0, 1);
  RobotState s = RobotState::neutral(m);
  s.q.head<3>() = Vec3(p(rng), p(rng), 0.5 + p(rng));
  s.setBaseOrientation(Quat(n(rng), n(rng), n(rng), n(rng)).normalized());
  for (int i = 1; i < m.numBodies(); ++i) {
    const JointLimits& l = m.bodies[i].limits;
    const double lo = std::max(l.lower, -3.0), hi = std::min(l.upper, 3.0);
    s.q[m.bodies[i].qIndex] = lo + (hi - lo) * u(rng);
  }
  for (int k = 0; k < m.nv; ++k) s.nu[k] = n(rng);
  return s;
}

double jointValue(const Model& m, const RobotState& s, const std::string& joint) {
  return s.q[m.bodies[m.jointBody(joint)].qIndex];
}

// Checks the re-rooted model against the original on `trials` random states.
void expectSamePhysics(const Model& orig, const RerootedModel& rr, unsigned seed, int trials) {
  const Model& m2 = rr.model;
  ASSERT_EQ(m2.numBodies(), orig.numBodies());
  ASSERT_EQ(m2.nv, orig.nv);
  ASSERT_EQ(m2.frames.size(), orig.frames.size());
  EXPECT_NEAR(m2.totalMass(), orig.totalMass(), 1e-12 * orig.totalMass());
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  DynamicsWorkspace ws1(orig), ws2(m2);
  for (int t = 0; t < trials; ++t) {
    const RobotState s1 = randomState(orig, rng);
    const RobotState s2 = rerootState(orig, rr, s1);
    ASSERT_TRUE(s2.allFinite());
    EXPECT_NEAR(s2.baseOrientation().norm(), 1.0, 1e-12);
    forwardKinematics(orig, ws1, s1.q, s1.nu);
    forwardKinematics(m2, ws2, s2.q, s2.nu);
    const double T1 = kineticEnergy(orig, ws1), T2 = kineticEnergy(m2, ws2);
    EXPECT_NEAR(T2, T1, 1e-10 * (1 + T1));
    const double V1 = potentialEnergy(orig, ws1), V2 = potentialEnergy(m2, ws2);
    EXPECT_NEAR(V2, V1, 1e-10 * (1 + std::abs(V1)));
    EXPECT_LT((centerOfMassWorld(m2, ws2) - centerOfMassWorld(orig, ws1)).norm(), 1e-12);
    for (size_t f = 0; f < orig.frames.size(); ++f) {
      ASSERT_EQ(m2.frames[f].name, orig.frames[f].name);
      const int fi = static_cast<int>(f);
      EXPECT_LT((framePositionWorld(m2, ws2, fi) - framePositionWorld(orig, ws1, fi)).norm(), 1e-12)
          << orig.frames[f].name;
      EXPECT_LT((frameRotationWorld(m2, ws2, fi) - frameRotationWorld(orig, ws1, fi)).norm(), 1e-12)
          << orig.frames[f].name;
      EXPECT_LT((frameVelocityWorld(m2, ws2, fi) - frameVelocityWorld(orig, ws1, fi)).norm(), 1e-11)
          << orig.frames[f].name;
    }
    // Same joint torques (base free) -> same joint accelerations: the torque keeps its physical meaning.
    Eigen::VectorXd tau1 = Eigen::VectorXd::Zero(orig.nv), tau2 = Eigen::VectorXd::Zero(m2.nv);
    for (int i = 1; i < orig.numBodies(); ++i) {
      const double tau = 5 * n(rng);
      tau1[orig.bodies[i].vIndex] = tau;
      tau2[m2.bodies[m2.jointBody(orig.bodies[i].jointName)].vIndex] = tau;
    }
    Eigen::VectorXd a1(orig.nv), a2(m2.nv);
    aba(orig, ws1, s1.q, s1.nu, tau1, a1);
    aba(m2, ws2, s2.q, s2.nu, tau2, a2);
    for (int i = 1; i < orig.numBodies(); ++i) {
      const std::string& j = orig.bodies[i].jointName;
      const double qdd1 = a1[orig.bodies[i].vIndex], qdd2 = a2[m2.bodies[m2.jointBody(j)].vIndex];
      EXPECT_NEAR(qdd2, qdd1, 1e-8 * (1 + std::abs(qdd1))) << j;
    }
  }
}

void expectSameModel(const Model& a, const Model& b, double tol) {
  ASSERT_EQ(a.numBodies(), b.numBodies());
  for (int i = 0; i < a.numBodies(); ++i) {
    const Body &x = a.bodies[i], &y = b.bodies[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.jointName, y.jointName);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.jointType, y.jointType);
    EXPECT_EQ(x.reversed, y.reversed);
    if (i > 0) {
      EXPECT_LT((x.axis - y.axis).norm(), tol);
    }
    EXPECT_LT((x.Xtree.E - y.Xtree.E).norm(), tol);
    EXPECT_LT((x.Xtree.r - y.Xtree.r).norm(), tol);
    EXPECT_NEAR(x.inertia.m, y.inertia.m, tol);
    EXPECT_LT((x.inertia.h - y.inertia.h).norm(), tol);
    EXPECT_LT((x.inertia.Ibar - y.inertia.Ibar).norm(), tol);
    EXPECT_EQ(x.limits.lower, y.limits.lower);
    EXPECT_EQ(x.limits.upper, y.limits.upper);
    EXPECT_EQ(x.limits.effort, y.limits.effort);
    EXPECT_EQ(x.qIndex, y.qIndex);
  }
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t f = 0; f < a.frames.size(); ++f) {
    EXPECT_EQ(a.frames[f].name, b.frames[f].name);
    EXPECT_EQ(a.frames[f].body, b.frames[f].body);
    EXPECT_LT((a.frames[f].X_body.E - b.frames[f].X_body.E).norm(), tol);
    EXPECT_LT((a.frames[f].X_body.r - b.frames[f].X_body.r).norm(), tol);
  }
}

TEST(Reroot, QuadrupedAtAShank) {
  const Model quad = loadUrdf(kModels + "quadruped.urdf");
  const RerootedModel rr = reroot(quad, "lf_shank_link");
  const Model& m = rr.model;
  EXPECT_EQ(m.bodies[0].name, "lf_shank_link");
  EXPECT_EQ(m.bodies[0].jointType, JointType::Floating);
  // Fig. 4(b): shank -> thigh -> hip -> torso -> the other three legs.
  EXPECT_EQ(m.bodies[1].name, "lf_thigh_link");
  EXPECT_EQ(m.bodies[2].name, "lf_hip_link");
  EXPECT_EQ(m.bodies[3].name, "torso");
  EXPECT_EQ(m.bodies[1].jointName, "lf_knee");
  EXPECT_EQ(m.bodies[2].jointName, "lf_hip");
  EXPECT_EQ(m.bodies[3].jointName, "lf_abad");
  for (int i = 1; i <= 3; ++i) EXPECT_TRUE(m.bodies[i].reversed) << m.bodies[i].name;
  for (int i = 4; i < m.numBodies(); ++i) EXPECT_FALSE(m.bodies[i].reversed) << m.bodies[i].name;
  EXPECT_EQ(m.maxDepth(), 7);
  EXPECT_EQ(m.numJoints(), 12);
  // Joint names and limits survive.
  std::set<std::string> names1, names2;
  for (int i = 1; i < quad.numBodies(); ++i) names1.insert(quad.bodies[i].jointName);
  for (int i = 1; i < m.numBodies(); ++i) names2.insert(m.bodies[i].jointName);
  EXPECT_EQ(names1, names2);
  EXPECT_EQ(m.bodies[m.jointBody("lf_knee")].limits.lower, 0.15);
  // Index maps are inverse permutations.
  for (int i = 0; i < m.numBodies(); ++i) {
    EXPECT_EQ(rr.oldToNew[rr.newToOld[i]], i);
    EXPECT_EQ(m.bodies[i].name, quad.bodies[rr.newToOld[i]].name);
  }
  // The feet stay frames, with their indices.
  EXPECT_EQ(m.frameIndex("lf_foot"), quad.frameIndex("lf_foot"));
  EXPECT_EQ(m.frames[m.frameIndex("lf_foot")].body, 0);
  expectSamePhysics(quad, rr, 11, 20);
}

TEST(Reroot, StateConversionKeepsJointValuesAndRoundTrips) {
  const Model quad = loadUrdf(kModels + "quadruped.urdf");
  const RerootedModel rr = reroot(quad, "rh_thigh_link");
  const RerootedModel back = reroot(rr.model, rr.oldToNew[0]);
  std::mt19937 rng(5);
  for (int t = 0; t < 10; ++t) {
    const RobotState s = randomState(quad, rng);
    const RobotState s2 = rerootState(quad, rr, s);
    for (int i = 1; i < quad.numBodies(); ++i) {
      const std::string& j = quad.bodies[i].jointName;
      EXPECT_EQ(jointValue(rr.model, s2, j), jointValue(quad, s, j));
    }
    const RobotState s3 = rerootState(rr.model, back, s2);
    EXPECT_LT((s3.q.head<3>() - s.q.head<3>()).norm(), 1e-12);
    EXPECT_NEAR(std::abs(s3.baseOrientation().dot(s.baseOrientation())), 1.0, 1e-12);
    EXPECT_LT((s3.q.tail(quad.nq - 7) - s.q.tail(quad.nq - 7)).norm(), 1e-15);
    EXPECT_LT((s3.nu - s.nu).norm(), 1e-11);
  }
}

TEST(Reroot, BackToTheOriginalRootRestoresTheModel) {
  for (const char* file : {"quadruped.urdf", "test/hexapod.urdf", "test/serial_chain.urdf"}) {
    SCOPED_TRACE(file);
    const Model orig = loadUrdf(kModels + file);
    for (int k = 0; k < orig.numBodies(); ++k) {
      const RerootedModel rr = reroot(orig, k);
      const RerootedModel back = reroot(rr.model, rr.oldToNew[0]);
      expectSameModel(back.model, orig, 1e-12);
    }
  }
}

TEST(Reroot, EveryBodyOfTheTestTrees) {
  // The serial chain reverses a prismatic joint and oblique axes; the hexapod a branch through a merged link.
  unsigned seed = 100;
  for (const char* file : {"test/serial_chain.urdf", "test/hexapod.urdf"}) {
    const Model orig = loadUrdf(kModels + file);
    for (int k = 0; k < orig.numBodies(); ++k) {
      SCOPED_TRACE(std::string(file) + " rerooted at " + orig.bodies[k].name);
      const RerootedModel rr = reroot(orig, k);
      EXPECT_EQ(rr.model.bodies[0].name, orig.bodies[k].name);
      expectSamePhysics(orig, rr, seed++, 3);
    }
  }
}

TEST(Reroot, RerootingTwiceComposes) {
  // Re-rooting a re-rooted tree again (reversed joints reversed once more, or not) is still the same mechanism.
  const Model hex = loadUrdf(kModels + "test/hexapod.urdf");
  const RerootedModel a = reroot(hex, "leg2_tibia");
  const RerootedModel b = reroot(a.model, "leg5_femur");
  // Compose the state conversions: hex -> a -> b, and compare b with the original directly.
  std::mt19937 rng(9);
  DynamicsWorkspace ws1(hex), ws3(b.model);
  for (int t = 0; t < 5; ++t) {
    const RobotState s1 = randomState(hex, rng);
    const RobotState s3 = rerootState(a.model, b, rerootState(hex, a, s1));
    forwardKinematics(hex, ws1, s1.q, s1.nu);
    forwardKinematics(b.model, ws3, s3.q, s3.nu);
    EXPECT_NEAR(kineticEnergy(b.model, ws3), kineticEnergy(hex, ws1), 1e-10);
    for (size_t f = 0; f < hex.frames.size(); ++f)
      EXPECT_LT((framePositionWorld(b.model, ws3, f) - framePositionWorld(hex, ws1, f)).norm(), 1e-12);
  }
}

TEST(Reroot, BadIndex) {
  const Model quad = loadUrdf(kModels + "quadruped.urdf");
  EXPECT_THROW(reroot(quad, 13), InputError);
  EXPECT_THROW(reroot(quad, -1), InputError);
  EXPECT_THROW(reroot(quad, "no_such_link"), InputError);
}

}  // namespace
}  // namespace gaittune
