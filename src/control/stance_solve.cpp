#include "gaittune/control/stance_solve.hpp"

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <utility>

namespace gaittune {

namespace {

template <int N>
using Square = Eigen::Matrix<double, N, N>;

// The pairs (p, q) of a cyclic Jacobi sweep over N indices in round-robin order (the circle method; an odd N gets
// a dummy index N): the N/2 rotations of a round touch disjoint rows, so their sines and cosines, square roots and
// divisions, do not wait for each other.
template <int N>
constexpr auto roundRobinPairs() {
  constexpr int M = N + (N & 1);
  std::array<std::pair<int, int>, M*(M - 1) / 2> out{};
  int n = 0;
  for (int round = 0; round < M - 1; ++round)
    for (int k = 0; k < M / 2; ++k) {
      int p = k == 0 ? M - 1 : (round + k) % (M - 1);
      int q = (round + M - 1 - k) % (M - 1);
      if (p > q) std::swap(p, q);
      out[n++] = {p, q};
    }
  return out;
}

// Cyclic Jacobi eigenvalue iteration on a symmetric positive semi-definite G (Golub & Van Loan, Sec. 8.5): G ends
// diagonal (the eigenvalues), V holds the eigenvectors. A pair is rotated while its off-diagonal element is not
// negligible relative to its diagonal ones, the test under which Jacobi's small eigenvalues keep their relative
// accuracy (Demmel & Veselic); sweeps stop when one rotates nothing.
template <int N>
void symmetricJacobi(Square<N>& G, Square<N>& V) {
  constexpr auto pairs = roundRobinPairs<N>();
  constexpr double kTol2 = 1e-30;  // (1e-15)^2
  V.setIdentity();
  for (int sweep = 0; sweep < 30; ++sweep) {
    bool rotated = false;
    for (const auto& [p, q] : pairs) {
      if (q >= N) continue;
      const double gpq = G(p, q);
      if (!(gpq * gpq > kTol2 * G(p, p) * G(q, q))) continue;
      rotated = true;
      // tan of the angle that zeroes G(p, q), the smaller root (|angle| <= pi/4)
      const double theta = (G(q, q) - G(p, p)) / (2 * gpq);
      const double t = std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1));
      const double c = 1 / std::sqrt(t * t + 1), s = t * c;
      G(p, p) -= t * gpq;
      G(q, q) += t * gpq;
      G(p, q) = G(q, p) = 0;
      for (int k = 0; k < N; ++k) {
        if (k != p && k != q) {
          const double gkp = G(k, p), gkq = G(k, q);
          G(k, p) = G(p, k) = c * gkp - s * gkq;
          G(k, q) = G(q, k) = s * gkp + c * gkq;
        }
        const double vkp = V(k, p), vkq = V(k, q);
        V(k, p) = c * vkp - s * vkq;
        V(k, q) = s * vkp + c * vkq;
      }
    }
    if (!rotated) break;
  }
}

// trace(G^-1) = |L^-1|_F^2 from G's Cholesky factor L (the lower triangle of llt): L^-1 column by column by
// forward substitution.
template <int N>
double inverseTrace(const Square<N>& llt) {
  double sum = 0;
  for (int c = 0; c < N; ++c) {
    double y[N];
    for (int i = c; i < N; ++i) {
      double v = i == c ? 1.0 : 0.0;
      for (int k = c; k < i; ++k) v -= llt(i, k) * y[k];
      y[i] = v / llt(i, i);
      sum += y[i] * y[i];
    }
  }
  return sum;
}

// Eq. 55 on the N x N Gram matrix of the weighted stance matrix B = diag(w) A: G = B^T B for a tall B (N = m <= 6
// columns), G = B B^T for a wide one (N = 6 < m). G's eigenvalues are the squared singular values of B, so the cut
// sigma_i < cut sigma_max is lambda_i < cut^2 lambda_max, decided on the same numbers:
//  - if G's Cholesky factor exists and trace(G) trace(G^-1) = (sum lambda)(sum 1/lambda) >= lambda_max/lambda_min
//    is at most 1/cut^2, no singular value can fall under the cut, and x is the least-squares (tall) or least-norm
//    (wide) solution from that factor, as the SVD's would be;
//  - otherwise G's eigen-decomposition by Jacobi gives every singular value, and x sums the kept ones.
template <int N, bool Wide>
TruncatedSolveInfo gramSolve(const StanceMatrix& B, const Eigen::Matrix<double, 6, 1>& Bt_r_or_r, double cut,
                             StanceVector& x) {
  Square<N> G;
  Eigen::Matrix<double, N, 1> g;
  if constexpr (Wide) {
    G.noalias() = B * B.transpose();
    g = Bt_r_or_r;
  } else {
    const Eigen::Matrix<double, 6, N> Bf = B;
    G.noalias() = Bf.transpose() * Bf;
    g.noalias() = Bf.transpose() * Bt_r_or_r;
  }
  TruncatedSolveInfo info;
  info.count = N;
  const Eigen::LLT<Square<N>> llt(G);
  if (llt.info() == Eigen::Success) {
    const double bound = G.trace() * inverseTrace<N>(llt.matrixLLT());
    if (bound * cut * cut <= 1) {
      info.rank = N;
      const Eigen::Matrix<double, N, 1> y = llt.solve(g);
      if constexpr (Wide)
        x.noalias() = B.transpose() * y;
      else
        x = y;
      return info;
    }
  }
  Square<N> V;
  symmetricJacobi<N>(G, V);
  std::array<int, N> order;
  for (int i = 0; i < N; ++i) order[i] = i;
  for (int i = 1; i < N; ++i)  // descending eigenvalues (insertion sort: N <= 6)
    for (int j = i; j > 0 && G(order[j], order[j]) > G(order[j - 1], order[j - 1]); --j)
      std::swap(order[j], order[j - 1]);
  info.spectrum = true;
  for (int i = 0; i < N; ++i) info.sigma[i] = std::sqrt(std::max(G(order[i], order[i]), 0.0));
  Eigen::Matrix<double, N, 1> y = Eigen::Matrix<double, N, 1>::Zero();
  const double tol = cut * info.sigma[0];
  for (int i = 0; i < N; ++i) {
    if (info.sigma[i] < tol || !(info.sigma[i] > 0)) continue;  // a zero singular value has no inverse
    ++info.rank;
    const auto v = V.col(order[i]);
    y += v * (v.dot(g) / G(order[i], order[i]));
  }
  if constexpr (Wide)
    x.noalias() = B.transpose() * y;
  else
    x = y;
  return info;
}

}  // namespace

TruncatedSolveInfo weightedTruncatedSolve(const StanceMatrix& A, const Eigen::Matrix<double, 6, 1>& r,
                                          const double w[6], double cut, StanceVector& x) {
  StanceMatrix WA = A;
  Eigen::Matrix<double, 6, 1> Wr = r;
  for (int i = 0; i < 6; ++i) {
    WA.row(i) *= w[i];
    Wr[i] *= w[i];
  }
  x.setZero(A.cols());
  switch (A.cols()) {
    case 0:
      return {};
    case 1:
      return gramSolve<1, false>(WA, Wr, cut, x);
    case 2:
      return gramSolve<2, false>(WA, Wr, cut, x);
    case 3:
      return gramSolve<3, false>(WA, Wr, cut, x);
    case 4:
      return gramSolve<4, false>(WA, Wr, cut, x);
    case 5:
      return gramSolve<5, false>(WA, Wr, cut, x);
    case 6:
      return gramSolve<6, false>(WA, Wr, cut, x);
    default:
      return gramSolve<6, true>(WA, Wr, cut, x);
  }
}

}  // namespace gaittune
