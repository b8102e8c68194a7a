// Internal helpers: the motion subspace Phi of a 1-DoF joint applied without forming 6-vectors of zeros.
#pragma once

#include "gaittune/model/model.hpp"

namespace gaittune::detail {

inline Vec6 phi(const Body& b) {
  Vec6 s = Vec6::Zero();
  if (b.jointType == JointType::Revolute)
    s.head<3>() = b.axis;
  else
    s.tail<3>() = b.axis;
  return s;
}

// Phi^T f for a force vector.
inline double phiDot(const Body& b, const Vec6& f) {
  return b.jointType == JointType::Revolute ? b.axis.dot(f.head<3>()) : b.axis.dot(f.tail<3>());
}

// M Phi for a 6x6 matrix M.
inline Vec6 matPhi(const Body& b, const Mat6& M) {
  return b.jointType == JointType::Revolute ? Vec6(M.leftCols<3>() * b.axis) : Vec6(M.rightCols<3>() * b.axis);
}

// E^T B E for E a rotation about the coordinate axis k (E(i,i) = E(j,j) = c, E(i,j) = s, E(j,i) = -s with
// (k, i, j) cyclic): only the i, j rows and columns mix, 24 multiplications instead of 54.
inline Mat3 coordinateRotationCongruence(int k, double c, double s, const Mat3& B) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  Mat3 Y;
  Y.col(k) = B.col(k);
  Y.col(i) = c * B.col(i) - s * B.col(j);
  Y.col(j) = s * B.col(i) + c * B.col(j);
  Mat3 out;
  out.row(k) = Y.row(k);
  out.row(i) = c * Y.row(i) - s * Y.row(j);
  out.row(j) = s * Y.row(i) + c * Y.row(j);
  return out;
}

// X^T M X for a Plucker transform X and a symmetric 6x6 M, exploiting X's block structure. `axis` >= 0 says X's
// rotation is about that coordinate axis (a revolute joint about +-e_k behind a translation-only Xtree).
inline Mat6 congruence(const Transform& X, const Mat6& M, int axis = -1) {
  // X = [E 0; -E S(r) E] = [E 0; 0 E] [1 0; -S(r) 1]. First T = blockdiag(E)^T M blockdiag(E).
  const Mat3& E = X.E;
  Mat6 T;
  if (axis >= 0) {
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    const double c = E(i, i), s = E(i, j);
    T.topLeftCorner<3, 3>() = coordinateRotationCongruence(axis, c, s, M.topLeftCorner<3, 3>());
    T.topRightCorner<3, 3>() = coordinateRotationCongruence(axis, c, s, M.topRightCorner<3, 3>());
    T.bottomRightCorner<3, 3>() = coordinateRotationCongruence(axis, c, s, M.bottomRightCorner<3, 3>());
  } else {
    T.topLeftCorner<3, 3>().noalias() = E.transpose() * M.topLeftCorner<3, 3>() * E;
    T.topRightCorner<3, 3>().noalias() = E.transpose() * M.topRightCorner<3, 3>() * E;
    T.bottomRightCorner<3, 3>().noalias() = E.transpose() * M.bottomRightCorner<3, 3>() * E;
  }
  T.bottomLeftCorner<3, 3>() = T.topRightCorner<3, 3>().transpose();
  // Then Y^T T Y with Y = [1 0; -S 1]: blocks A,Bm,C (T = [A Bm; Bm^T C]).
  const Mat3 S = skew(X.r);
  const Mat3 CS = T.bottomRightCorner<3, 3>() * S;  // C S
  const Mat3 BS = T.topRightCorner<3, 3>() * S;     // Bm S
  Mat6 out;
  // top-left: A - Bm S - (Bm S)^T + S^T C S  (S^T = -S)
  out.topLeftCorner<3, 3>() = T.topLeftCorner<3, 3>() - BS - BS.transpose() - S * CS;
  out.topRightCorner<3, 3>() = T.topRightCorner<3, 3>() + S * T.bottomRightCorner<3, 3>();
  out.bottomLeftCorner<3, 3>() = out.topRightCorner<3, 3>().transpose();
  out.bottomRightCorner<3, 3>() = T.bottomRightCorner<3, 3>();
  return out;
}

// The congruence fast path applies to a revolute joint about +-e_k behind a translation-only Xtree.
inline int fastAxis(const Body& b) {
  return (b.jointType == JointType::Revolute && b.treeRotationIdentity) ? b.coordinateAxis : -1;
}

}  // namespace gaittune::detail
