#include "gaittune/cycle/fixed_point.hpp"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace gaittune::cycle {

namespace {

using Clock = std::chrono::steady_clock;

// r(y) = S^-1 (P(x) - x), x = x0 + S y; its Jacobian from the central-difference dP/dx.
class StrideResidual final : public ceres::CostFunction {
 public:
  StrideResidual(const StrideMap& map, const Eigen::VectorXd& x0, double stepFraction, int* evaluations)
      : map_(map), x0_(x0), s_(map.scale()), step_(stepFraction), evaluations_(evaluations) {
    set_num_residuals(map.dimension());
    mutable_parameter_block_sizes()->push_back(map.dimension());
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int n = map_.dimension();
    const Eigen::Map<const Eigen::VectorXd> y(parameters[0], n);
    const Eigen::VectorXd x = x0_ + s_.cwiseProduct(y);
    const StrideStep st = map_.apply(x);
    ++*evaluations_;
    if (!st.ok) return false;  // Ceres shrinks the trust region
    Eigen::Map<Eigen::VectorXd>(residuals, n) = (st.x - x).cwiseQuotient(s_);
    if (jacobians && jacobians[0]) {
      Eigen::MatrixXd J;
      if (!mapJacobian(map_, x, step_, J)) return false;
      *evaluations_ += 2 * n;
      // d r / d y = S^-1 (J - I) S
      Eigen::MatrixXd Jr = s_.cwiseInverse().asDiagonal() * (J - Eigen::MatrixXd::Identity(n, n)) * s_.asDiagonal();
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], n, n) = Jr;
    }
    return true;
  }

 private:
  const StrideMap& map_;
  Eigen::VectorXd x0_, s_;
  double step_;
  int* evaluations_;
};

class Progress final : public ceres::IterationCallback {
 public:
  explicit Progress(const FixedPointOptions& o) : o_(o) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (o_.progress) o_.progress(s.iteration, s.cost, s.cumulative_time_in_seconds);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const FixedPointOptions& o_;
};

}  // namespace

bool mapJacobian(const StrideMap& map, const Eigen::VectorXd& x, double stepFraction, Eigen::MatrixXd& J,
                 std::string* message) {
  return mapJacobianSteps(map, x, stepFraction * map.scale(), J, message);
}

bool mapJacobianSteps(const StrideMap& map, const Eigen::VectorXd& x, const Eigen::VectorXd& steps, Eigen::MatrixXd& J,
                      std::string* message) {
  const int n = map.dimension();
  J.resize(n, n);
  for (int j = 0; j < n; ++j) {
    // A step that changes the gait's mode (or falls) is halved, up to three times: large steps ride over the
    // event-timing scatter, but a noisy gait may not take them.
    double h = steps[j];
    StrideStep a, b;
    for (int tries = 0; tries < 4; ++tries, h *= 0.5) {
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      a = map.apply(xp);
      b = map.apply(xm);
      if (a.ok && b.ok) break;
    }
    if (!a.ok || !b.ok) {
      if (message)
        *message =
            "stride map failed at the difference step of " + map.names()[j] + ": " + (a.ok ? b.message : a.message);
      return false;
    }
    J.col(j) = (a.x - b.x) / (2 * h);
  }
  return true;
}

bool mapJacobianRegression(const StrideMap& map, const Eigen::VectorXd& x, double stepFraction, int pairs,
                           std::uint64_t seed, Eigen::MatrixXd& J, std::string* message) {
  const int n = map.dimension();
  const Eigen::VectorXd s = map.scale();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd D(pairs, n), Y(pairs, n);
  int used = 0;
  for (int k = 0; k < pairs; ++k) {
    Eigen::VectorXd d(n);
    for (int i = 0; i < n; ++i) d[i] = stepFraction * s[i] * g(rng);
    const StrideStep a = map.apply(x + d), b = map.apply(x - d);
    if (!a.ok || !b.ok) continue;  // a perturbation that changes the mode says nothing about the linearisation
    D.row(used) = 2 * d.transpose();
    Y.row(used) = (a.x - b.x).transpose();
    ++used;
  }
  if (used < n + 5) {
    if (message) *message = "too few successful perturbed strides (" + std::to_string(used) + ")";
    return false;
  }
  // Solve in scaled coordinates (well conditioned): Y S^-1 = (D S^-1) (S^-1 J S)^T ... J^T = D^+ Y.
  const Eigen::MatrixXd Ds = D.topRows(used) * s.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd Ys = Y.topRows(used) * s.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd JsT = Ds.colPivHouseholderQr().solve(Ys);
  J = s.asDiagonal() * JsT.transpose() * s.cwiseInverse().asDiagonal();
  return J.allFinite();
}

FixedPointResult findFixedPoint(const StrideMap& map, const Eigen::VectorXd& x0, const FixedPointOptions& o) {
  FixedPointResult out;
  const auto t0 = Clock::now();
  const int n = map.dimension();
  const Eigen::VectorXd s = map.scale();
  const StrideStep first = map.apply(x0);
  out.mapEvaluations = 1;
  if (!first.ok) {
    out.message = "no stride from the start point: " + first.message;
    out.x = x0;
    return out;
  }
  out.residualScaledMaxInitial = ((first.x - x0).cwiseQuotient(s)).cwiseAbs().maxCoeff();

  std::vector<double> y(n, 0.0);
  ceres::Problem problem;
  problem.AddResidualBlock(new StrideResidual(map, x0, o.stepFraction, &out.mapEvaluations), nullptr, y.data());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.maxIterations;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-10;
  so.num_threads = 1;
  so.minimizer_progress_to_stdout = false;
  so.logging_type = ceres::SILENT;
  Progress cb(o);
  so.callbacks.push_back(&cb);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.ceresSummary = summary.BriefReport();

  out.x = x0 + s.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(y.data(), n));
  const StrideStep last = map.apply(out.x);
  ++out.mapEvaluations;
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!last.ok) {
    out.message = "the solution does not map to a next stride: " + last.message;
    return out;
  }
  out.residual = last.x - out.x;
  out.strideDuration = last.duration;
  out.residualScaledMax = out.residual.cwiseQuotient(s).cwiseAbs().maxCoeff();
  out.ok = summary.IsSolutionUsable() && out.residualScaledMax <= std::max(o.tolerance, out.residualScaledMaxInitial);
  out.message = out.ok ? (out.residualScaledMax <= o.tolerance ? "converged" : "converged above the tolerance")
                       : "Ceres: " + summary.message;
  return out;
}

FloquetResult floquetMultipliers(const StrideMap& map, const Eigen::VectorXd& xStar, double stepFraction,
                                 int dominantComponents, int pairs) {
  FloquetResult out;
  Eigen::MatrixXd J;
  if (pairs > 0 ? !mapJacobianRegression(map, xStar, stepFraction, pairs, 1, J, &out.message)
                : !mapJacobian(map, xStar, stepFraction, J, &out.message))
    return out;
  return floquetFromJacobian(map, std::move(J), dominantComponents);
}

FloquetResult floquetFromJacobian(const StrideMap& map, Eigen::MatrixXd J, int dominantComponents) {
  FloquetResult out;
  out.J = std::move(J);
  const int n = map.dimension();
  const Eigen::VectorXd s = map.scale();
  const auto names = map.names();
  // Eigen-decompose the scaled Jacobian S^-1 J S: same eigenvalues, eigenvectors comparable across units.
  const Eigen::MatrixXd Js = s.cwiseInverse().asDiagonal() * out.J * s.asDiagonal();
  Eigen::EigenSolver<Eigen::MatrixXd> es(Js);
  if (es.info() != Eigen::Success) {
    out.message = "eigen decomposition failed";
    return out;
  }
  for (int i = 0; i < n; ++i) {
    Multiplier m;
    m.value = es.eigenvalues()[i];
    m.magnitude = std::abs(m.value);
    const Eigen::VectorXd mag = es.eigenvectors().col(i).cwiseAbs();
    std::vector<int> idx(n);
    for (int k = 0; k < n; ++k) idx[k] = k;
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return mag[a] > mag[b]; });
    for (int k = 0; k < std::min(dominantComponents, n); ++k)
      m.dominant.emplace_back(names[idx[k]], mag[idx[0]] > 0 ? mag[idx[k]] / mag[idx[0]] : 0.0);
    out.multipliers.push_back(std::move(m));
  }
  std::stable_sort(out.multipliers.begin(), out.multipliers.end(),
                   [](const Multiplier& a, const Multiplier& b) { return a.magnitude > b.magnitude; });
  out.maxMagnitude = out.multipliers.empty() ? 0 : out.multipliers.front().magnitude;
  out.ok = std::isfinite(out.maxMagnitude);
  if (!out.ok) out.message = "non-finite multipliers";
  return out;
}

}  // namespace gaittune::cycle
