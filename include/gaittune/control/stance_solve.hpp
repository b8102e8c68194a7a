// Stance torques of the operational-space torso controller, paper Eq. 55:
//   tau_st = (W A)^+ W r,   A = J~_t^T S_st^T (6 x m),   r = Lambda~ xdd_d + b~ - J~_t^T S_sw^T tau_sw,
// the pseudoinverse with every singular value sigma_i < cut * sigma_max dropped (cut = 1/100 in the paper). The
// singular values are those of the Gram matrix G of W A (at most 6 x 6): where Cholesky on G proves that none is
// under the cut, the least-squares solution from that factor; otherwise G's Jacobi eigen-decomposition and the
// sum over the kept ones (docs/dynamics.md, "Eq. 55"). Fixed maximum sizes (m <= 12): no heap allocation.
//
// Also the cubic (Hermite) spline of the stance roll/pitch trajectories (Sec. 5.1).
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace gaittune {

constexpr int kMaxStanceJoints = 12;
using StanceMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxStanceJoints>;
using StanceVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStanceJoints, 1>;

struct TruncatedSolveInfo {
  int rank = 0;           // singular values kept
  int count = 0;          // singular values of W A (min(6, m))
  bool spectrum = false;  // sigma was computed (not needed when Cholesky proved every one above the cut)
  double sigma[6] = {};   // with spectrum: all singular values, descending
};

// x = (diag(w) A)^+ diag(w) r with the relative cut-off; returns what was kept.
TruncatedSolveInfo weightedTruncatedSolve(const StanceMatrix& A, const Eigen::Matrix<double, 6, 1>& r,
                                          const double w[6], double cut, StanceVector& x);

// p(t) on [t0, t0 + T] from (p0, v0) to (p1, v1); held at (p1, 0) afterwards.
struct CubicSpline {
  double t0 = 0, T = 1, p0 = 0, v0 = 0, p1 = 0, v1 = 0;
  void eval(double t, double& p, double& v) const {
    if (t >= t0 + T) {
      p = p1;
      v = 0;
      return;
    }
    const double s = std::max(0.0, (t - t0) / T);
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    p = h00 * p0 + h10 * T * v0 + h01 * p1 + h11 * T * v1;
    const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
    v = (d00 * p0 + d01 * p1) / T + d10 * v0 + d11 * v1;
  }
};

}  // namespace gaittune
