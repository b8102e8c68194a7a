// Spatial (6-D) vector algebra, Featherstone's RBDA ch. 2; paper Sec. 2.2, Eqs. 1-5.
//
// Legend (angular first, as in the paper):
//   Vec6 motion m = [w; v]     spatial velocity / acceleration of a body frame
//   Vec6 force  f = [n; f]     moment about the frame origin, then force
//   Transform X = {E, r}       iX_p: motion from frame p to frame i; E = iR_p, r = p-position of i's origin
//                              X*[w; v] = [E w; E (v - r x w)]          (Eq. 2)
//   X.applyTranspose(f)        iX_p^T: force from frame i to frame p
//   crossMotion(v) m  = v x m  crossForce(v) f = v x* f                  (Eq. 5)
//   Inertia {m, h = m c, Ibar} rigid-body inertia about the frame origin (Eq. 3), Ibar = I_cm + m S(c) S(c)^T
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace gaittune {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;

// S(p): S(p) w = p x w.
inline Mat3 skew(const Vec3& p) {
  Mat3 s;
  s << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return s;
}

inline Vec6 crossMotion(const Vec6& v, const Vec6& m) {
  Vec6 out;
  const auto w = v.head<3>();
  const auto vl = v.tail<3>();
  out.head<3>() = w.cross(m.head<3>());
  out.tail<3>() = w.cross(m.tail<3>()) + vl.cross(m.head<3>());
  return out;
}

inline Vec6 crossForce(const Vec6& v, const Vec6& f) {
  Vec6 out;
  const auto w = v.head<3>();
  const auto vl = v.tail<3>();
  out.head<3>() = w.cross(f.head<3>()) + vl.cross(f.tail<3>());
  out.tail<3>() = w.cross(f.tail<3>());
  return out;
}

// 6x6 matrix of v x (for motion vectors).
inline Mat6 crossMotionMatrix(const Vec6& v) {
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = skew(v.head<3>());
  m.bottomRightCorner<3, 3>() = skew(v.head<3>());
  m.bottomLeftCorner<3, 3>() = skew(v.tail<3>());
  return m;
}

// Plucker transform iX_p stored as rotation E = iR_p and translation r (p coordinates of i's origin).
struct Transform {
  Mat3 E = Mat3::Identity();
  Vec3 r = Vec3::Zero();

  static Transform identity() { return {}; }
  // Frame i is rotated by R (p <- i) and displaced by r from frame p.
  static Transform fromPose(const Mat3& R_p_i, const Vec3& r_p) { return {R_p_i.transpose(), r_p}; }

  Vec6 apply(const Vec6& m) const {
    Vec6 out;
    out.head<3>() = E * m.head<3>();
    out.tail<3>() = E * (m.tail<3>() - r.cross(m.head<3>()));
    return out;
  }
  // Inverse map on motion vectors: pX_i m.
  Vec6 applyInverse(const Vec6& m) const {
    Vec6 out;
    out.head<3>() = E.transpose() * m.head<3>();
    out.tail<3>() = E.transpose() * m.tail<3>() + r.cross(out.head<3>());
    return out;
  }
  // iX_p^T f: force in i coordinates to p coordinates.
  Vec6 applyTranspose(const Vec6& f) const {
    Vec6 out;
    out.tail<3>() = E.transpose() * f.tail<3>();
    out.head<3>() = E.transpose() * f.head<3>() + r.cross(out.tail<3>());
    return out;
  }
  // Force from p coordinates to i coordinates: iX_p^{-T} f = iX_p^* f.
  Vec6 applyForce(const Vec6& f) const {
    Vec6 out;
    out.head<3>() = E * (f.head<3>() - r.cross(f.tail<3>()));
    out.tail<3>() = E * f.tail<3>();
    return out;
  }
  // Composition: (this * other) = iX_p * pX_k = iX_k.
  Transform operator*(const Transform& o) const { return {E * o.E, o.r + o.E.transpose() * r}; }
  Transform inverse() const { return {E.transpose(), -E * r}; }

  Mat6 matrix() const {
    Mat6 X = Mat6::Zero();
    X.topLeftCorner<3, 3>() = E;
    X.bottomRightCorner<3, 3>() = E;
    X.bottomLeftCorner<3, 3>() = -E * skew(r);
    return X;
  }
  // Rotation of frame i relative to frame p (p <- i) and position of i's origin in p.
  Mat3 rotation() const { return E.transpose(); }
  const Vec3& translation() const { return r; }
};

// Rigid-body spatial inertia about a frame origin (Eq. 3).
struct Inertia {
  double m = 0;
  Vec3 h = Vec3::Zero();     // m c
  Mat3 Ibar = Mat3::Zero();  // rotational inertia about the frame origin

  static Inertia fromMassComInertia(double mass, const Vec3& com, const Mat3& I_cm) {
    return {mass, mass * com, I_cm + mass * skew(com) * skew(com).transpose()};
  }
  Vec3 com() const { return m > 0 ? Vec3(h / m) : Vec3::Zero(); }
  Mat3 inertiaAtCom() const { return Ibar - m * skew(com()) * skew(com()).transpose(); }

  Mat6 matrix() const {
    Mat6 I;
    I.topLeftCorner<3, 3>() = Ibar;
    I.topRightCorner<3, 3>() = skew(h);
    I.bottomLeftCorner<3, 3>() = skew(h).transpose();
    I.bottomRightCorner<3, 3>() = m * Mat3::Identity();
    return I;
  }
  Vec6 operator*(const Vec6& v) const {
    Vec6 f;
    f.head<3>() = Ibar * v.head<3>() + h.cross(v.tail<3>());
    f.tail<3>() = m * v.tail<3>() - h.cross(v.head<3>());
    return f;
  }
  Inertia operator+(const Inertia& o) const { return {m + o.m, h + o.h, Ibar + o.Ibar}; }
  // Same body expressed in frame p, given X = iX_p: pX_i^* I iX_p (RBDA Eq. 2.66).
  Inertia transformedToParent(const Transform& X) const {
    const Mat3 Et = X.E.transpose();
    const Vec3 hp = Et * h;  // h in p orientation, still about i's origin
    Inertia out;
    out.m = m;
    out.h = hp + m * X.r;
    out.Ibar = Et * Ibar * X.E + skew(X.r) * skew(hp).transpose() + skew(hp + m * X.r) * skew(X.r).transpose();
    return out;
  }
};

// A point mass M at position c (Table 2: L_c^T I_c for the spherical contact joint reduces to exactly this).
inline Mat6 pointMassInertia(double M, const Vec3& c) {
  return Inertia{M, M * c, M * skew(c) * skew(c).transpose()}.matrix();
}

// Transform of motion by a symmetric 6x6 articulated inertia: pX_i^T IA iX_p.
inline Mat6 congruenceToParent(const Transform& X, const Mat6& IA) {
  const Mat6 Xm = X.matrix();
  return Xm.transpose() * IA * Xm;
}

// Rotation about a unit axis by angle q, as iR_p for a joint (the child rotated by q relative to the joint frame).
inline Mat3 axisRotation(const Vec3& axis, double q) { return Eigen::AngleAxisd(q, axis).toRotationMatrix(); }

// An angle wrapped to (-pi, pi] (heading errors).
inline double wrapAngle(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

}  // namespace gaittune
