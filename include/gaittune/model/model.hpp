// The kinematic tree as plain data (paper Sec. 2.1, Fig. 1): bodies numbered so that parent[i] < i.
//
// Legend:
//   N_B = bodies.size()   body 0 here is the paper's Body 1, the floating base (joint 0 its virtual 6-DoF joint)
//   parent[i]             p(i), -1 for the floating base (the paper's Body 0, the world)
//   Xtree[i]              transform from parent's frame to joint i's frame at q_i = 0
//   Phi                   motion subspace: [axis; 0] revolute, [0; axis] prismatic, 1_6 floating, in the body frame
//   inertia[i]            spatial inertia of body i about its frame origin, in its frame (fixed children merged)
//   q  = [p_world (3), quaternion w,x,y,z (world <- base), joint positions in body order]   (nq = nv + 1)
//   nu = [omega_base, v_base (base coordinates), joint rates]                                 (nv = n)
// Bodies are stored in depth-first preorder, so the subtree of body i is the contiguous range
// [i, i + subtreeSize[i]) and so are its velocity columns; the recursive algorithms rely on that.
#pragma once

#include <string>
#include <vector>

#include "gaittune/spatial/spatial.hpp"

namespace gaittune {

enum class JointType { Floating, Revolute, Prismatic };

struct JointLimits {
  double lower = -1e300, upper = 1e300;  // rad or m
  double effort = 1e300;                 // N*m or N
  double velocity = 1e300;               // rad/s or m/s
};

// A named frame rigidly attached to a body (URDF fixed links become these, and so do link frames).
struct Frame {
  std::string name;
  int body = 0;
  Transform X_body;                           // frameX_body: motion from the body frame to this frame
  Vec3 position() const { return X_body.r; }  // origin in body coordinates
};

// A collision shape from the URDF's <collision> (fixed children merged into their body). Used by the simulator
// to detect a body touching the ground; the dynamics ignore it.
struct Collision {
  enum class Shape { Box, Sphere, Cylinder, Capsule };
  Shape shape = Shape::Box;
  Transform X_body;          // shapeX_body: pose of the shape frame in the body frame (as Frame::X_body)
  Vec3 size = Vec3::Zero();  // box: full edge lengths x, y, z
  double radius = 0;         // sphere, cylinder, capsule
  double length = 0;         // cylinder, capsule: along the shape frame's z axis (capsule: between the caps' centres)
  // A box standing in for a mesh that is not on disk (its link's inertia box, urdf_collision.hpp): a guess at the
  // shape, never a foot's contact geometry.
  bool guessed = false;
};

struct Body {
  std::string name;       // URDF link name
  std::string jointName;  // name of the joint connecting it to its parent ("" for the floating base)
  int parent = -1;
  JointType jointType = JointType::Floating;
  Vec3 axis = Vec3::UnitZ();  // in the body (joint) frame, unit length
  Transform Xtree;
  Inertia inertia;
  JointLimits limits;
  int qIndex = 0;  // first index in q
  int vIndex = 0;  // first index in nu
  int nv = 0;      // DoFs of the joint: 6 floating, 1 otherwise
  int subtreeSize = 1;
  int depth = 1;  // the floating base has depth 1
  // A reversed joint (re-rooting): the URDF joint's child is this body's parent. The URDF joint variable
  // keeps its value and sign, and a positive torque means the same physical torque as in the URDF tree.
  bool reversed = false;
  // Derived by Model::finalize() for fast kinematics: the axis is +-e_k (coordinateAxis = k, axisSign = +-1) or
  // general (-1), and whether Xtree has no rotation.
  int coordinateAxis = -1;
  double axisSign = 1;
  bool treeRotationIdentity = false;
  std::vector<Collision> collisions;  // may be empty: the simulator then derives capsules from the kinematics
};

struct Model {
  std::string name;
  std::string sourceFile;
  std::vector<Body> bodies;
  std::vector<Frame> frames;
  Vec3 gravity{0, 0, -9.81};  // world frame
  int nq = 7, nv = 6;

  int numBodies() const { return static_cast<int>(bodies.size()); }
  int numJoints() const { return nv - 6; }
  int maxDepth() const;
  double totalMass() const;
  double minBodyMass(bool excludeBase = true) const;

  // Lookups throw InputError naming the model's file when the name is unknown.
  int bodyIndex(const std::string& name) const;
  int frameIndex(const std::string& name) const;
  int jointBody(const std::string& jointName) const;  // body whose joint has that name
  // Names of the velocity columns: base_wx … base_vz, then joint names in body order.
  std::vector<std::string> dofNames() const;

  // Recomputes qIndex/vIndex/nq/nv/subtreeSize/depth and checks the invariants (preorder, unit axes,
  // positive masses, positive-definite inertias). Throws InputError on violation.
  void finalize();
};

}  // namespace gaittune
