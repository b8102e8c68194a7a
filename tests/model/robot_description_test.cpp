// Leg kinematics and the robot description: FK against the URDF's own kinematics (urdf_spec.hpp's 4x4 transforms,
// none of the project's code), IK round trips to 1e-9, joint roles and signs against the generator's ground truth.
#include "gaittune/model/robot_description.hpp"

#include <gtest/gtest.h>

#include <random>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/model/urdf.hpp"
#include "model/random_quadruped.hpp"

namespace gaittune {
namespace {

using testing::Pose;
using testing::RandomQuadruped;

const std::string kSrc = GAITTUNE_SOURCE_DIR;

// Foot position relative to the ab/ad joint, torso coordinates, from the spec's own transforms.
Vec3 specFoot(const testing::TreeSpec& s, const testing::RandomLegTruth& T, const Vec3& q) {
  std::map<std::string, double> qs;
  for (const auto& j : s.joints)
    if (j.type != "fixed") qs[j.name] = 0;
  qs[T.abad] = q[0];
  qs[T.hip] = q[1];
  qs[T.knee] = q[2];
  const auto poses = s.linkPoses(Pose{}, qs);
  int foot = -1, hip = -1;
  for (size_t i = 0; i < s.links.size(); ++i)
    if (s.links[i].name == T.foot) foot = static_cast<int>(i);
  for (const auto& j : s.joints)
    if (j.name == T.abad) hip = j.child;
  return poses[foot].p - poses[hip].p;
}

TEST(LegKinematics, BuiltInLegsAreInLineAndMatchTheModelsKinematics) {
  const Model m = loadUrdf(kSrc + "/models/quadruped.urdf");
  const auto legs = describeLegs(m, findFootFrames(m));
  DynamicsWorkspace ws(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& L : legs) {
    EXPECT_TRUE(L.chain.inLine) << L.corner;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(L.sign[i], 1.0) << L.corner << " joint " << i;
    EXPECT_NEAR(L.reach, 0.64, 1e-12);
    EXPECT_EQ(L.root, L.chain.abadOrigin);
    for (int k = 0; k < 50; ++k) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
      q[3] = 1;
      const Vec3 ql(0.4 * u(rng), 0.5 + 0.8 * u(rng), 1.2 + 0.6 * u(rng));
      for (int i = 0; i < 3; ++i) q[7 + L.joint[i]] = ql[i];
      forwardKinematics(m, ws, q);
      const Vec3 ref = framePositionWorld(m, ws, L.chain.foot) - L.chain.abadOrigin;
      EXPECT_LT((legFootPosition(L.chain, ql) - ref).norm(), 1e-12);
      // closed-form inverse back to the same angles (the knee is on its flexed branch)
      const LegInverseResult r = legInverseFromRoot(L, ref);
      EXPECT_TRUE(r.converged);
      EXPECT_LT((r.q - ql).norm(), 1e-9) << L.corner;
    }
  }
}

TEST(LegKinematics, RandomLegsForwardMatchesTheUrdfAndInverseRoundTrips) {
  int trials = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const RandomQuadruped rq = testing::randomQuadruped(seed);
    const Model m = loadUrdfString(rq.spec.xml(), "random_quadruped");
    const auto legs = describeLegs(m, findFootFrames(m));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int c = 0; c < 4; ++c) {
      const LegDescription& L = legs[c];
      const auto& T = rq.legs[c];
      ASSERT_EQ(L.corner, T.corner);
      EXPECT_FALSE(L.chain.inLine);
      for (int k = 0; k < 10; ++k) {
        // a trot-like pose in canonical angles, converted to the URDF's joint coordinates
        const double a = 0.3 * u(rng), f = 0.9 + 0.5 * u(rng), kneeBack = T.kneeBackward ? 1 : -1;
        const double h = kneeBack * f / 2 + 0.4 * u(rng);
        Vec3 q(L.sign[0] * a, 0, L.kneeFromFlexion(f));
        // hip: canonical angle from the thigh-down reference (the zero pose hangs the leg down here)
        q[1] = L.sign[1] * h;
        const Vec3 p = legFootPosition(L.chain, q);
        EXPECT_LT((p - specFoot(rq.spec, T, q)).norm(), 1e-12) << "seed " << seed << " leg " << T.corner;
        Vec3 pj;
        Mat3 J;
        legFootJacobian(L.chain, q, pj, J);
        // finite-difference Jacobian
        for (int i = 0; i < 3; ++i) {
          Vec3 dq = Vec3::Zero();
          dq[i] = 1e-6;
          const Vec3 fd = (legFootPosition(L.chain, q + dq) - legFootPosition(L.chain, q - dq)) / 2e-6;
          EXPECT_LT((fd - J.col(i)).norm(), 1e-7);
        }
        const LegInverseResult r = legInverseFromRoot(L, p - (L.root - L.chain.abadOrigin));
        EXPECT_TRUE(r.converged) << "seed " << seed << " leg " << T.corner << " error " << r.error;
        EXPECT_LT((legFootPosition(L.chain, r.q) - p).norm(), 1e-9);
        EXPECT_GT(L.flexion(r.q[2]), 0) << "the inverse stays on the knee's flexed branch";
        ++trials;
      }
    }
  }
  EXPECT_EQ(trials, 40 * 4 * 10);
}

TEST(RobotDescription, RolesAndSignsFromTheGeometryNotTheNames) {
  for (unsigned seed = 100; seed < 140; ++seed) {
    const RandomQuadruped rq = testing::randomQuadruped(seed);
    const Model m = loadUrdfString(rq.spec.xml(), "random_quadruped");
    const auto legs = describeLegs(m, findFootFrames(m));
    for (int c = 0; c < 4; ++c) {
      const auto& L = legs[c];
      const auto& T = rq.legs[c];
      EXPECT_EQ(L.corner, T.corner);
      EXPECT_EQ(m.bodies[L.joint[0] + 1].jointName, T.abad);
      EXPECT_EQ(m.bodies[L.joint[1] + 1].jointName, T.hip);
      EXPECT_EQ(m.bodies[L.joint[2] + 1].jointName, T.knee);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(L.sign[i], T.sign[i]) << "seed " << seed << " " << T.corner << " " << i;
      EXPECT_EQ(L.pair, (c == 0 || c == 3) ? 0 : 1);
      EXPECT_EQ(L.front, c < 2);
      EXPECT_EQ(L.left, c % 2 == 0);
    }
  }
}

TEST(RobotDescription, SecondQuadrupedRolesSignsAndRoundTrips) {
  // models/README.md, "Dimensions and joint frames": HAA about +x on left legs and -x on right ones, HFE about +y
  // everywhere, front knees bend with negative KFE (backward), hind knees with positive KFE (forward); reach
  // 0.25 + 0.25 m; the hip-swing joints 0.07 m outward of the ab/ad axes.
  const Model m = loadUrdf(kSrc + "/models/quadruped_b.urdf");
  const auto legs = describeLegs(m, findFootFrames(m));
  const double abad[4] = {1, -1, 1, -1}, knee[4] = {-1, -1, 1, 1};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int c = 0; c < 4; ++c) {
    const auto& L = legs[c];
    EXPECT_EQ(m.frames[L.chain.foot].name, std::string(c == 0 ? "LF" : c == 1 ? "RF" : c == 2 ? "LH" : "RH") + "_FOOT");
    EXPECT_EQ(L.sign[0], abad[c]) << L.corner;
    EXPECT_EQ(L.sign[1], 1) << L.corner;
    EXPECT_EQ(L.sign[2], knee[c]) << L.corner;
    EXPECT_EQ(L.kneeBackward(), c < 2) << L.corner;
    EXPECT_NEAR(L.reach, 0.5, 1e-9) << L.corner;
    EXPECT_NEAR(L.root.y() - L.chain.abadOrigin.y(), L.left ? 0.07 : -0.07, 1e-9) << L.corner;
    EXPECT_FALSE(L.chain.inLine) << "the offset leg takes the Newton inverse";
    for (int k = 0; k < 100; ++k) {
      const double f = 1.1 + 0.6 * u(rng);
      const Vec3 q(0.2 * u(rng), L.sign[1] * ((L.kneeBackward() ? 1 : -1) * f / 2 + 0.5 * u(rng)),
                   L.kneeFromFlexion(f));
      const Vec3 p = legFootPosition(L.chain, q);
      const LegInverseResult r = legInverseFromRoot(L, p - (L.root - L.chain.abadOrigin));
      ASSERT_TRUE(r.converged) << L.corner << " error " << r.error;
      EXPECT_LT((r.q - q).norm(), 1e-9) << L.corner << ": the same joint angles, on the knee's branch";
    }
  }
}

TEST(RobotDescription, FootFramesAnyCaseOnePerLeg) {
  const Model m = loadUrdf(kSrc + "/models/quadruped.urdf");
  const auto feet = findFootFrames(m);
  ASSERT_EQ(feet.size(), 4u);
  EXPECT_EQ(m.frames[feet[0]].name, "lf_foot");
  const RandomQuadruped rq = testing::randomQuadruped(7);
  const Model r = loadUrdfString(rq.spec.xml(), "random_quadruped");
  EXPECT_EQ(findFootFrames(r).size(), 4u);  // lf_FOOT ... (upper case), the *_fixed frames ignored
}

TEST(RobotDescription, RefusesWhatIsNotAFourLeggedThreeJointTree) {
  const Model hex = loadUrdf(kSrc + "/models/test/hexapod.urdf");
  try {
    describeLegs(hex, findFootFrames(hex));
    FAIL() << "a hexapod passed as a quadruped";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("four foot frames (found 6"), std::string::npos) << e.what();
  }
  const Model chain = loadUrdf(kSrc + "/models/test/serial_chain.urdf");
  EXPECT_THROW(describeLegs(chain, findFootFrames(chain)), InputError);
}

}  // namespace
}  // namespace gaittune
