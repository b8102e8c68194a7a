#include "gaittune/model/urdf_collision.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/common/warn_once.hpp"
#include "gaittune/model/mesh_bounds.hpp"

namespace gaittune {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

std::string boxText(const Vec3& e) { return num(e.x()) + " x " + num(e.y()) + " x " + num(e.z()) + " m"; }

}  // namespace

bool inertiaBox(double mass, const Mat3& I_com_link, const Vec3& com_link, Vec3& edges, Transform& X_link) {
  if (!(mass > 0) || !std::isfinite(mass) || !I_com_link.allFinite() || !com_link.allFinite()) return false;
  Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (I_com_link + I_com_link.transpose()));
  const Vec3 lambda = es.eigenvalues();
  const double sum = lambda.sum();
  for (int k = 0; k < 3; ++k) {
    const double e2 = 6.0 * (sum - 2.0 * lambda[k]) / mass;
    // A principal moment >= the sum of the other two belongs to no solid body (the triangle inequality of
    // inertia); the rank-one 1e-6 placeholder tensors of some published URDFs are such.
    if (!(e2 > 0)) return false;
    edges[k] = std::sqrt(e2);
  }
  Mat3 V = es.eigenvectors();  // link_R_box: columns are the principal axes in link coordinates
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  X_link = Transform::fromPose(V, com_link);
  return true;
}

namespace {

urdf::ModelInterfaceSharedPtr parseQuietly(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const urdf::ModelInterfaceSharedPtr urdfModel = urdf::parseURDF(ss.str());
  console_bridge::setLogLevel(level);
  if (!urdfModel) throw InputError(path, "", "not a valid URDF (collision geometry)");
  return urdfModel;
}

// A link's shape pose in the body it was merged into: fr.X_body = frameX_body (E = frame_R_body, r = the frame's
// origin in body coordinates).
struct Placement {
  const Frame& fr;
  Transform operator()(const Mat3& R_link_shape, const Vec3& p_link) const {
    const Mat3 R_body_frame = fr.X_body.E.transpose();
    return Transform::fromPose(R_body_frame * R_link_shape, fr.X_body.r + R_body_frame * p_link);
  }
};

// The box of a link's mass and inertia at its centre of mass, in link coordinates; false when they fit no box.
bool linkInertiaBox(const urdf::Link& link, Vec3& edges, Transform& X_box_link) {
  if (!link.inertial) return false;
  const urdf::Inertial& li = *link.inertial;
  Mat3 I;
  I << li.ixx, li.ixy, li.ixz, li.ixy, li.iyy, li.iyz, li.ixz, li.iyz, li.izz;
  const auto& r = li.origin.rotation;
  const Mat3 R = Quat(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  return inertiaBox(li.mass, R * I * R.transpose(),
                    Vec3(li.origin.position.x, li.origin.position.y, li.origin.position.z), edges, X_box_link);
}

// Reads the URDF's collision shapes onto the model's bodies; what it had to approximate is said once.
class CollisionReader {
 public:
  CollisionReader(const std::string& path, std::ostream* warnings) : path_(path), warnings_(warnings) {}

  void attach(Model& model, const urdf::ModelInterface& urdfModel) {
    for (auto& b : model.bodies) b.collisions.clear();
    for (const Frame& fr : model.frames) {
      const auto link = urdfModel.getLink(fr.name);
      if (!link) continue;
      for (const auto& col : link->collision_array) {
        if (!col || !col->geometry) continue;
        Collision c;
        if (shape(*link, *col, Placement{fr}, c)) model.bodies[fr.body].collisions.push_back(c);
      }
    }
  }

  std::vector<std::string> messages() const { return messages_; }

 private:
  void warn(const std::string& s) {
    messages_.push_back("warning: " + path_ + ": " + s);
    if (warnings_ && (warnings_ != &std::cerr || firstTimeInProcess(messages_.back())))
      *warnings_ << messages_.back() << '\n';
  }

  // One <collision> element as a shape of its body; false for a shape that is skipped.
  bool shape(const urdf::Link& link, const urdf::Collision& col, const Placement& place, Collision& c) {
    const urdf::Pose& o = col.origin;
    const Mat3 R_link_shape =
        Quat(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).normalized().toRotationMatrix();
    const Vec3 p_link(o.position.x, o.position.y, o.position.z);
    c.X_body = place(R_link_shape, p_link);
    switch (col.geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& g = static_cast<const urdf::Box&>(*col.geometry);
        c.shape = Collision::Shape::Box;
        c.size = Vec3(g.dim.x, g.dim.y, g.dim.z);
        return true;
      }
      case urdf::Geometry::SPHERE:
        c.shape = Collision::Shape::Sphere;
        c.radius = static_cast<const urdf::Sphere&>(*col.geometry).radius;
        return true;
      case urdf::Geometry::CYLINDER: {
        const auto& g = static_cast<const urdf::Cylinder&>(*col.geometry);
        c.shape = Collision::Shape::Cylinder;
        c.radius = g.radius;
        c.length = g.length;
        return true;
      }
      case urdf::Geometry::MESH:
        return meshBox(link, static_cast<const urdf::Mesh&>(*col.geometry), place, R_link_shape, p_link, c);
      default:
        return false;
    }
  }

  // A mesh becomes its bounding box; an unreadable mesh the box of the link's mass and inertia (or nothing).
  bool meshBox(const urdf::Link& link, const urdf::Mesh& g, const Placement& place, const Mat3& R_link_shape,
               const Vec3& p_link, Collision& c) {
    const std::string where = "link '" + link.name + "' <collision> mesh '" + g.filename + "'";
    const std::string file = resolveMeshPath(g.filename, path_);
    std::string why;
    c.shape = Collision::Shape::Box;
    if (const auto bounds = readMeshBounds(file, &why)) {
      // The scale acts in the mesh's frame (= the <collision> frame), before the collision origin.
      const Vec3 scale(g.scale.x, g.scale.y, g.scale.z);
      c.size = scale.cwiseAbs().cwiseProduct(bounds->hi - bounds->lo);
      const Vec3 centre = scale.cwiseProduct(0.5 * (bounds->lo + bounds->hi));
      c.X_body = place(R_link_shape, p_link + R_link_shape * centre);
      warn(where + " (" + file + "): replaced by its bounding box " + boxText(c.size));
      return true;
    }
    std::string reason = file + ": " + why;
    if (file.empty()) {
      const std::string pkg = g.filename.substr(10, g.filename.find('/', 10) - 10);  // after "package://"
      reason = "no package '" + pkg + "' in or above the URDF's folder";
    }
    Vec3 edges;
    Transform X_box_link;
    if (!linkInertiaBox(link, edges, X_box_link)) {
      warn(where + " (" + reason + "): skipped, the link has no mass and inertia a box could have");
      return false;
    }
    c.size = edges;
    c.X_body = place(X_box_link.E.transpose(), X_box_link.r);
    c.guessed = true;
    warn(where + " (" + reason + "): replaced by the box of the link's mass and inertia " + boxText(edges) +
         " at its centre of mass");
    return true;
  }

  const std::string& path_;
  std::ostream* warnings_;
  std::vector<std::string> messages_;
};

}  // namespace

std::vector<std::string> attachUrdfCollisions(Model& model, const std::string& path, std::ostream* warnings) {
  const urdf::ModelInterfaceSharedPtr urdfModel = parseQuietly(path);
  CollisionReader reader(path, warnings);
  reader.attach(model, *urdfModel);
  return reader.messages();
}

}  // namespace gaittune
