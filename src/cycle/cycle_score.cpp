#include "gaittune/cycle/cycle_score.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gaittune::cycle {

double cycleScore(bool converging, double rho, double maxMagnitude) {
  if (converging) return maxMagnitude;
  // > 1 for every rho > 0: a trot whose iterates do not converge to a period-1 cycle never passes
  // max_multiplier <= 1, and a smaller band still scores better (each tenfold of rho above about 0.01 scaled adds
  // 0.25).
  if (!(rho >= 0)) return NAN;
  return 1 + 0.25 * std::log10(1 + rho / 0.01);
}

StrideIterates iterateStrides(const StrideMap& map, const Eigen::VectorXd& x0, const CycleScoreOptions& o) {
  StrideIterates out;
  const Eigen::VectorXd s = map.scale();
  std::vector<double> d;  // d_k, k = 1..strides done
  d.reserve(std::max(o.strides, 0));
  out.last = x0;
  // n strides more from out.last, each d_k recorded; stops at a failing stride (out.failure says which).
  auto advance = [&](int n) {
    for (int k = 0; k < n; ++k) {
      const StrideStep st = map.apply(out.last);
      if (!st.ok) {
        out.failure = "stride " + std::to_string(d.size() + 1) + " failed (" + st.message + ")";
        return;
      }
      d.push_back((st.x - out.last).cwiseQuotient(s).norm());
      out.last = st.x;
    }
  };
  advance(o.strides);
  out.strides = static_cast<int>(d.size());
  out.window = std::min(std::max(o.window, 1), out.strides);
  if (out.window > 0) {
    out.rhoFirst = *std::max_element(d.begin(), d.begin() + out.window);
    out.rho = *std::max_element(d.end() - out.window, d.end());
    const size_t mid = (d.size() - out.window) / 2;
    out.rhoMid = *std::max_element(d.begin() + mid, d.begin() + mid + out.window);
  } else if (o.strides <= 0) {
    out.rhoFirst = out.rhoMid = out.rho = 0;  // nothing asked: x_0 is taken as it is
  }
  // Contracting in each half (by sqrt(contraction) from the first to the middle window and from the middle to the
  // last): a chaotic band's window maxima vary widely, so a single first/last ratio is passed now and then by a lucky
  // pair of windows; asking both halves makes such a pass far rarer (docs/cycle.md).
  const double half = std::sqrt(o.contraction);
  out.converging = out.failure.empty() && (out.rho <= o.periodicTolerance ||
                                           (out.rhoMid <= half * out.rhoFirst && out.rho <= half * out.rhoMid));
  // Contracting but not yet within the tolerance: go on, (N - W)/2 strides at a time, until rho is within the
  // tolerance (converging), or a stretch contracts rho by less than `stall` or maxStrides are done above the
  // tolerance (not converging). Why: iterates that approach an invariant circle (a complex pair just outside the
  // unit circle, whose growth saturates into a band) contract while they are far from it and stall at the band's
  // size, and the local multipliers at x_30 then say nothing about x*. A stable cycle reaches the tolerance, however
  // slowly its last mode contracts once the first halves have.
  const int step = std::max(1, (o.strides - out.window) / 2);
  while (out.converging && out.rho > o.periodicTolerance) {
    if (out.strides + step > o.maxStrides) {
      out.converging = false;
      break;
    }
    advance(step);
    out.strides = static_cast<int>(d.size());
    const double previous = out.rho;
    out.rhoMid = previous;
    out.rho = *std::max_element(d.end() - out.window, d.end());
    if (!out.failure.empty() || (out.rho > o.periodicTolerance && out.rho > o.stall * previous)) out.converging = false;
  }
  return out;
}

CycleScore quickCycleScore(const StrideMap& map, const Eigen::VectorXd& x0, const CycleScoreOptions& o) {
  CycleScore out;
  out.iterates = iterateStrides(map, x0, o);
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
  if (!out.iterates.converging && !o.multipliersWhenNotConverging) {
    out.score = cycleScore(false, out.iterates.rho, NAN);
    out.ok = std::isfinite(out.score);
    if (!out.ok) out.message = "non-finite score";
    return out;
  }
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
  out.score = cycleScore(out.iterates.converging, out.iterates.rho, out.floquet.maxMagnitude);
  out.ok = std::isfinite(out.score);
  if (!out.ok) out.message = "non-finite score";
  return out;
}

}  // namespace gaittune::cycle
