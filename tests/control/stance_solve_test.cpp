// Eq. 55's truncated weighted pseudoinverse: singular values below cut * sigma_max are dropped, exactly those;
// the result matches an SVD built by hand from known factors.
#include "gaittune/control/stance_solve.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

namespace gaittune {
namespace {

Eigen::MatrixXd randomOrthogonal(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = g(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  return qr.householderQ();
}

TEST(StanceSolve, CutOffDropsExactlyTheSmallSingularValues) {
  std::mt19937 rng(3);
  for (int m : {4, 6, 8}) {
    const int k = std::min(6, m);
    const Eigen::MatrixXd U = randomOrthogonal(6, rng), V = randomOrthogonal(m, rng);
    // Singular values around the 1/100 cut: 0.0101 and 0.0099 of sigma_max straddle it.
    std::vector<double> s = {50.0, 7.0, 1.3, 0.505, 0.495, 0.2};
    s.resize(k);
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, m);
    for (int i = 0; i < k; ++i) S(i, i) = s[i];
    const Eigen::MatrixXd A = U * S * V.transpose();
    Eigen::Matrix<double, 6, 1> r;
    for (int i = 0; i < 6; ++i) r[i] = std::sin(1.0 + i);
    const double w[6] = {1, 1, 1, 1, 1, 1};
    StanceVector x;
    const TruncatedSolveInfo info = weightedTruncatedSolve(A, r, w, 0.01, x);
    int expectRank = 0;
    for (double v : s) expectRank += v >= 0.01 * 50.0;
    EXPECT_EQ(info.rank, expectRank) << "m = " << m;
    ASSERT_EQ(info.count, k);
    for (int i = 0; i < k; ++i) EXPECT_NEAR(info.sigma[i], s[i], 1e-10);
    // Reference from the known factors: sum over kept i of v_i u_i^T r / s_i.
    Eigen::VectorXd ref = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < k; ++i)
      if (s[i] >= 0.5) ref += V.col(i) * (U.col(i).dot(r) / s[i]);
    EXPECT_LT((x - ref).norm(), 1e-10 * ref.norm()) << "m = " << m;
    // With no cut-off the full pseudoinverse: the least-squares solution of minimum norm.
    StanceVector xFull;
    weightedTruncatedSolve(A, r, w, 0.0, xFull);
    const Eigen::VectorXd ls = A.completeOrthogonalDecomposition().solve(Eigen::VectorXd(r));
    EXPECT_LT((xFull - ls).norm(), 1e-9 * ls.norm());
  }
}

// Both ways of deciding the cut (Cholesky's proof that nothing falls under it, Jacobi's singular values) keep the
// singular values an SVD keeps and give its solution, for the smallest one on either side of the cut and far from it.
TEST(StanceSolve, CholeskyAndJacobiPathsKeepWhatTheSvdKeeps) {
  std::mt19937 rng(11);
  int proved = 0, decomposed = 0;
  for (double smallest : {0.002, 0.0098, 0.0102, 0.02, 0.05, 0.2, 0.5}) {
    for (int m : {4, 6}) {
      const Eigen::MatrixXd U = randomOrthogonal(6, rng), V = randomOrthogonal(m, rng);
      std::vector<double> s = {1.0, 0.7, 0.6, 0.4, 0.3, smallest};
      s.erase(s.begin() + m - 1, s.end() - 1);  // m values, the smallest last
      Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, m);
      for (int i = 0; i < m; ++i) S(i, i) = 50 * s[i];
      const Eigen::MatrixXd A = U * S * V.transpose();
      Eigen::Matrix<double, 6, 1> r;
      for (int i = 0; i < 6; ++i) r[i] = std::cos(0.3 + 2 * i);
      const double w[6] = {1, 1, 1, 1, 1, 1};
      StanceVector x;
      const TruncatedSolveInfo info = weightedTruncatedSolve(A, r, w, 0.01, x);
      const bool kept = smallest >= 0.01;
      EXPECT_EQ(info.rank, kept ? m : m - 1) << "smallest " << smallest << ", m = " << m;
      (info.spectrum ? decomposed : proved) += 1;
      Eigen::VectorXd ref = Eigen::VectorXd::Zero(m);
      for (int i = 0; i < m - (kept ? 0 : 1); ++i) ref += V.col(i) * (U.col(i).dot(r) / (50 * s[i]));
      EXPECT_LT((x - ref).norm(), 1e-10 * ref.norm()) << "smallest " << smallest << ", m = " << m;
    }
  }
  EXPECT_GT(proved, 0);
  EXPECT_GT(decomposed, 0);
}

TEST(StanceSolve, WeightsScaleTheResidualRows) {
  // A 6 x 4 problem without an exact solution: the weighted solve minimises |W (A x - r)|.
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  StanceMatrix A(6, 4);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j) A(i, j) = g(rng);
  Eigen::Matrix<double, 6, 1> r;
  for (int i = 0; i < 6; ++i) r[i] = g(rng);
  const double w[6] = {10, 10, 1, 1, 3, 1};
  StanceVector x;
  weightedTruncatedSolve(A, r, w, 0.0, x);
  Eigen::MatrixXd WA = A;
  Eigen::VectorXd Wr = r;
  for (int i = 0; i < 6; ++i) WA.row(i) *= w[i], Wr[i] *= w[i];
  const Eigen::VectorXd ref = (WA.transpose() * WA).ldlt().solve(WA.transpose() * Wr);
  EXPECT_LT((x - ref).norm(), 1e-10 * ref.norm());
}

TEST(StanceSolve, CubicSplineMeetsItsEnds) {
  CubicSpline c{1.0, 0.2, 0.1, -0.5, -0.05, 0.3};
  double p, v;
  c.eval(1.0, p, v);
  EXPECT_NEAR(p, 0.1, 1e-14);
  EXPECT_NEAR(v, -0.5, 1e-12);
  c.eval(1.2 - 1e-12, p, v);
  EXPECT_NEAR(p, -0.05, 1e-9);
  EXPECT_NEAR(v, 0.3, 1e-6);
  // The rate is the derivative of the position (central difference).
  double pa, pb, va, vb;
  c.eval(1.1 - 1e-6, pa, va);
  c.eval(1.1 + 1e-6, pb, vb);
  c.eval(1.1, p, v);
  EXPECT_NEAR((pb - pa) / 2e-6, v, 1e-6);
  c.eval(2.0, p, v);
  EXPECT_EQ(p, -0.05);
  EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace gaittune
