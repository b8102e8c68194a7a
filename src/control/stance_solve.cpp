#include "gaittune/control/stance_solve.hpp"

#include <Eigen/SVD>

namespace gaittune {

TruncatedSolveInfo weightedTruncatedSolve(const StanceMatrix& A, const Eigen::Matrix<double, 6, 1>& r,
                                          const double w[6], double cut, StanceVector& x) {
  StanceMatrix WA = A;
  Eigen::Matrix<double, 6, 1> Wr = r;
  for (int i = 0; i < 6; ++i) {
    WA.row(i) *= w[i];
    Wr[i] *= w[i];
  }
  Eigen::JacobiSVD<StanceMatrix> svd(WA, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  TruncatedSolveInfo info;
  info.count = static_cast<int>(s.size());
  for (int i = 0; i < info.count; ++i) info.sigma[i] = s[i];
  x.setZero(A.cols());
  if (info.count == 0 || !(s[0] > 0)) return info;
  const double tol = cut * s[0];
  // x = V S^-1 U^T Wr over the kept singular values (those >= tol).
  for (int i = 0; i < info.count; ++i) {
    if (s[i] < tol) continue;
    ++info.rank;
    x.noalias() += svd.matrixV().col(i) * (svd.matrixU().col(i).dot(Wr) / s[i]);
  }
  return info;
}

}  // namespace gaittune
