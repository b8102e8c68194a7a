// Where a URDF <mesh filename> lives on disk (package:// and relative paths) and the axis-aligned bounding box
// of the mesh file's vertices (Debian's assimp reads .dae/.stl/.obj and more). Used by urdf_collision.cpp to
// turn a mesh into a box a Bullet world can collide cheaply; nothing here throws for a missing or bad file.
//
// Legend:
//   lo, hi   corners of the box in the mesh file's own frame: its node transforms applied, a Collada file's
//            <unit> applied, its <up_axis> ignored (URDF meshes are in link coordinates as stored, as ROS
//            viewers read them); metres
#pragma once

#include <optional>
#include <string>

#include "gaittune/spatial/spatial.hpp"

namespace gaittune {

struct MeshBounds {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  int vertices = 0;
};

// The file a URDF mesh filename refers to, for a URDF at urdfPath:
//   package://PKG/rest  the first existing DIR/rest, going up from the URDF's directory A to the root: DIR = A
//                       when A is named PKG or holds a package.xml naming PKG, else a folder inside A named PKG
//                       or holding such a package.xml (what ROS would find on its package path, without one).
//                       When no such file exists the first candidate found (or "" when the package is nowhere)
//                       is returned, for the message.
//   file:///abs         /abs
//   relative            against the URDF's directory
//   absolute            as it is
std::string resolveMeshPath(const std::string& filename, const std::string& urdfPath);

// The bounding box of every vertex of every mesh in the file, or nullopt with *error set when the file is
// missing, unreadable, or has no vertices.
std::optional<MeshBounds> readMeshBounds(const std::string& path, std::string* error);

}  // namespace gaittune
