#include "gaittune/cycle/cycle_score.hpp"

#include <algorithm>
#include <cmath>

namespace gaittune::cycle {

double cycleScore(bool periodic, double rho, double maxMagnitude) {
  if (periodic) return maxMagnitude;
  // > 1 for every rho > 0: a trot that has not converged to a period-1 cycle never passes max_multiplier <= 1,
  // and a smaller band still scores better (each tenfold of rho above about 0.01 scaled adds 0.25).
  if (!(rho >= 0)) return NAN;
  return 1 + 0.25 * std::log10(1 + rho / 0.01);
}

StrideIterates iterateStrides(const StrideMap& map, const Eigen::VectorXd& x0, int strides, double tolerance) {
  StrideIterates out;
  const Eigen::VectorXd s = map.scale();
  out.last = x0;
  double rho = 0;
  for (int k = 0; k < strides; ++k) {
    const StrideStep st = map.apply(out.last);
    if (!st.ok) {
      out.failure = "stride " + std::to_string(k + 1) + " failed (" + st.message + ")";
      break;
    }
    rho = std::max(rho, (st.x - out.last).cwiseQuotient(s).norm());
    out.last = st.x;
    ++out.strides;
  }
  out.rho = out.strides > 0 || strides <= 0 ? rho : NAN;
  out.periodic = out.failure.empty() && rho <= tolerance;
  return out;
}

CycleScore quickCycleScore(const StrideMap& map, const Eigen::VectorXd& x0, const CycleScoreOptions& o) {
  CycleScore out;
  out.iterates = iterateStrides(map, x0, o.strides, o.periodicTolerance);
  if (!out.iterates.failure.empty()) {
    out.message = "from the start: " + out.iterates.failure;
    return out;
  }
  const Eigen::VectorXd& x = out.iterates.last;
  const StrideStep next = map.apply(x);
  if (!next.ok) {
    out.message = "no stride from the last iterate (" + next.message + ")";
    return out;
  }
  out.residual = next.x - x;
  out.strideDuration = next.duration;
  Eigen::MatrixXd J;
  std::string why;
  if (!mapJacobianSteps(map, x, o.stepFraction * map.scale(), J, &why, &out.jacobianInfo)) {
    out.message = "the Jacobian at the last iterate failed (" + why + ")";
    return out;
  }
  out.floquet = floquetFromJacobian(map, std::move(J));
  if (!out.floquet.ok) {
    out.message = "the multipliers could not be computed (" + out.floquet.message + ")";
    return out;
  }
  out.score = cycleScore(out.iterates.periodic, out.iterates.rho, out.floquet.maxMagnitude);
  out.ok = std::isfinite(out.score);
  if (!out.ok) out.message = "non-finite score";
  return out;
}

}  // namespace gaittune::cycle
