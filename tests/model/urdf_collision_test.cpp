// URDF collision meshes: a mesh file becomes its bounding box (relative path and package://), a missing or
// unreadable one the box of the link's mass and inertia, a mesh on a link without usable inertia is skipped;
// one warning line per mesh, never an exception. References: the vertices the test writes, rpy matrices and
// the solid-box inertia formula, not the code under test.
#include "gaittune/model/urdf_collision.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gaittune/model/mesh_bounds.hpp"
#include "gaittune/model/urdf.hpp"
#include "model/urdf_spec.hpp"

namespace gaittune {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::rpyMatrix;

// A unique folder under the system's temporary directory, removed afterwards.
struct TempDir {
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "gaittune_mesh_XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path path;
};

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// An ASCII STL of two triangles whose vertices span exactly the box [lo, hi].
std::string stlSpanning(const Vec3& lo, const Vec3& hi) {
  auto v = [](double x, double y, double z) {
    std::ostringstream s;
    s.precision(17);
    s << "      vertex " << x << ' ' << y << ' ' << z << '\n';
    return s.str();
  };
  auto facet = [](const std::string& a, const std::string& b, const std::string& c) {
    return "  facet normal 0 0 1\n    outer loop\n" + a + b + c + "    endloop\n  endfacet\n";
  };
  return "solid part\n" + facet(v(lo.x(), lo.y(), lo.z()), v(hi.x(), lo.y(), lo.z()), v(lo.x(), hi.y(), lo.z())) +
         facet(v(hi.x(), hi.y(), hi.z()), v(lo.x(), hi.y(), hi.z()), v(hi.x(), lo.y(), hi.z())) + "endsolid part\n";
}

const std::string kUnitInertial =
    R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";

// Solid box inertia about its centre in its own axes.
Mat3 boxInertia(double m, const Vec3& e) {
  return Vec3(m * (e.y() * e.y() + e.z() * e.z()) / 12, m * (e.x() * e.x() + e.z() * e.z()) / 12,
              m * (e.x() * e.x() + e.y() * e.y()) / 12)
      .asDiagonal();
}

std::vector<const Collision*> boxesOf(const Model& m, int body) {
  std::vector<const Collision*> out;
  for (const Collision& c : m.bodies[body].collisions)
    if (c.shape == Collision::Shape::Box) out.push_back(&c);
  return out;
}

int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(UrdfCollisionMesh, ReadableMeshBecomesItsScaledBoundingBoxByRelativePathAndByPackage) {
  TempDir tmp;
  // A ROS-like layout: <tmp>/ws/my_robot_description/{urdf,meshes}; a second package whose folder name differs
  // from its package.xml name.
  const fs::path pkg = tmp.path / "ws" / "my_robot_description";
  const Vec3 lo(-0.1, 0.02, -0.3), hi(0.2, 0.08, 0.1);
  writeFile(pkg / "meshes" / "part.stl", stlSpanning(lo, hi));
  const Vec3 lo2(-0.05, -0.05, 0.0), hi2(0.05, 0.05, 0.02);
  writeFile(tmp.path / "ws" / "other_src" / "package.xml",
            "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name> sensor_pkg </name>\n</package>\n");
  writeFile(tmp.path / "ws" / "other_src" / "m" / "cap.stl", stlSpanning(lo2, hi2));
  const fs::path urdf = pkg / "urdf" / "r.urdf";
  writeFile(urdf, R"(<robot name="r">
  <link name="base">)" +
                      kUnitInertial + R"(
    <collision><origin xyz="0.3 -0.2 0.1" rpy="0.4 -0.3 1.1"/>
      <geometry><mesh filename="../meshes/part.stl" scale="2 1 0.5"/></geometry></collision>
  </link>
  <link name="arm">)" +
                      kUnitInertial + R"(
    <collision><geometry><mesh filename="package://my_robot_description/meshes/part.stl"/></geometry></collision>
  </link>
  <link name="cap">
    <collision><geometry><mesh filename="package://sensor_pkg/m/cap.stl" scale="-1 1 1"/></geometry></collision>
  </link>
  <joint name="j" type="continuous"><parent link="base"/><child link="arm"/><origin xyz="0 0 -0.5"/></joint>
  <joint name="cap_mount" type="fixed"><parent link="arm"/><child link="cap"/>
    <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/></joint>
</robot>
)");
  Model m = loadUrdf(urdf.string());
  std::ostringstream log;
  std::vector<std::string> warnings;
  ASSERT_NO_THROW(warnings = attachUrdfCollisions(m, urdf.string(), &log));
  EXPECT_EQ(warnings.size(), 3u);  // one per mesh
  EXPECT_EQ(lineCount(log.str()), 3) << log.str();
  EXPECT_THAT(log.str(), HasSubstr("link 'base'"));
  EXPECT_THAT(log.str(), HasSubstr("../meshes/part.stl"));
  EXPECT_THAT(log.str(), HasSubstr("bounding box"));

  // Debian's assimp keeps vertices in single precision: mesh-derived lengths agree to ~1e-8 m, not 1e-15.
  const double fl = 1e-6;
  // base: scale (2, 1, 0.5) on the mesh, then the collision origin.
  const auto base = boxesOf(m, 0);
  ASSERT_EQ(base.size(), 1u);
  const Vec3 scale(2, 1, 0.5);
  EXPECT_TRUE(base[0]->size.isApprox(scale.cwiseProduct(hi - lo), fl)) << base[0]->size.transpose();
  const Mat3 R = rpyMatrix(Vec3(0.4, -0.3, 1.1));
  const Vec3 centre = Vec3(0.3, -0.2, 0.1) + R * scale.cwiseProduct(0.5 * (lo + hi));
  EXPECT_TRUE(base[0]->X_body.rotation().isApprox(R, 1e-12));
  EXPECT_TRUE(base[0]->X_body.translation().isApprox(centre, fl)) << base[0]->X_body.translation().transpose();

  // arm: package:// to the same file, unscaled; plus the merged cap (fixed joint rotated 90 deg about z,
  // mirrored in x by its scale).
  const int arm = m.bodyIndex("arm");
  const auto boxes = boxesOf(m, arm);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_TRUE(boxes[0]->size.isApprox(hi - lo, fl));
  EXPECT_TRUE(boxes[0]->X_body.rotation().isApprox(Mat3::Identity(), 1e-12));
  EXPECT_TRUE(boxes[0]->X_body.translation().isApprox(0.5 * (lo + hi), fl));
  EXPECT_TRUE(boxes[1]->size.isApprox(hi2 - lo2, fl));
  const Mat3 Rz = rpyMatrix(Vec3(0, 0, M_PI / 2));
  const Vec3 mirroredCentre(-0.5 * (lo2.x() + hi2.x()), 0.5 * (lo2.y() + hi2.y()), 0.5 * (lo2.z() + hi2.z()));
  EXPECT_TRUE(boxes[1]->X_body.rotation().isApprox(Rz, 1e-12));
  EXPECT_TRUE(boxes[1]->X_body.translation().isApprox(Vec3(0.1, 0, 0) + Rz * mirroredCentre, fl));
}

TEST(UrdfCollisionMesh, PackagePathsResolveUpwardsAndRelativePathsAgainstTheUrdf) {
  TempDir tmp;
  const fs::path urdf = tmp.path / "a" / "pkg_x" / "urdf" / "deep" / "r.urdf";
  writeFile(tmp.path / "a" / "pkg_x" / "meshes" / "m.stl", stlSpanning(Vec3::Zero(), Vec3::Ones()));
  writeFile(urdf, "");
  EXPECT_EQ(resolveMeshPath("package://pkg_x/meshes/m.stl", urdf.string()),
            (tmp.path / "a" / "pkg_x" / "meshes" / "m.stl").string());
  EXPECT_EQ(resolveMeshPath("../../meshes/m.stl", urdf.string()),
            (tmp.path / "a" / "pkg_x" / "meshes" / "m.stl").string());
  // A folder named like the package beside an ancestor.
  writeFile(tmp.path / "pkg_y" / "m.stl", stlSpanning(Vec3::Zero(), Vec3::Ones()));
  EXPECT_EQ(resolveMeshPath("package://pkg_y/m.stl", urdf.string()), (tmp.path / "pkg_y" / "m.stl").string());
  // Unknown package: nothing to name.
  EXPECT_EQ(resolveMeshPath("package://no_such_pkg_zz/m.stl", urdf.string()), "");
  std::string why;
  EXPECT_FALSE(readMeshBounds("", &why).has_value());
  EXPECT_FALSE(why.empty());
}

TEST(UrdfCollisionMesh, ColladaUnitsAndNodeTransformsApplyItsUpAxisDoesNotAndObjReads) {
  TempDir tmp;
  // Millimetres, Z_UP, the triangle's node moved 50 mm up: in metres, as stored (no Y-up turn).
  writeFile(tmp.path / "m.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 100 0 0 0 200 300</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/>
        <param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><translate>0 0 50</translate>
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)");
  std::string why;
  const auto dae = readMeshBounds((tmp.path / "m.dae").string(), &why);
  ASSERT_TRUE(dae.has_value()) << why;
  EXPECT_EQ(dae->vertices, 3);
  EXPECT_TRUE(dae->lo.isApprox(Vec3(0, 0, 0.05), 1e-6)) << dae->lo.transpose();
  EXPECT_TRUE(dae->hi.isApprox(Vec3(0.1, 0.2, 0.35), 1e-6)) << dae->hi.transpose();
  writeFile(tmp.path / "m.obj", "v 0 0 0\nv 1 2 3\nv -1 0.5 0\nf 1 2 3\n");
  const auto obj = readMeshBounds((tmp.path / "m.obj").string(), &why);
  ASSERT_TRUE(obj.has_value()) << why;
  EXPECT_TRUE(obj->lo.isApprox(Vec3(-1, 0, 0), 1e-6));
  EXPECT_TRUE(obj->hi.isApprox(Vec3(1, 2, 3), 1e-6));
}

TEST(UrdfCollisionMesh, MissingOrUnreadableMeshFallsBackToTheBoxOfTheLinksMassAndInertia) {
  TempDir tmp;
  // The link's inertia is that of a solid box with edges (0.3, 0.2, 0.1) and mass 2.5, turned by Q in the
  // inertial frame (off-diagonal terms), that frame turned by rpy and moved to the COM.
  const double m = 2.5;
  const Vec3 edges(0.3, 0.2, 0.1), com(0.05, -0.02, 0.12), rpy(0.3, 0.2, -0.7);
  const Mat3 Q = rpyMatrix(Vec3(0.5, -0.4, 0.9));
  const Mat3 I = Q * boxInertia(m, edges) * Q.transpose();
  std::ostringstream inertial;
  inertial.precision(17);
  inertial << "<inertial><origin xyz=\"" << com.transpose() << "\" rpy=\"" << rpy.transpose() << "\"/><mass value=\""
           << m << "\"/><inertia ixx=\"" << I(0, 0) << "\" ixy=\"" << I(0, 1) << "\" ixz=\"" << I(0, 2) << "\" iyy=\""
           << I(1, 1) << "\" iyz=\"" << I(1, 2) << "\" izz=\"" << I(2, 2) << "\"/></inertial>";
  writeFile(tmp.path / "garbage.stl", "this is not a mesh\n");
  const fs::path urdf = tmp.path / "r.urdf";
  writeFile(
      urdf,
      R"(<robot name="r">
  <link name="base">)" +
          inertial.str() +
          R"(<collision><geometry><mesh filename="package://gone_description/meshes/trunk.dae"/></geometry></collision>
  </link>
  <link name="arm">)" +
          inertial.str() +
          R"(<collision><geometry><mesh filename="garbage.stl"/></geometry></collision>
  </link>
  <joint name="j" type="continuous"><parent link="base"/><child link="arm"/><origin xyz="0 0 -0.5"/></joint>
</robot>
)");
  Model model = loadUrdf(urdf.string());
  std::ostringstream log;
  ASSERT_NO_THROW(attachUrdfCollisions(model, urdf.string(), &log));
  EXPECT_EQ(lineCount(log.str()), 2);
  EXPECT_THAT(log.str(), HasSubstr("link 'base'"));
  EXPECT_THAT(log.str(), HasSubstr("gone_description/meshes/trunk.dae"));
  EXPECT_THAT(log.str(), HasSubstr("link 'arm'"));
  EXPECT_THAT(log.str(), HasSubstr("garbage.stl"));
  EXPECT_THAT(log.str(), HasSubstr("mass and inertia"));

  const Mat3 R = rpyMatrix(rpy);
  const Mat3 I_link = R * I * R.transpose();
  for (int b : {0, 1}) {
    const auto boxes = boxesOf(model, b);
    ASSERT_EQ(boxes.size(), 1u) << b;
    const Collision& c = *boxes[0];
    // The box's edges are the generating box's, in some order.
    Vec3 sorted = c.size;
    std::sort(sorted.data(), sorted.data() + 3);
    EXPECT_TRUE(sorted.isApprox(Vec3(0.1, 0.2, 0.3), 1e-9)) << c.size.transpose();
    // Its uniform-solid inertia, turned by its pose, is the link's tensor (I_x = m (b^2 + c^2) / 12 etc.).
    const Mat3 Rb = c.X_body.rotation();
    EXPECT_TRUE((Rb * boxInertia(m, c.size) * Rb.transpose()).isApprox(I_link, 1e-9));
    EXPECT_NEAR(Rb.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(c.X_body.translation().isApprox(com, 1e-12));
  }
}

TEST(UrdfCollisionMesh, MeshOnALinkWithoutUsableInertiaIsSkippedWithAWarning) {
  TempDir tmp;
  const fs::path urdf = tmp.path / "r.urdf";
  writeFile(urdf, R"(<robot name="r">
  <link name="base">)" +
                      kUnitInertial + R"(
    <collision><geometry><box size="0.4 0.2 0.1"/></geometry></collision>
  </link>
  <link name="shell">
    <collision><geometry><mesh filename="meshes/shell.dae"/></geometry></collision>
  </link>
  <link name="tiny"><inertial><mass value="1e-6"/>
    <inertia ixx="1e-6" ixy="1e-6" ixz="1e-6" iyy="1e-6" iyz="1e-6" izz="1e-6"/></inertial>
    <collision><geometry><mesh filename="meshes/tiny.stl"/></geometry></collision>
  </link>
  <joint name="s" type="fixed"><parent link="base"/><child link="shell"/></joint>
  <joint name="t" type="fixed"><parent link="base"/><child link="tiny"/></joint>
</robot>
)");
  Model model = loadUrdf(urdf.string());
  std::ostringstream log;
  std::vector<std::string> warnings;
  ASSERT_NO_THROW(warnings = attachUrdfCollisions(model, urdf.string(), &log));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0] + warnings[1], HasSubstr("link 'shell'"));
  EXPECT_THAT(warnings[0] + warnings[1], HasSubstr("link 'tiny'"));
  for (const auto& w : warnings) EXPECT_THAT(w, HasSubstr("skipped"));
  // Only the box remains, as written.
  ASSERT_EQ(model.bodies[0].collisions.size(), 1u);
  EXPECT_TRUE(model.bodies[0].collisions[0].size.isApprox(Vec3(0.4, 0.2, 0.1)));
}

}  // namespace
}  // namespace gaittune
