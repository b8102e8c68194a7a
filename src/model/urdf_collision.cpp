#include "gaittune/model/urdf_collision.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>

#include "gaittune/common/error.hpp"

namespace gaittune {

void attachUrdfCollisions(Model& model, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const urdf::ModelInterfaceSharedPtr urdfModel = urdf::parseURDF(ss.str());
  console_bridge::setLogLevel(level);
  if (!urdfModel) throw InputError(path, "", "not a valid URDF (collision geometry)");
  for (auto& b : model.bodies) b.collisions.clear();
  for (const Frame& fr : model.frames) {
    const auto link = urdfModel->getLink(fr.name);
    if (!link) continue;
    for (const auto& col : link->collision_array) {
      if (!col || !col->geometry) continue;
      const urdf::Pose& o = col->origin;
      const Mat3 R_link_shape =
          Quat(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).normalized().toRotationMatrix();
      const Vec3 p_link(o.position.x, o.position.y, o.position.z);
      // fr.X_body = frameX_body: E = frame_R_body, r = frame origin in body coordinates.
      const Mat3 R_body_frame = fr.X_body.E.transpose();
      Collision c;
      c.X_body = Transform::fromPose(R_body_frame * R_link_shape, fr.X_body.r + R_body_frame * p_link);
      switch (col->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& g = static_cast<const urdf::Box&>(*col->geometry);
          c.shape = Collision::Shape::Box;
          c.size = Vec3(g.dim.x, g.dim.y, g.dim.z);
          break;
        }
        case urdf::Geometry::SPHERE: {
          c.shape = Collision::Shape::Sphere;
          c.radius = static_cast<const urdf::Sphere&>(*col->geometry).radius;
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& g = static_cast<const urdf::Cylinder&>(*col->geometry);
          c.shape = Collision::Shape::Cylinder;
          c.radius = g.radius;
          c.length = g.length;
          break;
        }
        default:
          continue;  // meshes: not used for contact here
      }
      model.bodies[fr.body].collisions.push_back(c);
    }
  }
}

}  // namespace gaittune
