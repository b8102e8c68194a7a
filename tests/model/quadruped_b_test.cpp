// The second quadruped (models/quadruped_b.urdf): real-robot URDF patterns load and merge, and the loaded tree
// has the figures of its design table in models/README.md ("The second quadruped"), which the expectations here
// are taken from: masses, hip positions, segment lengths, joint roles after the rpy-rotated frames, stand pose.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <sstream>

#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/model/state.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"

namespace gaittune {
namespace {

using ::testing::HasSubstr;

const std::string kModels = std::string(GAITTUNE_SOURCE_DIR) + "/models/";
const std::string kUrdf = kModels + "quadruped_b.urdf";

struct Leg {
  std::string name;
  double e, s;  // +1 front / -1 hind, +1 left / -1 right
};
const std::vector<Leg> kLegs = {{"LF", 1, 1}, {"RF", 1, -1}, {"LH", -1, 1}, {"RH", -1, -1}};

TEST(QuadrupedB, TreeAndMassAsDesigned) {
  const Model m = loadUrdf(kUrdf);
  EXPECT_EQ(m.name, "quadruped_b");
  EXPECT_EQ(m.numBodies(), 13);
  EXPECT_EQ(m.numJoints(), 12);
  EXPECT_EQ(m.nv, 18);
  EXPECT_EQ(m.maxDepth(), 4);
  EXPECT_EQ(m.bodies[0].name, "base_link");  // the dummy root is the floating base, TRUNK merged into it
  for (int b = 1; b < m.numBodies(); ++b) EXPECT_EQ(m.bodies[b].jointType, JointType::Revolute);
  // README table: TRUNK 15, battery 4, lidar 0.6, two handles 0.25, IMU placeholder 1e-6; per leg HIP 0.9,
  // THIGH 1.2, SHANK 0.3, FOOT 0.075.
  const double trunkBody = 15.0 + 4.0 + 0.6 + 2 * 0.25 + 1e-6;
  const double leg = 0.9 + 1.2 + 0.3 + 0.075;
  EXPECT_NEAR(m.totalMass(), trunkBody + 4 * leg, 1e-12);
  EXPECT_NEAR(m.bodies[0].inertia.m, trunkBody, 1e-12);
  for (const Leg& l : kLegs) {
    EXPECT_NEAR(m.bodies[m.bodyIndex(l.name + "_HIP")].inertia.m, 0.9, 1e-12);
    EXPECT_NEAR(m.bodies[m.bodyIndex(l.name + "_THIGH")].inertia.m, 1.2, 1e-12);
    EXPECT_NEAR(m.bodies[m.bodyIndex(l.name + "_SHANK")].inertia.m, 0.3 + 0.075, 1e-12);  // foot merged
    for (const std::string j : {"_HAA", "_HFE", "_KFE"}) {
      const Body& b = m.bodies[m.jointBody(l.name + j)];
      EXPECT_LE(b.limits.velocity, 30.0);
      EXPECT_GE(b.limits.velocity, 20.0);
      EXPECT_DOUBLE_EQ(b.limits.effort, j == "_KFE" ? 80.0 : 50.0);
    }
  }
  // Every URDF link is a frame: base_link, TRUNK, 12 sensor/shell frames, 4 x (HIP, THIGH, SHANK, FOOT).
  EXPECT_EQ(m.frames.size(), 30u);
  for (const std::string f :
       {"TRUNK", "imu_link", "battery", "camera_front", "camera_front_optical", "camera_rear", "camera_rear_optical",
        "lidar", "shell_top", "hatch", "tof_down", "handle_front", "handle_rear"})
    EXPECT_EQ(m.frames[m.frameIndex(f)].body, 0) << f;
  for (const Leg& l : kLegs)
    EXPECT_EQ(m.frames[m.frameIndex(l.name + "_FOOT")].body, m.bodyIndex(l.name + "_SHANK")) << l.name;
}

TEST(QuadrupedB, JointRolesAppearOnlyAfterComposingTheFrames) {
  const Model m = loadUrdf(kUrdf);
  DynamicsWorkspace ws(m);
  RobotState s = RobotState::neutral(m);
  forwardKinematics(m, ws, s.q);
  for (const Leg& l : kLegs) {
    auto worldAxis = [&](const std::string& joint) {
      const int b = m.jointBody(l.name + joint);
      return Vec3(ws.X0[b].rotation() * m.bodies[b].axis);
    };
    // Written as +-z of rotated frames...
    for (const std::string j : {"_HAA", "_HFE", "_KFE"})
      EXPECT_TRUE(m.bodies[m.jointBody(l.name + j)].axis.cwiseAbs().isApprox(Vec3::UnitZ())) << l.name << j;
    // ...they are: HAA about s * x (abduction positive on both sides), HFE and KFE about +y on every leg.
    EXPECT_TRUE(worldAxis("_HAA").isApprox(l.s * Vec3::UnitX(), 1e-12)) << l.name;
    EXPECT_TRUE(worldAxis("_HFE").isApprox(Vec3::UnitY(), 1e-12)) << l.name;
    EXPECT_TRUE(worldAxis("_KFE").isApprox(Vec3::UnitY(), 1e-12)) << l.name;
    // HAA at (e 0.28, s 0.08, 0); HFE 0.07 m further out; knee 0.25 m and foot 0.5 m below the HFE.
    const Vec3 haa(l.e * 0.28, l.s * 0.08, 0), hfe = haa + Vec3(0, l.s * 0.07, 0);
    EXPECT_TRUE(ws.X0[m.jointBody(l.name + "_HAA")].translation().isApprox(haa, 1e-12)) << l.name;
    EXPECT_TRUE(ws.X0[m.jointBody(l.name + "_HFE")].translation().isApprox(hfe, 1e-12)) << l.name;
    EXPECT_TRUE(ws.X0[m.jointBody(l.name + "_KFE")].translation().isApprox(hfe - Vec3(0, 0, 0.25), 1e-12));
    EXPECT_TRUE(framePositionWorld(m, ws, m.frameIndex(l.name + "_FOOT")).isApprox(hfe - Vec3(0, 0, 0.5), 1e-12));
  }
  // Positive HAA abducts: the left front foot moves to +y, the right front foot to -y.
  s.q[m.bodies[m.jointBody("LF_HAA")].qIndex] = 0.2;
  s.q[m.bodies[m.jointBody("RF_HAA")].qIndex] = 0.2;
  forwardKinematics(m, ws, s.q);
  EXPECT_GT(framePositionWorld(m, ws, m.frameIndex("LF_FOOT")).y(), 0.15 + 0.05);
  EXPECT_LT(framePositionWorld(m, ws, m.frameIndex("RF_FOOT")).y(), -0.15 - 0.05);
}

TEST(QuadrupedB, StandPosePutsTheFeetUnderTheHfeJointsWithKneesPointingInwards) {
  const Model m = loadUrdf(kUrdf);
  const YAML::Node cfg = YAML::LoadFile(kModels + "quadruped_b.yaml");
  const double height = cfg["stand_height"].as<double>(), radius = cfg["foot_radius_m"].as<double>();
  EXPECT_DOUBLE_EQ(radius, 0.02);
  RobotState s = RobotState::neutral(m);
  s.q[2] = height;
  ASSERT_EQ(cfg["stand_pose"].size(), 12u);
  for (const auto& kv : cfg["stand_pose"]) {
    const Body& b = m.bodies[m.jointBody(kv.first.as<std::string>())];
    s.q[b.qIndex] = kv.second.as<double>();
    EXPECT_GE(s.q[b.qIndex], b.limits.lower) << b.jointName;
    EXPECT_LE(s.q[b.qIndex], b.limits.upper) << b.jointName;
  }
  DynamicsWorkspace ws(m);
  forwardKinematics(m, ws, s.q);
  for (const Leg& l : kLegs) {
    const Vec3 foot = framePositionWorld(m, ws, m.frameIndex(l.name + "_FOOT"));
    EXPECT_NEAR(foot.x(), l.e * 0.28, 1e-6) << l.name;
    EXPECT_NEAR(foot.y(), l.s * 0.15, 1e-12) << l.name;
    EXPECT_NEAR(foot.z(), radius, 1e-6) << l.name;  // sphere bottom on the ground
    // Front knees behind the hip, hind knees ahead of it: knees towards the middle, 0.15 m from the hip line.
    const Vec3 knee = ws.X0[m.jointBody(l.name + "_KFE")].translation();
    EXPECT_NEAR(l.e * (knee.x() - l.e * 0.28), -0.15, 1e-6) << l.name;
    EXPECT_NEAR(knee.z(), height - 0.2, 1e-6) << l.name;
  }
}

TEST(QuadrupedB, MissingTrunkAndThighMeshesBecomeTheirInertiaBoxes) {
  Model m = loadUrdf(kUrdf);
  std::ostringstream log;
  ASSERT_NO_THROW(attachUrdfCollisions(m, kUrdf, &log));
  const std::string text = log.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 5);  // trunk + 4 thighs
  EXPECT_THAT(text, HasSubstr("link 'TRUNK'"));
  EXPECT_THAT(text, HasSubstr("package://quadruped_b_description/meshes/trunk.dae"));
  EXPECT_THAT(text, HasSubstr("link 'RH_THIGH'"));
  auto boxes = [&](int b) {
    std::vector<Vec3> out;
    for (const Collision& c : m.bodies[b].collisions)
      if (c.shape == Collision::Shape::Box) {
        Vec3 e = c.size;
        std::sort(e.data(), e.data() + 3);
        out.push_back(e);
      }
    return out;
  };
  // The TRUNK's tensor is that of a 15 kg, 0.60 x 0.20 x 0.14 m box plus small products of inertia.
  const auto trunk = boxes(0);
  ASSERT_EQ(trunk.size(), 1u);
  EXPECT_NEAR(trunk[0].x(), 0.14, 0.005);
  EXPECT_NEAR(trunk[0].y(), 0.20, 0.005);
  EXPECT_NEAR(trunk[0].z(), 0.60, 0.005);
  // A thigh is a 0.25 m rod of radius 0.03 (tilted slightly by its products of inertia): its inertia box is
  // 0.25 long and r sqrt(3) wide.
  for (const Leg& l : kLegs) {
    const auto thigh = boxes(m.bodyIndex(l.name + "_THIGH"));
    ASSERT_EQ(thigh.size(), 1u) << l.name;
    EXPECT_NEAR(thigh[0].z(), 0.25, 0.005) << l.name;
    EXPECT_NEAR(thigh[0].x(), 0.03 * std::sqrt(3.0), 0.005) << l.name;
    EXPECT_NEAR(thigh[0].y(), 0.03 * std::sqrt(3.0), 0.005) << l.name;
    // Shank cylinder r 0.015 and foot sphere r 0.02 as written.
    const auto& shank = m.bodies[m.bodyIndex(l.name + "_SHANK")].collisions;
    ASSERT_EQ(shank.size(), 2u);
    EXPECT_EQ(shank[0].shape, Collision::Shape::Cylinder);
    EXPECT_DOUBLE_EQ(shank[0].radius, 0.015);
    EXPECT_EQ(shank[1].shape, Collision::Shape::Sphere);
    EXPECT_DOUBLE_EQ(shank[1].radius, 0.02);
  }
}

// ---------------------------------------------------------------------------------------------------------
// The refusal fixtures of models/test/ (README "Test trees"): each loads as a model with its documented figures,
// so a refusal by robot init is about the one defect, not a loading error.

struct Fixture {
  std::string file;
  int bodies, nv;
  double mass;  // from the README: torso 10, per leg hip 0.5, thigh 1.0, shank 0.3, foot 0.05
  int feet;     // frames named *_foot
};

TEST(RefusalFixtures, LoadWithTheirDocumentedFigures) {
  const double leg = 0.5 + 1.0 + 0.3, foot = 0.05;
  const std::vector<Fixture> fixtures = {
      {"no_feet.urdf", 13, 18, 10 + 4 * leg, 0},
      {"five_legs.urdf", 16, 21, 10 + 5 * (leg + foot), 5},
      {"two_joint_leg.urdf", 12, 17, 10 + 3 * (leg + foot) + (leg - 0.5 + foot), 4},
      {"missing_foot_mesh.urdf", 13, 18, 10 + 4 * (leg + foot), 4},
  };
  for (const Fixture& f : fixtures) {
    const std::string path = kModels + "test/" + f.file;
    Model m = loadUrdf(path);
    EXPECT_EQ(m.numBodies(), f.bodies) << f.file;
    EXPECT_EQ(m.nv, f.nv) << f.file;
    EXPECT_NEAR(m.totalMass(), f.mass, 1e-12) << f.file;
    int feet = 0;
    for (const Frame& fr : m.frames) feet += fr.name.size() > 5 && fr.name.substr(fr.name.size() - 5) == "_foot";
    EXPECT_EQ(feet, f.feet) << f.file;
    // Spheres only at the feet (the shanks and thighs are cylinders).
    std::ostringstream log;
    attachUrdfCollisions(m, path, &log);
    int spheres = 0, boxes = 0;
    for (const Body& b : m.bodies)
      for (const Collision& c : b.collisions) {
        spheres += c.shape == Collision::Shape::Sphere;
        boxes += c.shape == Collision::Shape::Box;
      }
    const bool meshFeet = f.file == "missing_foot_mesh.urdf";
    EXPECT_EQ(spheres, meshFeet ? 0 : f.feet) << f.file;
    // The torso's box, plus for the mesh feet their inertia boxes (a solid 0.05 kg sphere's: cubes of edge
    // sqrt(6 I / m) with I = 8e-6), one warning line each.
    EXPECT_EQ(boxes, 1 + (meshFeet ? 4 : 0)) << f.file;
    const std::string text = log.str();
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), meshFeet ? 4 : 0) << f.file;
    if (meshFeet) {
      for (const Collision& c : m.bodies[m.bodyIndex("lf_shank")].collisions) {
        if (c.shape == Collision::Shape::Box) {
          EXPECT_TRUE(c.size.isApprox(Vec3::Constant(std::sqrt(6 * 8e-6 / 0.05))));
        }
      }
    }
  }
}

}  // namespace
}  // namespace gaittune
