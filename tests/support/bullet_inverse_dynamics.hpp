// Declarations of the part of Bullet's InverseDynamics library (libBulletInverseDynamics-float64, package
// libbullet-extras-dev) the tests use. Debian's libbullet-extras-dev 3.24 ships the libraries but not
// MultiBodyTree.hpp / IDConfig.hpp (/usr/include/bullet/BulletInverseDynamics holds only an empty details/),
// so the interface is declared here to match the library's ABI: namespace btInverseDynamicsBullet3 (Bullet's
// types configuration), idScalar = btScalar = double, vec3/mat33/vecx deriving from btVector3/btMatrix3x3/
// btVectorX<double>, matxx = btMatrixX<double> (checked against `nm -DC` of the library).
//
// Conventions of MultiBodyTree (from its documentation, checked numerically in the tests):
//   body frames at the joint, mass moments about that origin in body coordinates;
//   FLOATING root: q = [Euler x-y-z angles, position in world], u = [omega, v] in BODY coordinates,
//   dot_u linear part = the classical acceleration of the body origin in body coordinates (not d/dt of u);
//   REVOLUTE: body_T_parent(q) = R(axis, q)^T body_T_parent_ref.
#pragma once

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btMatrixX.h>
#include <LinearMath/btVector3.h>

namespace btInverseDynamicsBullet3 {

using idScalar = btScalar;
using matxx = btMatrixX<idScalar>;

class vec3 : public btVector3 {
 public:
  vec3() : btVector3() {}
  vec3(const btVector3& v) : btVector3(v) {}
  idScalar& operator()(int i) { return (*this)[i]; }
  const idScalar& operator()(int i) const { return (*this)[i]; }
};

class mat33 : public btMatrix3x3 {
 public:
  mat33() : btMatrix3x3() {}
  mat33(const btMatrix3x3& m) : btMatrix3x3(m) {}
  idScalar& operator()(int i, int j) { return (*this)[i][j]; }
  const idScalar& operator()(int i, int j) const { return (*this)[i][j]; }
};

class vecx : public btVectorX<idScalar> {
 public:
  explicit vecx(int size) : btVectorX<idScalar>(size) {}
  idScalar& operator()(int i) { return (*this)[i]; }
  const idScalar& operator()(int i) const { return (*this)[i]; }
};

enum JointType { FIXED = 0, REVOLUTE, PRISMATIC, FLOATING, SPHERICAL };

class MultiBodyTree {
 public:
  MultiBodyTree();
  ~MultiBodyTree();
  MultiBodyTree(const MultiBodyTree&) = delete;
  MultiBodyTree& operator=(const MultiBodyTree&) = delete;
  int addBody(int body_index, int parent_index, JointType joint_type, const vec3& parent_r_parent_body_ref,
              const mat33& body_T_parent_ref, const vec3& body_axis_of_motion, idScalar mass,
              const vec3& body_r_body_com, const mat33& body_I_body, const int user_int, void* user_ptr);
  int finalize();
  int calculateInverseDynamics(const vecx& q, const vecx& u, const vecx& dot_u, vecx* joint_forces);
  int calculateMassMatrix(const vecx& q, matxx* mass_matrix);
  int setGravityInWorldFrame(const vec3& gravity);
  int getBodyOrigin(const int body_index, vec3* world_origin) const;
  int getBodyTransform(const int body_index, mat33* world_T_body) const;
  int calculatePositionKinematics(const vecx& q);

 private:
  // The library's members (three flags and two pointers); padded so an object allocated here is never
  // smaller than the library's.
  bool flags_[3];
  void* impl_;
  void* initCache_;
  char pad_[64];
};

}  // namespace btInverseDynamicsBullet3
