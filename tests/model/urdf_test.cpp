// URDF loader: the project's models, fixed-link merging and kinematics against an independent table-driven
// computation, and the error messages for bad input.
#include "gaittune/model/urdf.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <random>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/model/state.hpp"
#include "model/urdf_spec.hpp"

namespace gaittune {
namespace {

using ::testing::HasSubstr;

const std::string kModels = std::string(GAITTUNE_SOURCE_DIR) + "/models/";

// The world-frame mass properties of a loaded model at its current kinematics: m, sum m c, inertia about O.
void modelMassProperties(const Model& model, const DynamicsWorkspace& ws, double& m, Vec3& h, Mat3& I0) {
  Inertia total;
  for (int i = 0; i < model.numBodies(); ++i) total = total + model.bodies[i].inertia.transformedToParent(ws.X0[i]);
  m = total.m;
  h = total.h;
  I0 = total.Ibar;
}

// ---------------------------------------------------------------------------------------------------------
// The quadruped (numbers from models/README.md, not from the loader).

TEST(QuadrupedModel, StructureMatchesThePaper) {
  const Model m = loadUrdf(kModels + "quadruped.urdf");
  EXPECT_EQ(m.name, "quadruped");
  EXPECT_EQ(m.numBodies(), 13);  // N_B
  EXPECT_EQ(m.nv, 18);           // n
  EXPECT_EQ(m.nq, 19);
  EXPECT_EQ(m.numJoints(), 12);
  EXPECT_EQ(m.maxDepth(), 4);  // d
  EXPECT_NEAR(m.totalMass(), 76.0, 1e-12);
  EXPECT_EQ(m.bodies[0].name, "torso");
  // Legs in declaration order lf, rf, lh, rh, each hip -> thigh -> shank.
  const std::vector<std::string> legs = {"lf", "rf", "lh", "rh"};
  for (int k = 0; k < 4; ++k) {
    const int hip = 1 + 3 * k;
    EXPECT_EQ(m.bodies[hip].name, legs[k] + "_hip_link");
    EXPECT_EQ(m.bodies[hip + 1].name, legs[k] + "_thigh_link");
    EXPECT_EQ(m.bodies[hip + 2].name, legs[k] + "_shank_link");
    EXPECT_EQ(m.bodies[hip].jointName, legs[k] + "_abad");
    EXPECT_EQ(m.bodies[hip + 1].jointName, legs[k] + "_hip");
    EXPECT_EQ(m.bodies[hip + 2].jointName, legs[k] + "_knee");
    EXPECT_EQ(m.bodies[hip].parent, 0);
    EXPECT_EQ(m.bodies[hip + 1].parent, hip);
    EXPECT_EQ(m.bodies[hip + 2].parent, hip + 1);
    EXPECT_TRUE(m.bodies[hip].axis.isApprox(Vec3::UnitX()));
    EXPECT_TRUE(m.bodies[hip + 1].axis.isApprox(Vec3::UnitY()));
    EXPECT_TRUE(m.bodies[hip + 2].axis.isApprox(-Vec3::UnitY()));
    // Foot frame at the shank tip, 0.32 m down the shank.
    const Frame& foot = m.frames[m.frameIndex(legs[k] + "_foot")];
    EXPECT_EQ(foot.body, hip + 2);
    EXPECT_TRUE(foot.X_body.r.isApprox(Vec3(0, 0, -0.32)));
    EXPECT_TRUE(foot.X_body.E.isApprox(Mat3::Identity()));
    // Limits: knee stops 0.15 .. 2.3 rad, hip swing effort >= 300 N m (what the 3.6 m/s trot needs, models/README.md).
    EXPECT_DOUBLE_EQ(m.bodies[hip + 2].limits.lower, 0.15);
    EXPECT_DOUBLE_EQ(m.bodies[hip + 2].limits.upper, 2.3);
    EXPECT_GE(m.bodies[hip + 1].limits.effort, 300.0);
    EXPECT_NEAR(m.bodies[hip].limits.effort, 200.0, 1e-12);
    EXPECT_NEAR(m.bodies[hip + 2].limits.effort, 400.0, 1e-12);
    for (int b = hip; b < hip + 3; ++b) EXPECT_LT(m.bodies[b].limits.velocity, 100.0);
  }
  // One frame per URDF link: torso + 4 x (hip, thigh, shank, foot).
  EXPECT_EQ(m.frames.size(), 17u);
}

TEST(QuadrupedModel, MassesAndInertiasAsDocumented) {
  const Model m = loadUrdf(kModels + "quadruped.urdf");
  // Torso: 56 kg box 1.2 x 0.35 x 0.15 m, I = m/12 (b^2 + c^2, ...).
  const Inertia& torso = m.bodies[0].inertia;
  EXPECT_NEAR(torso.m, 56.0, 1e-12);
  EXPECT_NEAR(torso.Ibar(0, 0), 56.0 / 12 * (0.35 * 0.35 + 0.15 * 0.15), 1e-9);
  EXPECT_NEAR(torso.Ibar(1, 1), 56.0 / 12 * (1.2 * 1.2 + 0.15 * 0.15), 1e-9);
  EXPECT_NEAR(torso.Ibar(2, 2), 56.0 / 12 * (1.2 * 1.2 + 0.35 * 0.35), 1e-9);
  EXPECT_NEAR(torso.h.norm(), 0.0, 1e-15);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(m.bodies[1 + 3 * k].inertia.m, 1.0, 1e-12);
    EXPECT_NEAR(m.bodies[2 + 3 * k].inertia.m, 3.0, 1e-12);
    EXPECT_NEAR(m.bodies[2 + 3 * k].inertia.com().z(), -0.16, 1e-12);
    // Shank 0.9 kg rod (COM 0.16 m down) + foot 0.1 kg sphere at 0.32 m, merged: 1.0 kg, COM 0.176 m down.
    const Inertia& shank = m.bodies[3 + 3 * k].inertia;
    EXPECT_NEAR(shank.m, 1.0, 1e-12);
    EXPECT_TRUE(shank.com().isApprox(Vec3(0, 0, -(0.9 * 0.16 + 0.1 * 0.32)), 1e-12));
    const double rod = 0.9 * (3 * 0.02 * 0.02 + 0.32 * 0.32) / 12, ball = 0.4 * 0.1 * 0.025 * 0.025;
    const double Ixx = rod + 0.9 * 0.016 * 0.016 + ball + 0.1 * 0.144 * 0.144;
    const Mat3 Ic = shank.inertiaAtCom();
    EXPECT_NEAR(Ic(0, 0), Ixx, 1e-12);
    EXPECT_NEAR(Ic(1, 1), Ixx, 1e-12);
    EXPECT_NEAR(Ic(2, 2), 0.9 * 0.02 * 0.02 / 2 + ball, 1e-12);
  }
}

TEST(QuadrupedModel, StandPoseStandsAtSixtyCentimetresWithFeetUnderTheHips) {
  const Model m = loadUrdf(kModels + "quadruped.urdf");
  const YAML::Node cfg = YAML::LoadFile(kModels + "quadruped.yaml");
  const double height = cfg["stand_height"].as<double>();
  EXPECT_DOUBLE_EQ(height, 0.60);
  RobotState s = RobotState::neutral(m);
  s.q[2] = height;
  ASSERT_TRUE(cfg["stand_pose"].IsMap());
  ASSERT_TRUE(cfg["trot_ranges"].IsMap());
  EXPECT_EQ(cfg["stand_pose"].size(), 12u);
  EXPECT_EQ(cfg["trot_ranges"].size(), 12u);
  for (const auto& kv : cfg["stand_pose"]) {
    const Body& b = m.bodies[m.jointBody(kv.first.as<std::string>())];
    const double q = kv.second.as<double>();
    s.q[b.qIndex] = q;
    EXPECT_GE(q, b.limits.lower) << b.jointName;
    EXPECT_LE(q, b.limits.upper) << b.jointName;
    const auto range = cfg["trot_ranges"][b.jointName];
    ASSERT_TRUE(range && range.IsSequence() && range.size() == 2) << b.jointName;
    const double lo = range[0].as<double>(), hi = range[1].as<double>();
    EXPECT_LT(lo, hi);
    EXPECT_GE(lo, b.limits.lower) << b.jointName;
    EXPECT_LE(hi, b.limits.upper) << b.jointName;
    EXPECT_GE(q, lo) << b.jointName;  // standing is part of a trot
    EXPECT_LE(q, hi) << b.jointName;
  }
  DynamicsWorkspace ws(m);
  forwardKinematics(m, ws, s.q);
  const std::map<std::string, Vec3> hips = {
      {"lf", {0.5, 0.225, 0}}, {"rf", {0.5, -0.225, 0}}, {"lh", {-0.5, 0.225, 0}}, {"rh", {-0.5, -0.225, 0}}};
  for (const auto& [leg, hip] : hips) {
    const Vec3 foot = framePositionWorld(m, ws, m.frameIndex(leg + "_foot"));
    // Sphere centre r = 0.025 m above the ground, straight below the hip.
    EXPECT_NEAR(foot.x(), hip.x(), 1e-5) << leg;
    EXPECT_NEAR(foot.y(), hip.y(), 1e-12) << leg;
    EXPECT_NEAR(foot.z(), 0.025, 1e-5) << leg;
    // Knee behind the hip-foot line (knees point backward), at half the leg's height.
    const Vec3 knee = framePositionWorld(m, ws, m.frameIndex(leg + "_shank_link"));
    EXPECT_LT(knee.x(), hip.x() - 0.1) << leg;
    EXPECT_NEAR(knee.z(), height - 0.575 / 2, 1e-5) << leg;
  }
  // Left-right symmetric; the backward knees put the COM slightly behind the torso centre.
  const Vec3 com = centerOfMassWorld(m, ws);
  EXPECT_NEAR(com.y(), 0, 1e-12);
  EXPECT_LT(com.x(), 0);
  EXPECT_GT(com.x(), -0.05);
}

// models/README.md "Poses" works the stand out by hand: knee = 2 acos(0.575 / 0.64) = 0.909197 rad, hip = knee / 2,
// each knee (shank link origin) at hip x - 0.1405, z 0.3125, and the whole-robot COM at (-0.0144, 0, 0.5538). The
// expectations are that derivation, from the mass table (torso 56 kg at the hips' height; per leg a 1.0 kg hip link
// on the ab/ad axis, a 3.0 kg thigh with its COM mid-length, a 1.0 kg shank body with its COM 0.176 m from the knee
// towards the foot), not the loader's numbers.
TEST(QuadrupedModel, StandPoseKneesAndComAreWhereTheReadmeWorksThemOut) {
  const Model m = loadUrdf(kModels + "quadruped.urdf");
  const YAML::Node cfg = YAML::LoadFile(kModels + "quadruped.yaml");
  const double h = 0.60, knee = 2 * std::acos(0.575 / 0.64), hip = knee / 2;
  EXPECT_NEAR(knee, 0.909197, 1e-6);
  RobotState s = RobotState::neutral(m);
  s.q[2] = h;
  for (const auto& kv : cfg["stand_pose"]) {
    const Body& b = m.bodies[m.jointBody(kv.first.as<std::string>())];
    const double q = kv.second.as<double>();
    const std::string role = b.jointName.substr(b.jointName.find('_') + 1);
    EXPECT_NEAR(q, role == "knee" ? knee : role == "hip" ? hip : 0.0, 1e-6) << b.jointName;
    s.q[b.qIndex] = q;
  }
  DynamicsWorkspace ws(m);
  forwardKinematics(m, ws, s.q);
  // Thigh from the hip at angle `hip` behind the vertical; the shank from the knee straight to the foot below the hip.
  const Vec3 kneeOffset(-0.32 * std::sin(hip), 0, -0.32 * std::cos(hip));
  EXPECT_NEAR(kneeOffset.x(), -0.1405, 1e-4);
  EXPECT_NEAR(h + kneeOffset.z(), 0.3125, 1e-4);
  const Vec3 footOffset(0, 0, -0.575);
  Vec3 mc = 56.0 * Vec3(0, 0, h);
  for (const char* leg : {"lf", "rf", "lh", "rh"}) {
    const Vec3 hipW = framePositionWorld(m, ws, m.frameIndex(std::string(leg) + "_hip_link"));
    // "hip (ab/ad joint) positions in the torso frame (±0.50, ±0.225, 0) m"
    EXPECT_LT((hipW - Vec3(leg[1] == 'f' ? 0.5 : -0.5, leg[0] == 'l' ? 0.225 : -0.225, h)).norm(), 1e-12) << leg;
    const Vec3 kneeW = framePositionWorld(m, ws, m.frameIndex(std::string(leg) + "_shank_link"));
    // 1e-6 m: quadruped.yaml writes the angles to 6 decimals.
    EXPECT_LT((kneeW - hipW - kneeOffset).norm(), 1e-6) << leg << ": " << kneeW.transpose();
    mc += 1.0 * hipW + 3.0 * (hipW + kneeOffset / 2) +
          1.0 * (hipW + kneeOffset + 0.176 / 0.32 * (footOffset - kneeOffset));
  }
  const Vec3 com = centerOfMassWorld(m, ws);
  EXPECT_LT((com - mc / 76.0).norm(), 1e-6) << com.transpose() << " against " << (mc / 76.0).transpose();
  EXPECT_NEAR(com.x(), -0.0144, 1e-4);
  EXPECT_NEAR(com.z(), 0.5538, 1e-4);
}

// models/README.md's "Limits" table and the trot_ranges it derives, as the URDF and quadruped.yaml hold them.
TEST(QuadrupedModel, LimitsAndTrotRangesAreTheReadmesTables) {
  const Model m = loadUrdf(kModels + "quadruped.urdf");
  const YAML::Node ranges = YAML::LoadFile(kModels + "quadruped.yaml")["trot_ranges"];
  struct Row {
    const char* role;
    double lower, upper, effort, velocity, trotLo, trotHi;
  };
  for (const Row& r : {Row{"abad", -0.5, 0.5, 200, 15, -0.15, 0.15}, Row{"hip", -1.2, 2.2, 350, 20, -0.3, 1.4},
                       Row{"knee", 0.15, 2.3, 400, 25, 0.7, 1.8}})
    for (const char* leg : {"lf", "rf", "lh", "rh"}) {
      const std::string joint = std::string(leg) + "_" + r.role;
      SCOPED_TRACE(joint);
      const JointLimits& l = m.bodies[m.jointBody(joint)].limits;
      EXPECT_EQ(l.lower, r.lower);
      EXPECT_EQ(l.upper, r.upper);
      EXPECT_EQ(l.effort, r.effort);
      EXPECT_EQ(l.velocity, r.velocity);
      EXPECT_EQ(ranges[joint][0].as<double>(), r.trotLo);
      EXPECT_EQ(ranges[joint][1].as<double>(), r.trotHi);
    }
}

TEST(QuadrupedModel, JointSignConventions) {
  // abad > 0 moves the foot to +y, hip > 0 moves the foot to -x, knee > 0 flexes (moves the foot forward
  // and up from the straight leg).
  const Model m = loadUrdf(kModels + "quadruped.urdf");
  DynamicsWorkspace ws(m);
  const int foot = m.frameIndex("rh_foot");
  auto footAt = [&](const std::string& joint, double q) {
    RobotState s = RobotState::neutral(m);
    s.q[m.bodies[m.jointBody(joint)].qIndex] = q;
    forwardKinematics(m, ws, s.q);
    return framePositionWorld(m, ws, foot);
  };
  const Vec3 straight = footAt("rh_knee", 0.0);
  EXPECT_NEAR(straight.z(), -0.64, 1e-12);
  EXPECT_GT(footAt("rh_abad", 0.2).y(), straight.y() + 0.1);
  EXPECT_LT(footAt("rh_hip", 0.2).x(), straight.x() - 0.1);
  const Vec3 flexed = footAt("rh_knee", 0.5);
  EXPECT_GT(flexed.x(), straight.x() + 0.1);
  EXPECT_GT(flexed.z(), straight.z());
}

// ---------------------------------------------------------------------------------------------------------
// Test trees.

TEST(TestTrees, SerialChainLoads) {
  const Model m = loadUrdf(kModels + "test/serial_chain.urdf");
  EXPECT_EQ(m.numBodies(), 8);
  EXPECT_EQ(m.nv, 13);
  EXPECT_EQ(m.maxDepth(), 8);
  EXPECT_NEAR(m.totalMass(), 9.9, 1e-12);
  int prismatic = 0;
  for (int i = 1; i < m.numBodies(); ++i) {
    EXPECT_EQ(m.bodies[i].parent, i - 1);
    EXPECT_NEAR(m.bodies[i].axis.norm(), 1.0, 1e-15);
    prismatic += m.bodies[i].jointType == JointType::Prismatic;
  }
  EXPECT_EQ(prismatic, 1);
  EXPECT_TRUE(m.bodies[3].axis.isApprox(Vec3(1, 0.5, 0).normalized()));
  // The continuous joint has no position limits.
  EXPECT_GT(m.bodies[m.jointBody("j5")].limits.upper, 1e100);
  // tool and tip merged into link7.
  EXPECT_EQ(m.frames[m.frameIndex("tool")].body, 7);
  EXPECT_EQ(m.frames[m.frameIndex("tip")].body, 7);
  EXPECT_NEAR(m.bodies[7].inertia.m, 0.6, 1e-12);
}

TEST(TestTrees, HexapodLoads) {
  const Model m = loadUrdf(kModels + "test/hexapod.urdf");
  EXPECT_EQ(m.numBodies(), 19);
  EXPECT_EQ(m.nv, 24);
  EXPECT_EQ(m.maxDepth(), 4);
  EXPECT_NEAR(m.totalMass(), 15.33, 1e-12);
  EXPECT_NEAR(m.bodies[0].inertia.m, 7.5, 1e-12);  // torso + payload
  for (int k = 1; k <= 6; ++k) {
    const std::string leg = "leg" + std::to_string(k);
    const int coxa = m.bodyIndex(leg + "_coxa"), femur = m.bodyIndex(leg + "_femur"),
              tibia = m.bodyIndex(leg + "_tibia");
    EXPECT_EQ(m.bodies[coxa].parent, 0);
    EXPECT_EQ(m.bodies[femur].parent, coxa);
    EXPECT_EQ(m.bodies[tibia].parent, femur);
    EXPECT_EQ(femur, coxa + 1);
    EXPECT_EQ(tibia, coxa + 2);
    EXPECT_EQ(m.frames[m.frameIndex(leg + "_foot")].body, tibia);
  }
  EXPECT_EQ(m.frames[m.frameIndex("leg2_housing")].body, m.bodyIndex("leg2_femur"));
  EXPECT_EQ(m.frames[m.frameIndex("payload")].body, 0);
}

// ---------------------------------------------------------------------------------------------------------
// Merging and kinematics against the table (independent 4x4 computation).

class RandomUrdf : public ::testing::TestWithParam<unsigned> {};

TEST_P(RandomUrdf, MergingPreservesMassComAndInertiaAndFramesFollowTheUrdf) {
  const testing::TreeSpec spec = testing::randomSpec(GetParam(), 14);
  const Model m = loadUrdfString(spec.xml(), "random.urdf");
  // Numbering: moving links in preorder, children by declaration order.
  const std::vector<std::string> order = spec.expectedBodyOrder();
  ASSERT_EQ(m.numBodies(), static_cast<int>(order.size()));
  for (int i = 0; i < m.numBodies(); ++i) EXPECT_EQ(m.bodies[i].name, order[i]);
  EXPECT_EQ(m.frames.size(), spec.links.size());

  std::mt19937 rng(GetParam() * 7919u + 1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 4; ++trial) {
    // Trial 0: the neutral state, base at the world origin (the plain "merging" check); then random states.
    RobotState s = RobotState::neutral(m);
    std::map<std::string, double> qByName;
    testing::Pose base;
    if (trial > 0) {
      s.q.head<3>() = Vec3(u(rng), u(rng), u(rng));
      s.setBaseOrientation(Quat(n(rng), n(rng), n(rng), n(rng)).normalized());
      base.p = s.q.head<3>();
      base.R = s.baseOrientation().toRotationMatrix();
    }
    for (const auto& j : spec.joints) {
      if (j.type == "fixed") continue;
      const double q = trial == 0 ? 0.0 : (j.type == "prismatic" ? 0.2 : 2.5) * u(rng);
      qByName[j.name] = q;
      s.q[m.bodies[m.jointBody(j.name)].qIndex] = q;
    }
    const std::vector<testing::Pose> T = spec.linkPoses(base, qByName);
    DynamicsWorkspace ws(m);
    forwardKinematics(m, ws, s.q);
    for (size_t li = 0; li < spec.links.size(); ++li) {
      const int f = m.frameIndex(spec.links[li].name);
      EXPECT_LT((framePositionWorld(m, ws, f) - T[li].p).norm(), 1e-12) << spec.links[li].name;
      EXPECT_LT((frameRotationWorld(m, ws, f) - T[li].R).norm(), 1e-12) << spec.links[li].name;
    }
    double mExp, mGot;
    Eigen::Vector3d hExp;
    Vec3 hGot;
    Eigen::Matrix3d IExp;
    Mat3 IGot;
    spec.massProperties(T, mExp, hExp, IExp);
    modelMassProperties(m, ws, mGot, hGot, IGot);
    EXPECT_NEAR(mGot, mExp, 1e-12);
    EXPECT_LT((hGot - hExp).norm(), 1e-12);
    EXPECT_LT((IGot - IExp).norm(), 1e-12 * (1 + IExp.norm()));
    EXPECT_LT((centerOfMassWorld(m, ws) - hExp / mExp).norm(), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomUrdf, ::testing::Values(1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u));

TEST(UrdfLoader, ChildrenFollowDeclarationOrderNotNames) {
  // Joints declared z, a, m: urdfdom's maps would give a, m, z.
  const std::string xml = R"(<robot name="order">
    <link name="root"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="z_link"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="a_link"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="m_link"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <!-- <joint name="commented_out" type="revolute"/> -->
    <joint name="z" type="continuous"><parent link="root"/><child link="z_link"/></joint>
    <joint name="a" type="continuous"><parent link="root"/><child link="a_link"/></joint>
    <joint name="m" type="continuous"><parent link="root"/><child link="m_link"/></joint>
  </robot>)";
  const Model m = loadUrdfString(xml, "order.urdf");
  ASSERT_EQ(m.numBodies(), 4);
  EXPECT_EQ(m.bodies[1].jointName, "z");
  EXPECT_EQ(m.bodies[2].jointName, "a");
  EXPECT_EQ(m.bodies[3].jointName, "m");
  // The URDF default axis is x.
  EXPECT_TRUE(m.bodies[1].axis.isApprox(Vec3::UnitX()));
}

TEST(UrdfLoader, MasslessFixedChildIsFine) {
  const std::string xml = R"(<robot name="r">
    <link name="base"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="marker"/>
    <joint name="mount" type="fixed"><parent link="base"/><child link="marker"/><origin xyz="0.1 0 0" rpy="0 0 1"/></joint>
  </robot>)";
  const Model m = loadUrdfString(xml, "ok.urdf");
  EXPECT_EQ(m.numBodies(), 1);
  EXPECT_EQ(m.nv, 6);
  EXPECT_NEAR(m.totalMass(), 2.0, 1e-15);
  EXPECT_EQ(m.frames[m.frameIndex("marker")].body, 0);
}

TEST(UrdfLoader, DummyRootTakesTheMassOfItsFixedTrunk) {
  // base_link without <inertial>, the trunk behind a fixed joint, a leg hanging off the trunk.
  const std::string xml = R"(<robot name="r">
    <link name="base_link"/>
    <link name="trunk"><inertial><origin xyz="0.1 0 0"/><mass value="3"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/></inertial></link>
    <link name="leg"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
    <joint name="fix" type="fixed"><parent link="base_link"/><child link="trunk"/><origin xyz="0 0 0.2"/></joint>
    <joint name="j" type="continuous"><parent link="trunk"/><child link="leg"/><origin xyz="0.3 0 0"/></joint>
  </robot>)";
  const Model m = loadUrdfString(xml, "dummy.urdf");
  ASSERT_EQ(m.numBodies(), 2);
  EXPECT_EQ(m.bodies[0].name, "base_link");
  EXPECT_NEAR(m.bodies[0].inertia.m, 3.0, 1e-15);
  EXPECT_TRUE(m.bodies[0].inertia.com().isApprox(Vec3(0.1, 0, 0.2), 1e-15));
  // The leg's joint hangs off the trunk: its origin composed through the fixed joint.
  EXPECT_TRUE(m.bodies[1].Xtree.r.isApprox(Vec3(0.3, 0, 0.2), 1e-15));
}

TEST(UrdfLoader, IndefinitePlaceholderTensorOnAFixedFrameIsMergedWithAWarning) {
  // mass 1e-6 and entries +-1e-6: eigenvalues 2e-6, 2e-6, -1e-6 (not a tensor any body has).
  const std::string xml = R"(<robot name="r">
    <link name="base"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="imu"><inertial><mass value="1e-6"/>
      <inertia ixx="1e-6" ixy="1e-6" ixz="1e-6" iyy="1e-6" iyz="-1e-6" izz="1e-6"/></inertial></link>
    <joint name="imu_joint" type="fixed"><parent link="base"/><child link="imu"/><origin xyz="0 0 0.1"/></joint>
  </robot>)";
  ::testing::internal::CaptureStderr();
  Model m;
  EXPECT_NO_THROW(m = loadUrdfString(xml, "imu.urdf"));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_THAT(err, HasSubstr("imu.urdf"));
  EXPECT_THAT(err, HasSubstr("link 'imu'"));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);
  EXPECT_NEAR(m.totalMass(), 2.0 + 1e-6, 1e-15);
  // Only the clipped placeholder was added: the base's tensor about its origin changes by < 1e-5 kg m^2.
  EXPECT_LT((m.bodies[0].inertia.Ibar - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-5);
  // On a moving link's own <inertial> the same tensor is still refused (NonPositiveDefiniteInertia below).
}

// ---------------------------------------------------------------------------------------------------------
// Bad input: each error names the file and the element.

// A minimal robot: base, one moving link behind joint "j"; the pieces are replaced to break it.
std::string robot(const std::string& jointType = "revolute", const std::string& childInertial = "",
                  const std::string& axis = "0 0 1", const std::string& limit = "") {
  const std::string inertial =
      childInertial.empty()
          ? R"(<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)"
          : childInertial;
  const std::string lim = limit.empty() ? R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)" : limit;
  return R"(<robot name="bad">
  <link name="base"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="arm">)" +
         inertial + R"(</link>
  <joint name="j" type=")" +
         jointType + R"("><parent link="base"/><child link="arm"/><axis xyz=")" + axis + R"("/>)" + lim + R"(</joint>
</robot>)";
}

// Runs f, expects an InputError whose message holds every needle.
template <class F>
void expectInputError(F f, const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    for (const auto& s : needles) EXPECT_THAT(e.what(), HasSubstr(s));
  } catch (const std::exception& e) {
    ADD_FAILURE() << "other exception: " << e.what();
  }
}

TEST(UrdfErrors, TheBaseRobotIsValid) { EXPECT_NO_THROW(loadUrdfString(robot(), "fine.urdf")); }

TEST(UrdfErrors, MissingFile) {
  expectInputError([] { loadUrdf("/nonexistent/dir/robot.urdf"); }, {"/nonexistent/dir/robot.urdf", "no such file"});
}

TEST(UrdfErrors, XmlSyntaxNamesTheLine) {
  const std::string xml = "<robot name=\"r\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n";
  expectInputError([&] { loadUrdfString(xml, "broken.urdf"); }, {"broken.urdf", "line 3", "</lnk>", "<link>"});
  expectInputError([] { loadUrdf(std::string(GAITTUNE_SOURCE_DIR) + "/tests/model/data/unclosed.urdf"); },
                   {"tests/model/data/unclosed.urdf", "xml", "never closed"});
}

TEST(UrdfErrors, NotARobot) {
  expectInputError([] { loadUrdfString("<model name=\"x\"/>", "nobot.urdf"); }, {"nobot.urdf", "robot"});
}

TEST(UrdfErrors, UrdfStructureErrorsComeFromUrdfdom) {
  const std::string ghost = R"(<robot name="g">
    <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <joint name="to_ghost" type="continuous"><parent link="base"/><child link="ghost"/></joint>
  </robot>)";
  expectInputError([&] { loadUrdfString(ghost, "ghost.urdf"); }, {"ghost.urdf", "ghost", "to_ghost"});
  expectInputError([] { loadUrdfString(robot("screw"), "screw.urdf"); }, {"screw.urdf", "screw"});
  // A revolute joint without <limit> is invalid URDF.
  const std::string noLimit = R"(<robot name="n">
    <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="arm"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <joint name="nolim" type="revolute"><parent link="base"/><child link="arm"/></joint>
  </robot>)";
  expectInputError([&] { loadUrdfString(noLimit, "nolimit.urdf"); }, {"nolimit.urdf", "nolim"});
  // urdfdom logs a bad <mass> and carries on with mass 0; the loader must not.
  const std::string badMass = R"(<robot name="x">
    <link name="base"><inertial><mass value="heavy"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  </robot>)";
  expectInputError([&] { loadUrdfString(badMass, "badmass.urdf"); }, {"badmass.urdf", "heavy", "[base]"});
}

TEST(UrdfErrors, UnsupportedJointTypes) {
  expectInputError([] { loadUrdfString(robot("planar"), "planar.urdf"); }, {"planar.urdf", "joint 'j'", "planar"});
  expectInputError([] { loadUrdfString(robot("floating"), "floating.urdf"); },
                   {"floating.urdf", "joint 'j'", "floating"});
  expectInputError([] { loadUrdf(std::string(GAITTUNE_SOURCE_DIR) + "/tests/model/data/planar_joint.urdf"); },
                   {"tests/model/data/planar_joint.urdf", "joint 'slider' (line 8)", "planar"});
}

TEST(UrdfErrors, MasslessMovingLink) {
  expectInputError([] { loadUrdfString(robot("revolute", "<!-- no inertial -->"), "massless.urdf"); },
                   {"massless.urdf", "link 'arm'", "positive mass", "joint 'j'"});
  // A moving link with only a massless fixed child is still massless.
  const std::string xml = R"(<robot name="m">
    <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="arm"/>
    <link name="tip"/>
    <joint name="j" type="continuous"><parent link="base"/><child link="arm"/></joint>
    <joint name="t" type="fixed"><parent link="arm"/><child link="tip"/></joint>
  </robot>)";
  expectInputError([&] { loadUrdfString(xml, "massless2.urdf"); }, {"massless2.urdf", "link 'arm'", "positive mass"});
  // A massless floating base too.
  const std::string base = R"(<robot name="b"><link name="base"/></robot>)";
  expectInputError([&] { loadUrdfString(base, "nobase.urdf"); }, {"nobase.urdf", "link 'base'", "floating base"});
}

TEST(UrdfErrors, NegativeMass) {
  const std::string neg =
      R"(<inertial><mass value="-1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";
  expectInputError([&] { loadUrdfString(robot("revolute", neg), "neg.urdf"); },
                   {"neg.urdf", "link 'arm' <inertial>", "mass"});
}

TEST(UrdfErrors, NonPositiveDefiniteInertia) {
  const std::string indefinite =
      R"(<inertial><mass value="1"/><inertia ixx="0.1" ixy="0.5" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";
  expectInputError([&] { loadUrdfString(robot("revolute", indefinite), "indef.urdf"); },
                   {"indef.urdf", "link 'arm' <inertial>", "positive semi-definite"});
  // A point mass (zero rotational inertia) cannot be a moving body on its own.
  const std::string point =
      R"(<inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>)";
  expectInputError([&] { loadUrdfString(robot("revolute", point), "point.urdf"); },
                   {"point.urdf", "link 'arm' <inertial>", "positive-definite"});
}

TEST(UrdfErrors, BadAxisAndLimits) {
  expectInputError([] { loadUrdfString(robot("revolute", "", "0 0 0"), "axis.urdf"); },
                   {"axis.urdf", "joint 'j' <axis>", "non-zero"});
  expectInputError(
      [] {
        loadUrdfString(robot("revolute", "", "0 0 1", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)"),
                       "limits.urdf");
      },
      {"limits.urdf", "joint 'j' <limit>", "lower <= upper"});
}

TEST(UrdfErrors, UnknownNamesInTheModel) {
  const Model m = loadUrdfString(robot(), "names.urdf");
  expectInputError([&] { m.frameIndex("nope"); }, {"names.urdf", "frame 'nope'"});
  expectInputError([&] { m.jointBody("nojoint"); }, {"names.urdf", "joint 'nojoint'"});
  expectInputError([&] { m.bodyIndex("nolink"); }, {"names.urdf", "link 'nolink'"});
}

}  // namespace
}  // namespace gaittune
