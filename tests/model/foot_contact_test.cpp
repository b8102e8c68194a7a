// Feet from the collision geometry (model/foot_contact.hpp) on the test robots of models/test/ (models/README.md,
// "Test robots"): an offset foot sphere gives the same contact point, legs and dynamics as its twin whose foot
// link sits at the sphere's centre; a sphere at the end of a calf without a foot link, a cylinder's end and a
// mesh box's end are feet; boxes guessed for missing meshes never are, and after trimming reach no lower than the
// foot spheres.
#include "gaittune/model/foot_contact.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/jacobians.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/model/state.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"
#include "support/temp_dir.hpp"

namespace gaittune {
namespace {

const std::string kTest = std::string(GAITTUNE_SOURCE_DIR) + "/models/test/";

Model withCollisions(const std::string& path) {
  Model m = loadUrdf(path);
  std::ostringstream sink;
  attachUrdfCollisions(m, path, &sink);
  return m;
}

TEST(FootContact, OffsetSphereGivesTheDynamicsOfTheTwinWithItsFootLinkAtTheCentre) {
  Model a = withCollisions(kTest + "offset_foot.urdf");
  Model b = withCollisions(kTest + "offset_foot_centred.urdf");
  std::vector<int> ca, cb;
  for (const char* foot : {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}) {
    const FootSphere sa = footSphere(a, a.frameIndex(foot)), sb = footSphere(b, b.frameIndex(foot));
    // models/README.md: the foot frame 0.025 m below the centre of a 0.03 m sphere; the twin's at the centre
    EXPECT_TRUE(sa.centre.isApprox(Vec3(0, 0, 0.025), 1e-12)) << foot << ": " << sa.centre.transpose();
    EXPECT_NEAR(sb.centre.norm(), 0, 1e-12) << foot;
    EXPECT_DOUBLE_EQ(sa.radius, 0.03);
    EXPECT_DOUBLE_EQ(sb.radius, 0.03);
    EXPECT_EQ(sa.from, "sphere");
    ca.push_back(addContactFrame(a, sa.frame, sa.centre));
    cb.push_back(addContactFrame(b, sb.frame, sb.centre));
    EXPECT_EQ(cb.back(), b.frameIndex(foot)) << "a centred sphere needs no frame of its own";
    EXPECT_EQ(a.frames[ca.back()].body, b.frames[cb.back()].body);
    EXPECT_TRUE(a.frames[ca.back()].position().isApprox(b.frames[cb.back()].position(), 1e-12)) << foot;
  }
  EXPECT_EQ(addContactFrame(a, a.frameIndex("LF_FOOT"), Vec3(0, 0, 0.025)), ca[0]) << "loading twice adds nothing";
  const auto la = describeLegs(a, ca), lb = describeLegs(b, cb);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(la[k].root.isApprox(lb[k].root, 1e-12));
    EXPECT_NEAR(la[k].reach, lb[k].reach, 1e-12);
    EXPECT_NEAR(la[k].kneeStraight, lb[k].kneeStraight, 1e-12);
    for (int t = 0; t < 20; ++t) {
      const Vec3 q(u(rng), u(rng), u(rng));
      EXPECT_TRUE(legFootPosition(la[k].chain, q).isApprox(legFootPosition(lb[k].chain, q), 1e-12));
    }
  }
  DynamicsWorkspace wa(a), wb(b);
  Eigen::Matrix<double, 3, Eigen::Dynamic> Ja(3, a.nv), Jb(3, b.nv);
  for (int t = 0; t < 10; ++t) {
    RobotState x = RobotState::neutral(a);
    for (int j = 0; j < a.numJoints(); ++j) x.q[7 + j] = u(rng);
    x.setBaseOrientation(Quat(1, 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)).normalized());
    crba(a, wa, x.q);
    crba(b, wb, x.q);
    EXPECT_LT((wa.H - wb.H).cwiseAbs().maxCoeff(), 1e-12) << "the same mass matrix";
    forwardKinematics(a, wa, x.q);
    forwardKinematics(b, wb, x.q);
    for (int k = 0; k < 4; ++k) {
      EXPECT_TRUE(framePositionWorld(a, wa, ca[k]).isApprox(framePositionWorld(b, wb, cb[k]), 1e-12));
      pointJacobianWorld(a, wa, ca[k], Ja);
      pointJacobianWorld(b, wb, cb[k], Jb);
      EXPECT_LT((Ja - Jb).cwiseAbs().maxCoeff(), 1e-12) << "the same contact Jacobian";
    }
  }
}

TEST(FootContact, WithoutFootLinksTheSphereAtTheCalfsEndIsTheFoot) {
  const Model m = withCollisions(kTest + "calf_end.urdf");
  ASSERT_TRUE(findFootFrames(m).empty());
  const std::vector<int> ends = findLegEnds(m);
  ASSERT_EQ(ends.size(), 4u);
  for (int e : ends) {
    const FootSphere s = footSphere(m, e);
    EXPECT_EQ(m.frames[e].name.substr(3), "calf");
    // models/README.md: a 0.02 m sphere 0.21 m below the knee, the calf's frame at the knee
    EXPECT_TRUE(s.centre.isApprox(Vec3(0, 0, -0.21), 1e-12)) << m.frames[e].name << ": " << s.centre.transpose();
    EXPECT_DOUBLE_EQ(s.radius, 0.02);
  }
}

TEST(FootContact, ACylindersEndIsAFootAndShortShanksAreNot) {
  // no_feet.urdf's legs as they were with shank cylinders (r 0.015, from the knee to 0.24 m below it)
  std::ifstream in(kTest + "no_feet.urdf");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const char* leg : {"lf", "rf", "lh", "rh"}) {
    const std::string key = std::string("<link name=\"") + leg + "_shank\">";
    const size_t at = text.find("</inertial>", text.find(key)) + 11;
    text.insert(at,
                "<collision><origin xyz=\"0 0 -0.12\"/><geometry><cylinder radius=\"0.015\" "
                "length=\"0.24\"/></geometry></collision>");
  }
  const std::string dir = testing::uniqueTempDir("cylinder_feet");
  std::ofstream(dir + "/cylinders.urdf") << text;
  Model m = withCollisions(dir + "/cylinders.urdf");
  const std::vector<int> ends = findLegEnds(m);
  ASSERT_EQ(ends.size(), 4u);
  for (int e : ends) {
    const FootSphere s = footSphere(m, e);
    EXPECT_EQ(s.from, "cylinder end");
    EXPECT_TRUE(s.centre.isApprox(Vec3(0, 0, -0.24 + 0.015), 1e-12)) << s.centre.transpose();
    EXPECT_DOUBLE_EQ(s.radius, 0.015);
  }
  // A foot frame 0.01 m past a shank's cylinder whose foot mesh is missing: the cylinder is not the foot.
  const Model mesh = withCollisions(kTest + "missing_foot_mesh.urdf");
  for (int f : findFootFrames(mesh)) EXPECT_EQ(footSphere(mesh, f).radius, 0) << mesh.frames[f].name;
}

// The lowest point of a collider in the world (box corners, a cylinder's rims, a capsule's or sphere's bottom).
double lowestPoint(const Collision& c, const Transform& X0) {
  const Mat3 R_W = X0.E.transpose() * c.X_body.rotation();
  const Vec3 p_W = X0.r + X0.E.transpose() * c.X_body.translation();
  double low = 1e300;
  if (c.shape == Collision::Shape::Box) {
    for (int i = 0; i < 8; ++i) {
      const Vec3 s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
      low = std::min(low, (p_W + R_W * (0.5 * c.size.cwiseProduct(s))).z());
    }
  } else if (c.shape == Collision::Shape::Cylinder) {
    const Vec3 z = R_W.col(2);
    const Vec3 down = Vec3(0, 0, -1) - z * z.z();
    const Vec3 rim = down.norm() > 1e-12 ? Vec3(down.normalized() * c.radius) : Vec3::Zero();
    for (double e : {-0.5, 0.5}) low = std::min(low, (p_W + e * c.length * z + rim).z());
  } else {
    const double half = c.shape == Collision::Shape::Capsule ? 0.5 * c.length : 0;
    low = p_W.z() - half * std::abs(R_W.col(2).z()) - c.radius;
  }
  return low;
}

TEST(FootContact, BoxesGuessedForMissingMeshesAreNeverFeetAndReachNoLowerThanTheFeet) {
  // tiny_mesh.urdf away from its meshes: every collider is the box of its link's inertia
  const std::string dir = testing::uniqueTempDir("no_meshes");
  std::filesystem::copy_file(kTest + "tiny_mesh.urdf", dir + "/tiny_mesh.urdf");
  Model m = withCollisions(dir + "/tiny_mesh.urdf");
  const std::vector<int> feet = findLegEnds(m);
  ASSERT_EQ(feet.size(), 4u);
  for (int f : feet) EXPECT_EQ(footSphere(m, f).radius, 0) << m.frames[f].name << ": a guessed box is no foot";
  // with its meshes the foot is the end of the foot mesh's box: a 0.01 m sphere at the foot frame
  const Model onDisk = withCollisions(kTest + "tiny_mesh.urdf");
  for (int f : findLegEnds(onDisk)) {
    const FootSphere s = footSphere(onDisk, f);
    EXPECT_EQ(s.from, "mesh box end");
    EXPECT_NEAR(s.radius, 0.01, 1e-9);
    EXPECT_NEAR(s.centre.norm(), 0, 1e-9);
  }
  const double r = 0.01;  // as --foot-radius gives it
  const std::vector<std::string> trimmed = trimCollidersAtFeet(m, feet, r);
  EXPECT_FALSE(trimmed.empty()) << "the lower legs' boxes reach past the feet before trimming";
  const auto legs = describeLegs(m, feet);
  // Torso level, knees flexed 0.8-2.0 rad, hips within 0.3 rad of the foot under the hip (shanks tilted up to
  // 1.3 rad, past the 60 degrees the trimming allows for): no collider of a foot's body below that foot's sphere
  // while its shank tilts less than 60 degrees.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  DynamicsWorkspace ws(m);
  int checked = 0;
  for (int t = 0; t < 200; ++t) {
    RobotState x = RobotState::neutral(m);
    for (const auto& L : legs) {
      const double f = 0.8 + 1.2 * u(rng), h = f / 2 + 0.6 * (u(rng) - 0.5);
      const double hipSign = L.kneeBackward() ? 1 : -1;
      x.q[7 + L.joint[0]] = L.sign[0] * 0.3 * (u(rng) - 0.5);
      x.q[7 + L.joint[1]] = L.sign[1] * hipSign * h;
      x.q[7 + L.joint[2]] = L.kneeFromFlexion(f);
    }
    forwardKinematics(m, ws, x.q);
    for (int f : feet) {
      const int b = m.frames[f].body;
      const double sole = framePositionWorld(m, ws, f).z() - r;
      const Vec3 shank = framePositionWorld(m, ws, f) - ws.X0[b].r;
      if (std::acos(-shank.normalized().z()) > M_PI / 3) continue;
      ++checked;
      for (const Collision& c : m.bodies[b].collisions)
        EXPECT_GE(lowestPoint(c, ws.X0[b]), sole - 1e-9) << m.bodies[b].name << " at trial " << t;
    }
  }
  EXPECT_GT(checked, 400);
}

TEST(KneeSide, TheLimitsTellOnlyWhenOneSideOfStraightHasTheRoom) {
  EXPECT_EQ(kneeSideFromLimits(0.15, 2.3, 0), 1);      // the built-in robot's knee
  EXPECT_EQ(kneeSideFromLimits(-2.6, -0.15, 0), -1);   // a front knee of the second quadruped
  EXPECT_EQ(kneeSideFromLimits(-2.7, -0.9, 0), -1);    // a range away from straight
  EXPECT_EQ(kneeSideFromLimits(-0.5, 2.5, 0), 1);      // a little hyperextension
  EXPECT_EQ(kneeSideFromLimits(-M_PI, M_PI, 0), 0);    // symmetric: no hint
  EXPECT_EQ(kneeSideFromLimits(-3.0, 3.3, 0), 0);      // nearly symmetric
  EXPECT_EQ(kneeSideFromLimits(-1e300, 1e300, 0), 0);  // continuous
  EXPECT_EQ(kneeSideFromLimits(-1.0, 2.0, 0.5), 0);    // straight at 0.5 rad: 1.5 rad of room either way
  EXPECT_EQ(kneeSideFromLimits(-1.0, 2.0, -0.5), 1);   // straight at -0.5 rad: 0.5 below, 2.5 above
}

}  // namespace
}  // namespace gaittune
