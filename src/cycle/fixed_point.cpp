#include "gaittune/cycle/fixed_point.hpp"

#include <ceres/ceres.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>

namespace gaittune::cycle {

namespace {

using Clock = std::chrono::steady_clock;

// r(y) = S^-1 (P(x) - x), x = x0 + S y; its Jacobian from the central-difference dP/dx.
class StrideResidual final : public ceres::CostFunction {
 public:
  StrideResidual(const StrideMap& map, const Eigen::VectorXd& x0, double stepFraction, bool detectJumps,
                 int* evaluations)
      : map_(map), x0_(x0), s_(map.scale()), step_(stepFraction), jumps_(detectJumps), evaluations_(evaluations) {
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
      if (!mapJacobian(map_, x, step_, J, nullptr, nullptr, jumps_)) return false;
      *evaluations_ += 2 * n + jumps_;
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
  bool jumps_;
  int* evaluations_;
};

class Progress final : public ceres::IterationCallback {
 public:
  Progress(const FixedPointOptions& o, int offset, double stopBelow) : o_(o), offset_(offset), stop_(stopBelow) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (o_.progress) o_.progress(offset_ + s.iteration, s.cost, s.cumulative_time_in_seconds);
    // cost = |r|^2 / 2
    return std::sqrt(2 * s.cost) < stop_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  const FixedPointOptions& o_;
  int offset_;
  double stop_;
};

}  // namespace

bool mapJacobian(const StrideMap& map, const Eigen::VectorXd& x, double stepFraction, Eigen::MatrixXd& J,
                 std::string* message, JacobianInfo* info, bool detectJumps) {
  return mapJacobianSteps(map, x, stepFraction * map.scale(), J, message, info, detectJumps);
}

bool mapJacobianSteps(const StrideMap& map, const Eigen::VectorXd& x, const Eigen::VectorXd& steps, Eigen::MatrixXd& J,
                      std::string* message, JacobianInfo* info, bool detectJumps) {
  const int n = map.dimension();
  const Eigen::VectorXd s = map.scale();
  J.resize(n, n);
  if (info) *info = {};
  const StrideStep p0 = detectJumps ? map.apply(x) : StrideStep{true, x, 0, ""};  // for one-sided differences
  if (!p0.ok) {
    if (message) *message = "stride map failed at the point itself: " + p0.message;
    return false;
  }
  // Column j from its own map evaluations only, so the columns may run in any order, on any thread: J is the same
  // bits on any number of threads. The first failing column (in j order) decides the message, as a serial loop.
  std::vector<std::string> failed(n);
  std::vector<JacobianInfo> counts(n);
  std::atomic<int> firstFailure{n};
  auto column = [&](int j) {
    if (j > firstFailure.load(std::memory_order_relaxed)) return;  // a column before it failed: not needed
    double h = steps[j];
    for (int shrink = 0;; ++shrink) {
      // A step that changes the gait's mode (or falls) is halved, up to three times: near a mode boundary the
      // neighbourhood that keeps the mode may be smaller than the requested step.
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
        failed[j] =
            "stride map failed at the difference step of " + map.names()[j] + ": " + (a.ok ? b.message : a.message);
        for (int f = firstFailure.load(); j < f && !firstFailure.compare_exchange_weak(f, j);) {
        }
        return;
      }
      // Forward and backward differences agree on a smooth map (to O(h) curvature); a discontinuity within the
      // step (an event moving across a 1 ms control tick) puts jump / h into one of them only.
      const Eigen::VectorXd fwd = (a.x - p0.x) / h, bwd = (p0.x - b.x) / h;
      const double nf = fwd.cwiseQuotient(s).norm() * s[j], nb = bwd.cwiseQuotient(s).norm() * s[j];
      const double gap = (fwd - bwd).cwiseQuotient(s).norm() * s[j];
      if (!detectJumps || !(gap > 0.25 * (nf + nb) && gap > 1.0)) {
        J.col(j) = (a.x - b.x) / (2 * h);
        return;
      }
      if (shrink < 2) {
        h *= 0.1;  // a jump between h / 10 and h of x: a smaller step may stay clear of it
        ++counts[j].shrunk;
        continue;
      }
      J.col(j) = nf <= nb ? fwd : bwd;  // x lies within h of the jump: the side without it
      ++counts[j].oneSided;
      return;
    }
  };
  if (map.concurrentApply() && n > 1)
    // Isolated: while this thread waits for the columns it takes only columns, never an unrelated task of the
    // caller's arena (a whole tuning run, say) that would hold the Jacobian up until it ends.
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, n, 1),
          [&](const tbb::blocked_range<int>& r) {
            for (int j = r.begin(); j < r.end(); ++j) column(j);
          },
          tbb::simple_partitioner());
    });
  else
    for (int j = 0; j < n && firstFailure.load() == n; ++j) column(j);
  const int bad = firstFailure.load();
  if (info)
    for (int j = 0; j <= std::min(bad, n - 1); ++j) {
      info->shrunk += counts[j].shrunk;
      info->oneSided += counts[j].oneSided;
    }
  if (bad < n) {
    if (message) *message = failed[bad];
    return false;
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

  // One Levenberg-Marquardt solve from `base` with the given finite-difference step; stops early once the scaled
  // residual's norm is below `stopBelow`.
  Eigen::VectorXd x = x0;
  ceres::Solver::Summary summary;
  auto solve = [&](double step, bool detectJumps, int maxIterations, double stopBelow, int iterationOffset) {
    const Eigen::VectorXd base = x;
    std::vector<double> y(n, 0.0);
    ceres::Problem problem;
    problem.AddResidualBlock(new StrideResidual(map, base, step, detectJumps, &out.mapEvaluations), nullptr, y.data());
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = maxIterations;
    so.function_tolerance = 1e-12;
    so.gradient_tolerance = 1e-14;
    so.parameter_tolerance = 1e-10;
    so.num_threads = 1;
    so.minimizer_progress_to_stdout = false;
    so.logging_type = ceres::SILENT;
    Progress cb(o, iterationOffset, stopBelow);
    so.callbacks.push_back(&cb);
    summary = ceres::Solver::Summary{};
    ceres::Solve(so, &problem, &summary);
    x = base + s.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(y.data(), n));
    return static_cast<int>(summary.iterations.size()) - 1;
  };
  // Globalisation: the local Jacobian (steps of 1e-3 s) is exact between the map's jumps but LM from the settled
  // point can stall against a jump (every trial step crosses it); a secant Jacobian over coarse steps sees past
  // the jumps and brings the iterate to the fixed point's cell, where the fine steps converge quadratically.
  if (o.coarseStepFraction > 0 && o.coarseStepFraction != o.stepFraction) {
    out.coarseIterations = solve(o.coarseStepFraction, false, o.maxIterations, o.coarseStopBelow, 0);
    out.ceresSummary = "coarse (step " + std::to_string(o.coarseStepFraction) + "): " + summary.BriefReport() + "; ";
  }
  out.iterations =
      out.coarseIterations + solve(o.stepFraction, true, o.maxIterations, o.stopBelow, out.coarseIterations);
  out.ceresSummary += summary.BriefReport();

  out.x = x;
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
