#include "gaittune/cycle/cycle_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune::cycle {

namespace {
using Clock = std::chrono::steady_clock;

// Euclidean norm of the scaled difference (a few noisy coordinates dominate the max norm less).
double scaledDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& s) {
  return (a - b).cwiseQuotient(s).norm();
}

// exp of the least-squares slope of log d_k over k = 0..n-1 (NaN with fewer than 3 points or a non-positive d).
double geometricRate(const std::vector<double>& d, size_t n) {
  double sk = 0, sl = 0, skk = 0, skl = 0;
  n = std::min(n, d.size());
  if (n < 3) return NAN;
  for (size_t k = 0; k < n; ++k) {
    if (!(d[k] > 0)) return NAN;
    const double l = std::log(d[k]);
    sk += k, sl += l, skk += double(k) * k, skl += k * l;
  }
  return std::exp((n * skl - sk * sl) / (n * skk - sk * sk));
}

// The dominant multiplier in words: what kind of mode it is.
std::string modeKind(const Multiplier& m, bool stable) {
  if (std::abs(m.value.imag()) > 1e-9 * std::max(1.0, m.magnitude))
    return stable ? "complex pair, oscillatory" : "complex pair, oscillatory growth";
  if (m.value.real() < 0) return stable ? "real, alternating" : "real, period doubling";
  return stable ? "real, monotone" : "real, monotone divergence";
}

// printf of one number; a NaN (a quantity that was not measured) reads "not measured", never "nan".
std::string fmt(const char* f, double v) {
  std::string format = f;
  if (std::isnan(v)) {
    const auto p = format.find('%');
    const auto e = format.find_first_of("aAeEfFgGdi", p);
    if (p != std::string::npos && e != std::string::npos) return format.replace(p, e - p + 1, "not measured");
  }
  char b[128];
  std::snprintf(b, sizeof b, format.c_str(), v);
  return b;
}
}  // namespace

double multiplierPlotHalfWidth(const FloquetResult& f) {
  double m = 0;
  for (const auto& x : f.multipliers)
    if (std::isfinite(x.magnitude)) m = std::max(m, x.magnitude);
  return std::max(1.2, 1.1 * m);
}

std::string plainVerdict(const CycleAnalysis& a) {
  const std::string tryNext =
      "try a lower speed, or tune for a cycle (objective.limit_cycle or constraints.max_multiplier: 1 in the problem; "
      "gaittune tune --resume --budget N for a longer search)";
  if (!a.cycle) {
    std::string why = a.verdict;
    for (const char* p : {"no stable cycle (quick): ", "no stable cycle: "})
      if (why.rfind(p, 0) == 0) why = why.substr(std::string(p).size());
    return "not a stable cycle: " + (why.empty() ? std::string("no cycle could be measured") : why) + "; " + tryNext;
  }
  const double lmax = a.floquet.maxMagnitude;
  if (a.stable) {
    // The measured decay of small perturbations if there is one, else the multiplier that predicts it.
    const double rate = std::isfinite(a.decayRateMeasured) && a.decayRateMeasured > 0 ? a.decayRateMeasured : lmax;
    std::string s =
        "stable: a push that changes the stride dies out by a factor " + io::significant(rate, 3) + " per stride";
    if (rate > 0 && rate < 1)
      s += " (half of it is gone after " + std::to_string(static_cast<int>(std::ceil(std::log(0.5) / std::log(rate)))) +
           (std::log(0.5) / std::log(rate) > 1 ? " strides)" : " stride)");
    return s;
  }
  // A stride that failed (the trot fell from x* or from the settled point) is said as it is.
  const std::string failure = !a.reproduceFailure.empty() ? a.reproduceFailure : a.settledFailure;
  std::string s = failure.empty() ? "not a stable cycle: the trot does not fall, but its strides never repeat"
                                  : "not a stable cycle: a stride fails (" + failure + ")";
  if (std::isfinite(lmax) && lmax >= 1)
    s += " (a small change of a stride grows by a factor " + io::significant(lmax, 3) + " per stride)";
  return s + "; " + tryNext;
}

CycleAnalysis analyseTrotCycle(const Model& model, const RobotConfig& config, const ControllerParams& params,
                               StanceMode mode, double speed, const CycleAnalysisOptions& o) {
  CycleAnalysis a;
  a.speed = speed;
  a.stepFraction = o.stepFraction;
  a.perturbation = o.perturbation;
  a.linearLimit = o.linearLimit;
  auto say = [&](const std::string& m) {
    if (o.progress) o.progress(m);
  };
  std::unique_ptr<TrotStrideMap> map;
  try {
    map = std::make_unique<TrotStrideMap>(model, config, params, mode, speed, o.trot);
  } catch (const NoCycle& e) {
    a.verdict = std::string("no stable cycle: ") + e.what();
    a.headline = plainVerdict(a);
    return a;
  }
  a.names = map->names();
  a.scale = map->scale();
  a.start = map->reference();
  a.settledSpeed = map->settledSpeed();
  say("settled " + fmt("%.1f", o.trot.settleTime) + " s, mean v_x " + fmt("%.3f", a.settledSpeed) + " m/s; " +
      std::to_string(map->dimension()) + " coordinates");

  // Quick: the iterates from the settled point, the local multipliers at the last one, the cycle score.
  a.quick = o.quick;
  a.periodicTolerance = o.periodicTolerance;
  a.contraction = o.contraction;
  CycleScoreOptions so;
  so.strides = o.convergenceStrides;
  so.window = o.convergenceWindow;
  so.periodicTolerance = o.periodicTolerance;
  so.contraction = o.contraction;
  so.stepFraction = o.stepFraction;
  so.multipliersWhenNotConverging = o.quickMultipliersWhenNotConverging;
  auto keepIterates = [&](const StrideIterates& it) {
    a.settledStrides = it.strides;
    a.convergenceWindow = it.window;
    a.settledRhoFirst = it.rhoFirst;
    a.settledRhoMid = it.rhoMid;
    a.settledRho = it.rho;
    a.converging = it.converging;
    a.settledFailure = it.failure;
  };
  // "rho 0.2 over the last 6 of 30 strides (3.4 over the first 6): converging"
  auto iteratesText = [&]() {
    return "rho " + fmt("%.3g", a.settledRho) + " over the last " + std::to_string(a.convergenceWindow) + " of " +
           std::to_string(a.settledStrides) + " strides from the settled point (" + fmt("%.3g", a.settledRhoFirst) +
           " over the first " + std::to_string(a.convergenceWindow) + ", " + fmt("%.3g", a.settledRhoMid) +
           " over the middle; scaled): " + (a.converging ? "converging" : "not converging") +
           " (rho <= " + fmt("%.3g", o.periodicTolerance) + ", or each half contracting by sqrt(" +
           fmt("%.3g", o.contraction) + "))";
  };
  FixedPointResult& fp = a.fixedPoint;
  if (o.quick) {
    const auto tf = Clock::now();
    CycleScore cs = quickCycleScore(*map, a.start, so);
    keepIterates(cs.iterates);
    a.jacobianSteps = o.stepFraction * a.scale;
    fp.x = cs.iterates.last;
    fp.mapEvaluations = cs.iterates.strides + 1;
    fp.ok = cs.residual.size() == a.scale.size();
    if (fp.ok) {
      fp.message = "the settled TOF point after " + std::to_string(a.settledStrides) + " strides (quick: not solved)";
      fp.residual = cs.residual;
      fp.residualScaledMax = fp.residualScaledMaxInitial = cs.residual.cwiseQuotient(a.scale).cwiseAbs().maxCoeff();
      fp.strideDuration = cs.strideDuration;
      a.residualScaled = cs.residual.cwiseQuotient(a.scale).norm();
    }
    if (!cs.ok) {
      a.verdict = "no stable cycle (quick): " + cs.message;
      a.floquet.message = cs.message;
      a.headline = plainVerdict(a);
      return a;
    }
    a.cycle = true;
    a.floquet = std::move(cs.floquet);
    a.jacobianInfo = cs.jacobianInfo;
    a.floquetSeconds = std::chrono::duration<double>(Clock::now() - tf).count();
    a.cycleScore = cs.score;
    if (!a.floquet.ok) {  // not converging, multipliers not asked for
      a.verdict = "no stable cycle (quick): " + iteratesText() + "; multipliers not computed; cycle score " +
                  fmt("%.4f", a.cycleScore);
      say("quick: " + iteratesText() + ", cycle score " + fmt("%.4f", a.cycleScore));
      a.headline = plainVerdict(a);
      return a;
    }
    const double lmax = a.floquet.maxMagnitude;
    a.stable = a.converging && lmax < 1;
    say("quick: " + iteratesText() + "; max |lambda| " + fmt("%.4f", lmax) + " at the last iterate, cycle score " +
        fmt("%.4f", a.cycleScore));
    a.verdict = std::string(a.stable ? "stable" : "no stable cycle") + " (quick): " + iteratesText() +
                "; max |lambda| " + fmt("%.3f", lmax) + " at the last iterate" +
                (a.converging ? " (the cycle's margin)" : " (not the cycle's margin: the point lies in a band)") +
                "; cycle score " + fmt("%.4f", a.cycleScore);
    return a;
  }
  {
    FixedPointOptions fo = o.fixedPoint;
    fo.stepFraction = o.stepFraction;
    if (!fo.progress && o.progress)
      fo.progress = [&](int it, double cost, double sec) {
        say("fixed point: iteration " + std::to_string(it) + ", cost " + fmt("%.3e", cost) + ", " + fmt("%.1f", sec) +
            " s");
      };
    // The iterates from the settled point (a few dozen strides, against Ceres' hundreds): do they converge?
    const StrideIterates it = iterateStrides(*map, a.start, so);
    keepIterates(it);
    say(iteratesText());
    // Converging iterates end near x*: Ceres starts there. From the settled point itself (a few scaled units away,
    // the free-running settling trot is not synchronised with TOF) it can stall at, or find, another fixed point,
    // an unstable one near the stable cycle the iterates converge to; from their last iterate it finds that cycle,
    // and in fewer iterations.
    fp = findFixedPoint(*map, it.converging ? it.last : a.start, fo);
  }
  if (!fp.ok) {
    a.verdict = "no stable cycle: the stride map has no usable fixed point (" + fp.message + ")";
    return a;
  }
  a.cycle = true;
  if (fp.residual.size() == a.scale.size()) a.residualScaled = fp.residual.cwiseQuotient(a.scale).norm();

  // The Floquet Jacobian: central differences at h = stepFraction * s (the map is smooth at that scale;
  // docs/cycle.md), or the regression one.
  const auto tf = Clock::now();
  a.jacobianSteps = o.stepFraction * a.scale;
  auto jacobian = [&](double fraction, Eigen::MatrixXd& J, std::string* why, JacobianInfo* info) {
    if (o.jacobianPairs > 0) return mapJacobianRegression(*map, fp.x, fraction, o.jacobianPairs, 1, J, why);
    return mapJacobianSteps(*map, fp.x, fraction * a.scale, J, why, info);
  };
  {
    Eigen::MatrixXd J;
    std::string why;
    if (jacobian(o.stepFraction, J, &why, &a.jacobianInfo))
      a.floquet = floquetFromJacobian(*map, std::move(J));
    else
      a.floquet.message = why;
  }
  a.floquetSeconds = std::chrono::duration<double>(Clock::now() - tf).count();
  if (!a.floquet.ok) {
    a.cycle = false;
    a.verdict = "no stable cycle: the multipliers could not be computed (" + a.floquet.message + ")";
    return a;
  }
  const double lmax = a.floquet.maxMagnitude;
  a.stable = lmax < 1;
  say("multipliers: max |lambda| = " + fmt("%.4f", lmax));
  const Eigen::MatrixXd Js = a.scale.cwiseInverse().asDiagonal() * a.floquet.J * a.scale.asDiagonal();

  // The step check: a Jacobian that changes between h and h / 10 is not the local derivative (a jump or a
  // nonlinearity within the step), so its multipliers would not be the local ones.
  if (o.stepCheck) {
    Eigen::MatrixXd J10;
    std::string why;
    if (jacobian(o.stepFraction / 10, J10, &why, &a.jacobianInfoStepOver10)) {
      const Eigen::MatrixXd Js10 = a.scale.cwiseInverse().asDiagonal() * J10 * a.scale.asDiagonal();
      a.stepChecked = true;
      a.stepRelativeDifference = (Js - Js10).norm() / Js.norm();
      a.smooth = a.stepRelativeDifference <= o.smoothTolerance;
      const FloquetResult f10 = floquetFromJacobian(*map, std::move(J10));
      a.maxMagnitudeStepOver10 = f10.ok ? f10.maxMagnitude : NAN;
      say("step check: max |lambda| " + fmt("%.4f", a.maxMagnitudeStepOver10) + " at step / 10, relative change " +
          fmt("%.2e", a.stepRelativeDifference));
    } else {
      say("step check failed: " + why);
    }
  }

  // The unperturbed iterates y_k = P^k(x*): the reproduction (d_k, k <= reproduceStrides) and the reference the
  // perturbed starts are measured against.
  std::vector<Eigen::VectorXd> ref{fp.x};
  for (int k = 0; k < std::max(o.reproduceStrides, o.decayStrides); ++k) {
    const StrideStep st = map->apply(ref.back());
    if (!st.ok) {
      if (k < o.reproduceStrides)
        a.reproduceFailure = "stride " + std::to_string(k + 1) + " from x* failed (" + st.message + ")";
      break;
    }
    ref.push_back(st.x);
    if (k >= o.reproduceStrides) continue;
    a.reproduce.push_back(scaledDistance(st.x, fp.x, a.scale));
    const Eigen::VectorXd dev = (st.x - fp.x).cwiseAbs();
    a.spread = a.spread.size() ? Eigen::VectorXd(a.spread.cwiseMax(dev)) : dev;
  }
  for (double d : a.reproduce) a.band += d / a.reproduce.size(), a.reproduceMax = std::max(a.reproduceMax, d);
  if (a.stable) {
    // What the residual explains under the linear map: its drift x_k - x* = sum_{i<k} J^i r (summed exactly, not
    // through |lambda|^i: with a non-normal J, |J^i r| exceeds |lambda|^i |r| for a while), plus an error as large
    // as the residual in every stride (the map is not known better than Ceres could solve it: its last residual,
    // near the simulator's own precision), propagated by J: |r| sum_{i<k} ||S^-1 J^i S||. Twice the larger sum
    // over the strides is the bound the strides from x* must stay within.
    const Eigen::MatrixXd Js = a.scale.cwiseInverse().asDiagonal() * a.floquet.J * a.scale.asDiagonal();
    const Eigen::VectorXd rs = fp.residual.cwiseQuotient(a.scale);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(rs.size()), term = rs;
    Eigen::MatrixXd power = Eigen::MatrixXd::Identity(Js.rows(), Js.cols());
    double drift = 0, noise = 0, noiseSum = 0;
    for (size_t k = 0; k < a.reproduce.size(); ++k) {
      sum += term;
      term = Js * term;
      noiseSum += power.operatorNorm();
      power = Js * power;
      drift = std::max(drift, sum.norm());
      noise = std::max(noise, rs.norm() * noiseSum);
    }
    a.reproduceBound = 2 * (drift + noise) + 1e-12;
    a.reproduces = a.reproduceFailure.empty() && a.reproduceMax <= a.reproduceBound;
  }

  // A small perturbation along the dominant multiplier's eigenvector (its real part), in the linear regime:
  // e_k = |S^-1 (x_k - y_k)| against the unperturbed iterates (so the part of x_k - x* that the fixed point's
  // residual drives, which grows or settles at the same rates, cancels), until x_k or y_k is farther than
  // linearLimit from x*. Four starts (+-amp, +-2 amp); the mean of e_k / e_0 over the strides all of them completed
  // is fitted, and the same strides of |J^k v| / |v| give the prediction.
  {
    Eigen::EigenSolver<Eigen::MatrixXd> es(Js);
    int best = 0;
    for (int i = 1; i < Js.rows(); ++i)
      if (std::abs(es.eigenvalues()[i]) > std::abs(es.eigenvalues()[best])) best = i;
    Eigen::VectorXd v = es.eigenvectors().col(best).real();
    if (v.cwiseAbs().maxCoeff() < 1e-12) v = es.eigenvectors().col(best).imag();
    v /= v.cwiseAbs().maxCoeff();
    Eigen::VectorXd y = v;
    a.decayLinear.push_back(1.0);
    for (int k = 0; k < o.decayStrides; ++k) {
      y = Js * y;
      a.decayLinear.push_back(y.norm() / v.norm());
    }
    std::vector<std::vector<double>> series;
    for (double amp : {o.perturbation, -o.perturbation, 2 * o.perturbation, -2 * o.perturbation}) {
      const double e0 = std::abs(amp) * v.norm();
      Eigen::VectorXd x = fp.x + a.scale.cwiseProduct(amp * v);
      std::vector<double> e{1.0};
      for (int k = 0; k < o.decayStrides && k + 1 < static_cast<int>(ref.size()); ++k) {
        const StrideStep st = map->apply(x);
        if (!st.ok) {
          say("perturbed start (" + fmt("%+.1e", amp) + "): stride " + std::to_string(k + 1) + " failed (" +
              st.message + ")");
          break;
        }
        x = st.x;
        if (scaledDistance(x, fp.x, a.scale) > o.linearLimit ||
            scaledDistance(ref[k + 1], fp.x, a.scale) > o.linearLimit)
          break;  // out of the linear regime
        e.push_back(scaledDistance(x, ref[k + 1], a.scale) / e0);
      }
      if (e.size() >= 4) series.push_back(std::move(e));
    }
    if (!series.empty()) {
      size_t n = series.front().size();
      for (const auto& e : series) n = std::min(n, e.size());
      a.decay.assign(n, 0.0);
      for (const auto& e : series)
        for (size_t k = 0; k < n; ++k) a.decay[k] += e[k] / series.size();
      a.decayStarts = static_cast<int>(series.size());
      a.decayRateMeasured = geometricRate(a.decay, n);
      a.decayRatePredicted = geometricRate(a.decayLinear, n);
    }
    const double rate = std::isfinite(a.decayRateMeasured) ? a.decayRateMeasured : lmax;
    say(std::string(rate < 1 ? "decay" : "growth") + " per stride (linear regime, " +
        std::to_string(a.decay.empty() ? 0 : a.decay.size() - 1) + " strides, " + std::to_string(a.decayStarts) +
        " starts): " +
        (std::isfinite(a.decayRateMeasured) ? "measured " + fmt("%.4f", a.decayRateMeasured) : "not measured") +
        (std::isfinite(a.decayRatePredicted) ? ", predicted " + fmt("%.4f", a.decayRatePredicted) : ""));
  }
  // The orbit: a continuous run of four full gait cycles (eight steps) from x*.
  if (o.orbit) {
    const double T = 2 * fp.strideDuration;
    std::vector<StrideSample> rec;
    const bool stayed = map->run(fp.x, 4 * T, rec);
    OrbitSamples os;
    os.names = {"z_m", "vx_m_s", "vz_m_s", "roll_rad", "pitch_rad"};
    os.channels.assign(os.names.size(), {});
    for (const auto& s : rec) {
      const Mat3 R = s.state.baseOrientation().normalized().toRotationMatrix();
      const Vec3 vW = R * s.state.nu.segment<3>(3);
      os.t.push_back(s.t);
      os.channels[0].push_back(s.state.q[2]);
      os.channels[1].push_back(vW.x());
      os.channels[2].push_back(vW.z());
      const Vec3 rpy = sim::rollPitchYaw(s.state.baseOrientation());
      os.channels[3].push_back(rpy[0]);
      os.channels[4].push_back(rpy[1]);
    }
    OrbitFitOptions oo;
    oo.periodGuess = T;
    a.orbit = stayed ? fitOrbit(os, oo) : OrbitFit{};
    if (!stayed) a.orbit.message = "the continuous run from x* fell";
    if (a.orbit.ok) {
      const double P = a.orbit.period;
      double vx = 0;
      long nIn = 0, nAll = 0;
      for (const auto& s : rec) {
        if (s.t >= std::floor(rec.back().t / P) * P) break;  // whole periods only
        vx += os.channels[1][&s - rec.data()];
        for (bool c : s.contact) nIn += c, ++nAll;
      }
      const long nS = nAll / 4;
      a.strideLength = nS ? vx / nS * P : NAN;
      a.dutyFactor = nAll ? double(nIn) / nAll : NAN;
    }
    a.orbitSamples = std::move(rec);
    say("orbit fit: " + (a.orbit.ok
                             ? "period " + fmt("%.4f", a.orbit.period) + " s, order " + std::to_string(a.orbit.order)
                             : a.orbit.message));
  }
  const Multiplier& m0 = a.floquet.multipliers.front();
  std::string dominant = fmt("max |lambda| %.3f", lmax) + ", " + modeKind(m0, a.stable) + "; dominant:";
  for (size_t i = 0; i < m0.dominant.size(); ++i) dominant += (i ? ", " : " ") + m0.dominant[i].first;
  const std::string strides = std::to_string(a.reproduce.size()) + " strides";
  if (a.stable) {
    a.verdict =
        "stable limit cycle (" + dominant + "), fixed-point residual " + fmt("%.1e", a.residualScaled) + " (scaled); " +
        (a.reproduces                 ? "reproduces within the linear bound over " + strides
         : a.reproduceFailure.empty() ? "does not reproduce: the strides from x* reach " + fmt("%.2e", a.reproduceMax) +
                                            " (scaled) against the linear bound " + fmt("%.2e", a.reproduceBound)
                                      : "does not reproduce: " + a.reproduceFailure);
  } else {
    a.verdict = "no stable cycle: the fixed point is unstable (" + dominant + "); " +
                (a.reproduceFailure.empty()
                     ? "the trot stays within a band of " + fmt("%.2e", a.reproduceMax) + " (scaled) of x* over " +
                           strides + " from it (residual " + fmt("%.1e", a.residualScaled) +
                           ", amplified by the unstable mode): bounded there but not periodic"
                     : "the strides from x* do not continue: " + a.reproduceFailure);
  }
  if (fp.residualScaledMax > o.fixedPoint.tolerance)
    a.verdict += "; Ceres stalled at scaled residual " + fmt("%.1e", fp.residualScaledMax) + " (tolerance " +
                 fmt("%.0e", o.fixedPoint.tolerance) + "): x* is approximate";
  if (a.decay.empty())
    a.verdict += "; no linear-regime strides (the iterates leave " + fmt("%.0e", o.linearLimit) + " of x* at once)";
  if (a.stepChecked && !a.smooth)
    a.verdict += "; warning: the stride map is not smooth at the finite-difference step " +
                 fmt("%.1e", o.stepFraction) +
                 " (||J_h - J_h/10|| / ||J_h|| = " + fmt("%.2f", a.stepRelativeDifference) +
                 "): the multipliers are not the local ones";
  a.headline = plainVerdict(a);
  return a;
}

nlohmann::ordered_json CycleAnalysis::toJson() const {
  using J = nlohmann::ordered_json;
  // A per-coordinate vector as {name: value} (empty object if it is not one value per coordinate).
  auto named = [&](const Eigen::VectorXd& v) {
    J o = J::object();
    if (v.size() == static_cast<int>(names.size()))
      for (size_t i = 0; i < names.size(); ++i) o[names[i]] = v[i];
    return o;
  };
  J j;
  j["cycle"] = cycle;
  j["stable"] = stable;
  j["headline"] = headline;
  j["verdict"] = verdict;
  j["speed_m_s"] = speed;
  j["settled_speed_m_s"] = settledSpeed;
  j["max_multiplier_magnitude"] = cycle ? J(floquet.maxMagnitude) : J(nullptr);
  auto finite = [](double v) { return std::isfinite(v) ? J(v) : J(nullptr); };
  j["quick"] = quick;
  if (quick) j["cycle_score"] = finite(cycleScore);  // the tuning's cycle score (null: none -> the objective's cap)
  if (!names.empty()) {
    // The strides from the settled point (quick: the multipliers are at the last of them). rho_first / rho: the
    // largest scaled stride-to-stride distance over the first / the last `window` strides; converging iff
    // rho <= periodic_tolerance_scaled or both halves contract by sqrt(contraction) (cycle_score.hpp).
    J si = {{"strides", settledStrides},
            {"window", convergenceWindow},
            {"rho_first", finite(settledRhoFirst)},
            {"rho_mid", finite(settledRhoMid)},
            {"rho", finite(settledRho)},
            {"periodic_tolerance_scaled", periodicTolerance},
            {"contraction", contraction},
            {"converging", converging}};
    if (!settledFailure.empty()) si["failure"] = settledFailure;
    j["settled_iterates"] = si;
  }
  if (!names.empty()) {
    J f;
    f["ok"] = fixedPoint.ok;
    f["message"] = fixedPoint.message;
    f["residual_scaled_max"] = fixedPoint.residualScaledMax;
    f["residual_scaled_max_initial"] = fixedPoint.residualScaledMaxInitial;
    f["iterations"] = fixedPoint.iterations;
    f["map_evaluations"] = fixedPoint.mapEvaluations;
    f["seconds"] = fixedPoint.seconds;
    f["step_duration_s"] = fixedPoint.strideDuration;
    f["ceres"] = fixedPoint.ceresSummary;
    f["x"] = named(fixedPoint.x);
    f["residual"] = named(fixedPoint.residual);
    f["scale"] = named(scale);
    j["fixed_point"] = f;
  }
  J m = J::array();
  for (const auto& mu : floquet.multipliers) {
    J d = J::array();
    for (const auto& [n, w] : mu.dominant) d.push_back({n, w});
    m.push_back({{"re", mu.value.real()}, {"im", mu.value.imag()}, {"magnitude", mu.magnitude}, {"dominant", d}});
  }
  j["multipliers"] = m;
  j["floquet_seconds"] = floquetSeconds;
  if (jacobianSteps.size()) j["jacobian_steps"] = named(jacobianSteps);
  if (stepChecked)
    j["jacobian_step_check"] = {{"step_fraction", stepFraction},
                                {"max_multiplier_magnitude_at_step", floquet.maxMagnitude},
                                {"max_multiplier_magnitude_at_step_over_10", finite(maxMagnitudeStepOver10)},
                                {"relative_difference", stepRelativeDifference},
                                {"smooth", smooth},
                                {"columns_retried_at_step", jacobianInfo.shrunk},
                                {"columns_one_sided_at_step", jacobianInfo.oneSided},
                                {"columns_retried_at_step_over_10", jacobianInfoStepOver10.shrunk},
                                {"columns_one_sided_at_step_over_10", jacobianInfoStepOver10.oneSided}};
  j["fixed_point_residual_scaled"] = finite(residualScaled);  // r, Euclidean (fixed_point.residual_scaled_max: max)
  j["reproduce_scaled_distance"] = reproduce;                 // d_k, k = 1..
  j["reproduce_band_scaled"] = band;                          // mean d_k: the band of the iterates
  j["reproduce_max_scaled"] = reproduceMax;                   // max d_k
  j["reproduce_bound_scaled"] =
      finite(reproduceBound);  // 2 (drift + noise) of the residual (cycle_analysis.cpp); null if unstable
  j["reproduces"] = reproduces;
  if (!reproduceFailure.empty()) j["reproduce_failure"] = reproduceFailure;
  // largest |x_k - x*| per coordinate over the reproduction strides (physical units)
  if (spread.size()) j["reproduce_spread"] = named(spread);
  const double rate = std::isfinite(decayRateMeasured) ? decayRateMeasured : floquet.maxMagnitude;
  j["decay"] = {{"kind", rate < 1 ? "decay" : "growth"},
                {"measured_rate", finite(decayRateMeasured)},
                {"linear_prediction_rate", finite(decayRatePredicted)},
                {"max_multiplier_magnitude", cycle ? J(floquet.maxMagnitude) : J(nullptr)},
                {"perturbation_scaled", perturbation},
                {"linear_limit_scaled", linearLimit},
                {"strides", decay.empty() ? 0 : static_cast<int>(decay.size()) - 1},
                {"starts", decayStarts},
                {"measured", decay},
                {"linear", decayLinear}};
  J ob;
  ob["ok"] = orbit.ok;
  ob["message"] = orbit.message;
  ob["period_s"] = orbit.period;
  ob["order"] = orbit.order;
  ob["iterations"] = orbit.iterations;
  ob["seconds"] = orbit.seconds;
  ob["stride_length_m"] = finite(strideLength);
  ob["duty_factor"] = finite(dutyFactor);
  ob["rms_by_order"] = orbit.rmsByOrder;
  J ch = J::array();
  for (const auto& c : orbit.channels)
    ch.push_back({{"name", c.name},
                  {"mean", c.mean},
                  {"a", c.a},
                  {"b", c.b},
                  {"rms_residual", c.rmsResidual},
                  {"rms_signal", c.rmsSignal}});
  ob["channels"] = ch;
  j["orbit"] = ob;
  return j;
}

void writeCycleOutputs(const CycleAnalysis& a, const std::string& dir, bool plots) {
  io::ensureDirectory(dir);
  io::writeFileAtomic(dir + "/cycle.json", a.toJson().dump(2) + "\n");
  if (!a.cycle) return;
  {
    io::CsvWriter w(dir + "/multipliers.csv", {"re", "im", "magnitude"});
    for (const auto& m : a.floquet.multipliers) w.row({m.value.real(), m.value.imag(), m.magnitude});
    w.close();
    io::CsvWriter c(dir + "/unit_circle.csv", {"re", "im"});
    for (int i = 0; i <= 360; ++i) c.row({std::cos(i * M_PI / 180), std::sin(i * M_PI / 180)});
    c.close();
  }
  {
    // J = dP/dx in scaled coordinates (S^-1 J S): rows = outputs, columns = inputs, in names order.
    std::ofstream j(dir + "/jacobian_scaled.csv");
    j << "output";
    for (const auto& n : a.names) j << "," << n;
    j << "\n";
    const Eigen::MatrixXd Js = a.scale.cwiseInverse().asDiagonal() * a.floquet.J * a.scale.asDiagonal();
    for (int r = 0; r < Js.rows(); ++r) {
      j << a.names[r];
      for (int c = 0; c < Js.cols(); ++c) j << "," << io::shortest(Js(r, c));
      j << "\n";
    }
  }
  if (!a.decay.empty()) {
    io::CsvWriter w(dir + "/decay.csv", {"stride", "measured", "linear", "max_multiplier_power"});
    for (size_t k = 0; k < a.decayLinear.size(); ++k)
      w.row({double(k), k < a.decay.size() ? a.decay[k] : NAN, a.decayLinear[k],
             std::pow(a.floquet.maxMagnitude, double(k))});
    w.close();
  }
  const bool orbit = a.orbit.channels.size() == 5 && !a.orbitSamples.empty();
  if (orbit) {
    io::CsvWriter w(dir + "/orbit.csv", {"t_s", "z_m", "z_fit_m", "vx_m_s", "vx_fit_m_s", "vz_m_s", "vz_fit_m_s",
                                         "roll_deg", "roll_fit_deg", "pitch_deg", "pitch_fit_deg"});
    for (const auto& s : a.orbitSamples) {
      const Mat3 R = s.state.baseOrientation().normalized().toRotationMatrix();
      const Vec3 vW = R * s.state.nu.segment<3>(3);
      const Vec3 rpy = sim::rollPitchYaw(s.state.baseOrientation());
      const double d = 180 / M_PI;
      w.row({s.t, s.state.q[2], a.orbit.value(0, s.t), vW.x(), a.orbit.value(1, s.t), vW.z(), a.orbit.value(2, s.t),
             rpy[0] * d, a.orbit.value(3, s.t) * d, rpy[1] * d, a.orbit.value(4, s.t) * d});
    }
    w.close();
  }
  if (!plots) return;
  io::PlotPanel u;
  u.title = "Floquet multipliers (max |lambda| " + fmt("%.3f", a.floquet.maxMagnitude) + ")";
  u.xlabel = "Re";
  u.ylabel = "Im";
  // Scaled to the data: an unstable pair at |lambda| 1.78 must be on the picture, not off it.
  const double h = multiplierPlotHalfWidth(a.floquet);
  u.xrange = u.yrange = "[" + io::shortest(-h) + ":" + io::shortest(h) + "]";
  u.raw = "set size square";
  u.series = {{dir + "/unit_circle.csv", "re", "im", "unit circle", "lines", "lc rgb '#888888'"},
              {dir + "/multipliers.csv", "re", "im", "multipliers", "points", "pt 7 ps 1.2 lc rgb '#cc0000'"}};
  io::renderPlot(dir + "/multipliers.png", {u}, 700, 700);
  if (!a.decay.empty()) {
    io::PlotPanel p;
    p.title = std::string(a.decayRateMeasured < 1 ? "Decay" : "Growth") +
              " of a small perturbation in the linear regime (" +
              (std::isfinite(a.decayRateMeasured) ? "measured rate " + fmt("%.3f", a.decayRateMeasured) + ", " : "") +
              (std::isfinite(a.decayRatePredicted) ? "predicted " + fmt("%.3f", a.decayRatePredicted) + ", " : "") +
              "max |lambda| " + fmt("%.3f", a.floquet.maxMagnitude) + ")";
    p.xlabel = "stride (step)";
    p.ylabel = "distance from P^k(x*) / initial (mean of " + std::to_string(a.decayStarts) + " starts)";
    p.logy = true;
    p.series = {{dir + "/decay.csv", "stride", "measured", "simulated", "linespoints", ""},
                {dir + "/decay.csv", "stride", "linear", "linear map J^k", "linespoints", "dt 2"},
                {dir + "/decay.csv", "stride", "max_multiplier_power", "max|lambda|^k", "lines", "dt 3"}};
    io::renderPlot(dir + "/decay.png", {p}, 900, 500);
  }
  if (orbit) {
    std::vector<io::PlotPanel> ps;
    const char* cols[][3] = {{"z_m", "z_fit_m", "base height (m)"},
                             {"vx_m_s", "vx_fit_m_s", "forward velocity (m/s)"},
                             {"vz_m_s", "vz_fit_m_s", "vertical velocity (m/s)"},
                             {"roll_deg", "roll_fit_deg", "roll (deg)"},
                             {"pitch_deg", "pitch_fit_deg", "pitch (deg)"}};
    for (auto& c : cols) {
      io::PlotPanel p;
      p.ylabel = c[2];
      p.xlabel = "time from x* (s)";
      p.series = {{dir + "/orbit.csv", "t_s", c[0], "simulated", "lines", ""},
                  {dir + "/orbit.csv", "t_s", c[1], "Fourier fit", "lines", "dt 2 lw 2"}};
      ps.push_back(p);
    }
    ps.front().title = "Steady orbit: period " + fmt("%.4f", a.orbit.period) + " s, order " +
                       std::to_string(a.orbit.order) +
                       (std::isfinite(a.strideLength) ? ", stride " + fmt("%.3f", a.strideLength) + " m" : "") +
                       (std::isfinite(a.dutyFactor) ? ", duty " + fmt("%.3f", a.dutyFactor) : "");
    io::renderPlot(dir + "/orbit.png", ps, 900, 1200);
  }
}

}  // namespace gaittune::cycle
