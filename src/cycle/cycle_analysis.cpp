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

namespace {

// The base's height, forward and vertical speed, roll and pitch along a recorded run: what the orbit is fitted to.
OrbitSamples orbitChannels(const std::vector<StrideSample>& rec) {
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
  return os;
}

// The analysis of one trot's stride map in its steps, each a method that fills its part of the CycleAnalysis and
// says what it found through options.progress; a step that finds no cycle ends the analysis with its verdict.
class CycleAnalyser {
 public:
  CycleAnalyser(const CycleAnalysisOptions& o, double speed) : o_(o) {
    a_.speed = speed;
    a_.lateralSpeed = o.trot.lateralSpeed;
    a_.yawRate = o.trot.yawRate;
    a_.stepFraction = o.stepFraction;
    a_.perturbation = o.perturbation;
    a_.linearLimit = o.linearLimit;
  }

  CycleAnalysis run(const Model& model, const RobotConfig& config, const ControllerParams& params, StanceMode mode) {
    if (!makeMap(model, config, params, mode)) return std::move(a_);
    if (o_.quick) {
      quick();
      return std::move(a_);
    }
    if (!solveFixedPoint() || !computeMultipliers()) return std::move(a_);
    if (o_.stepCheck) checkStep();
    reproduce();
    if (a_.stable) boundReproduction();
    measureDecay();
    if (o_.orbit) fitSteadyOrbit();
    writeVerdict();
    a_.headline = plainVerdict(a_);
    return std::move(a_);
  }

 private:
  void say(const std::string& m) const {
    if (o_.progress) o_.progress(m);
  }

  Eigen::MatrixXd scaled(const Eigen::MatrixXd& J) const {
    return a_.scale.cwiseInverse().asDiagonal() * J * a_.scale.asDiagonal();
  }

  bool makeMap(const Model& model, const RobotConfig& config, const ControllerParams& params, StanceMode mode) {
    try {
      map_ = std::make_unique<TrotStrideMap>(model, config, params, mode, a_.speed, o_.trot);
    } catch (const NoCycle& e) {
      a_.verdict = std::string("no stable cycle: ") + e.what();
      a_.headline = plainVerdict(a_);
      return false;
    }
    a_.names = map_->names();
    a_.scale = map_->scale();
    a_.start = map_->reference();
    a_.settledSpeed = map_->settledSpeed();
    a_.stanceSection = map_->stanceSection();
    say("settled " + fmt("%.1f", o_.trot.settleTime) + " s, mean v_x " + fmt("%.3f", a_.settledSpeed) + " m/s; " +
        std::to_string(map_->dimension()) + " coordinates" +
        (a_.stanceSection ? "; no flight: the section is the torso's apex in stance" : ""));
    a_.quick = o_.quick;
    a_.periodicTolerance = o_.periodicTolerance;
    a_.contraction = o_.contraction;
    so_.strides = o_.convergenceStrides;
    so_.window = o_.convergenceWindow;
    so_.periodicTolerance = o_.periodicTolerance;
    so_.contraction = o_.contraction;
    so_.stepFraction = o_.stepFraction;
    so_.multipliersWhenNotConverging = o_.quickMultipliersWhenNotConverging;
    return true;
  }

  void keepIterates(const StrideIterates& it) {
    a_.settledStrides = it.strides;
    a_.convergenceWindow = it.window;
    a_.settledRhoFirst = it.rhoFirst;
    a_.settledRhoMid = it.rhoMid;
    a_.settledRho = it.rho;
    a_.converging = it.converging;
    a_.settledFailure = it.failure;
  }

  // "rho 0.2 over the last 6 of 30 strides (3.4 over the first 6): converging"
  std::string iteratesText() const {
    return "rho " + fmt("%.3g", a_.settledRho) + " over the last " + std::to_string(a_.convergenceWindow) + " of " +
           std::to_string(a_.settledStrides) + " strides from the settled point (" + fmt("%.3g", a_.settledRhoFirst) +
           " over the first " + std::to_string(a_.convergenceWindow) + ", " + fmt("%.3g", a_.settledRhoMid) +
           " over the middle; scaled): " + (a_.converging ? "converging" : "not converging") +
           " (rho <= " + fmt("%.3g", o_.periodicTolerance) + ", or each half contracting by sqrt(" +
           fmt("%.3g", o_.contraction) + "))";
  }

  // Quick: the iterates from the settled point, the local multipliers at the last one, the cycle score.
  void quick() {
    const auto tf = Clock::now();
    CycleScore cs = quickCycleScore(*map_, a_.start, so_);
    keepIterates(cs.iterates);
    a_.jacobianSteps = o_.stepFraction * a_.scale;
    FixedPointResult& fp = a_.fixedPoint;
    fp.x = cs.iterates.last;
    fp.mapEvaluations = cs.iterates.strides + 1;
    fp.ok = cs.residual.size() == a_.scale.size();
    if (fp.ok) {
      fp.message = "the settled TOF point after " + std::to_string(a_.settledStrides) + " strides (quick: not solved)";
      fp.residual = cs.residual;
      fp.residualScaledMax = fp.residualScaledMaxInitial = cs.residual.cwiseQuotient(a_.scale).cwiseAbs().maxCoeff();
      fp.strideDuration = cs.strideDuration;
      a_.residualScaled = cs.residual.cwiseQuotient(a_.scale).norm();
    }
    if (!cs.ok) {
      a_.verdict = "no stable cycle (quick): " + cs.message;
      a_.floquet.message = cs.message;
      a_.headline = plainVerdict(a_);
      return;
    }
    a_.cycle = true;
    a_.floquet = std::move(cs.floquet);
    a_.jacobianInfo = cs.jacobianInfo;
    a_.floquetSeconds = std::chrono::duration<double>(Clock::now() - tf).count();
    a_.cycleScore = cs.score;
    if (!a_.floquet.ok) {  // not converging, multipliers not asked for
      a_.verdict = "no stable cycle (quick): " + iteratesText() + "; multipliers not computed; cycle score " +
                   fmt("%.4f", a_.cycleScore);
      say("quick: " + iteratesText() + ", cycle score " + fmt("%.4f", a_.cycleScore));
      a_.headline = plainVerdict(a_);
      return;
    }
    const double lmax = a_.floquet.maxMagnitude;
    a_.stable = a_.converging && lmax < 1;
    say("quick: " + iteratesText() + "; max |lambda| " + fmt("%.4f", lmax) + " at the last iterate, cycle score " +
        fmt("%.4f", a_.cycleScore));
    a_.verdict = std::string(a_.stable ? "stable" : "no stable cycle") + " (quick): " + iteratesText() +
                 "; max |lambda| " + fmt("%.3f", lmax) + " at the last iterate" +
                 (a_.converging ? " (the cycle's margin)" : " (not the cycle's margin: the point lies in a band)") +
                 "; cycle score " + fmt("%.4f", a_.cycleScore);
  }

  // The iterates from the settled point (a few dozen strides, against Ceres' hundreds), then Ceres' fixed point.
  bool solveFixedPoint() {
    FixedPointOptions fo = o_.fixedPoint;
    fo.stepFraction = o_.stepFraction;
    if (!fo.progress && o_.progress)
      fo.progress = [this](int it, double cost, double sec) {
        say("fixed point: iteration " + std::to_string(it) + ", cost " + fmt("%.3e", cost) + ", " + fmt("%.1f", sec) +
            " s");
      };
    const StrideIterates it = iterateStrides(*map_, a_.start, so_);
    keepIterates(it);
    say(iteratesText());
    // Converging iterates end near x*: Ceres starts there. From the settled point itself (a few scaled units away,
    // the free-running settling trot is not synchronised with TOF) it can stall at, or find, another fixed point,
    // an unstable one near the stable cycle the iterates converge to; from their last iterate it finds that cycle,
    // and in fewer iterations.
    FixedPointResult& fp = a_.fixedPoint;
    fp = findFixedPoint(*map_, it.converging ? it.last : a_.start, fo);
    if (!fp.ok) {
      a_.verdict = "no stable cycle: the stride map has no usable fixed point (" + fp.message + ")";
      return false;
    }
    a_.cycle = true;
    if (fp.residual.size() == a_.scale.size()) a_.residualScaled = fp.residual.cwiseQuotient(a_.scale).norm();
    return true;
  }

  // The Floquet Jacobian: central differences at h = fraction * s (the map is smooth at that scale; docs/cycle.md),
  // or the regression one.
  bool jacobian(double fraction, Eigen::MatrixXd& J, std::string* why, JacobianInfo* info) const {
    const Eigen::VectorXd& x = a_.fixedPoint.x;
    if (o_.jacobianPairs > 0) return mapJacobianRegression(*map_, x, fraction, o_.jacobianPairs, 1, J, why);
    return mapJacobianSteps(*map_, x, fraction * a_.scale, J, why, info);
  }

  bool computeMultipliers() {
    const auto tf = Clock::now();
    a_.jacobianSteps = o_.stepFraction * a_.scale;
    {
      Eigen::MatrixXd J;
      std::string why;
      if (jacobian(o_.stepFraction, J, &why, &a_.jacobianInfo))
        a_.floquet = floquetFromJacobian(*map_, std::move(J));
      else
        a_.floquet.message = why;
    }
    a_.floquetSeconds = std::chrono::duration<double>(Clock::now() - tf).count();
    if (!a_.floquet.ok) {
      a_.cycle = false;
      a_.verdict = "no stable cycle: the multipliers could not be computed (" + a_.floquet.message + ")";
      return false;
    }
    lmax_ = a_.floquet.maxMagnitude;
    a_.stable = lmax_ < 1;
    say("multipliers: max |lambda| = " + fmt("%.4f", lmax_));
    Js_ = scaled(a_.floquet.J);
    return true;
  }

  // The step check: a Jacobian that changes between h and h / 10 is not the local derivative (a jump or a
  // nonlinearity within the step), so its multipliers would not be the local ones.
  void checkStep() {
    Eigen::MatrixXd J10;
    std::string why;
    if (!jacobian(o_.stepFraction / 10, J10, &why, &a_.jacobianInfoStepOver10)) {
      say("step check failed: " + why);
      return;
    }
    const Eigen::MatrixXd Js10 = scaled(J10);
    a_.stepChecked = true;
    a_.stepRelativeDifference = (Js_ - Js10).norm() / Js_.norm();
    a_.smooth = a_.stepRelativeDifference <= o_.smoothTolerance;
    const FloquetResult f10 = floquetFromJacobian(*map_, std::move(J10));
    a_.maxMagnitudeStepOver10 = f10.ok ? f10.maxMagnitude : NAN;
    say("step check: max |lambda| " + fmt("%.4f", a_.maxMagnitudeStepOver10) + " at step / 10, relative change " +
        fmt("%.2e", a_.stepRelativeDifference));
  }

  // The unperturbed iterates y_k = P^k(x*): the reproduction (d_k, k <= reproduceStrides) and the reference the
  // perturbed starts are measured against.
  void reproduce() {
    const Eigen::VectorXd& x = a_.fixedPoint.x;
    ref_ = {x};
    for (int k = 0; k < std::max(o_.reproduceStrides, o_.decayStrides); ++k) {
      const StrideStep st = map_->apply(ref_.back());
      if (!st.ok) {
        if (k < o_.reproduceStrides)
          a_.reproduceFailure = "stride " + std::to_string(k + 1) + " from x* failed (" + st.message + ")";
        break;
      }
      ref_.push_back(st.x);
      if (k >= o_.reproduceStrides) continue;
      a_.reproduce.push_back(scaledDistance(st.x, x, a_.scale));
      const Eigen::VectorXd dev = (st.x - x).cwiseAbs();
      a_.spread = a_.spread.size() ? Eigen::VectorXd(a_.spread.cwiseMax(dev)) : dev;
    }
    for (double d : a_.reproduce) a_.band += d / a_.reproduce.size(), a_.reproduceMax = std::max(a_.reproduceMax, d);
  }

  // What the residual explains under the linear map: its drift x_k - x* = sum_{i<k} J^i r (summed exactly, not
  // through |lambda|^i: with a non-normal J, |J^i r| exceeds |lambda|^i |r| for a while), plus an error as large
  // as the residual in every stride (the map is not known better than Ceres could solve it: its last residual,
  // near the simulator's own precision), propagated by J: |r| sum_{i<k} ||S^-1 J^i S||. Twice the larger sum
  // over the strides is the bound the strides from x* must stay within.
  void boundReproduction() {
    const Eigen::VectorXd rs = a_.fixedPoint.residual.cwiseQuotient(a_.scale);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(rs.size()), term = rs;
    Eigen::MatrixXd power = Eigen::MatrixXd::Identity(Js_.rows(), Js_.cols());
    double drift = 0, noise = 0, noiseSum = 0;
    for (size_t k = 0; k < a_.reproduce.size(); ++k) {
      sum += term;
      term = Js_ * term;
      noiseSum += power.operatorNorm();
      power = Js_ * power;
      drift = std::max(drift, sum.norm());
      noise = std::max(noise, rs.norm() * noiseSum);
    }
    a_.reproduceBound = 2 * (drift + noise) + 1e-12;
    a_.reproduces = a_.reproduceFailure.empty() && a_.reproduceMax <= a_.reproduceBound;
  }

  // The dominant multiplier's eigenvector of the scaled Jacobian (its real part, else its imaginary part), max-norm 1.
  Eigen::VectorXd dominantDirection() const {
    Eigen::EigenSolver<Eigen::MatrixXd> es(Js_);
    int best = 0;
    for (int i = 1; i < Js_.rows(); ++i)
      if (std::abs(es.eigenvalues()[i]) > std::abs(es.eigenvalues()[best])) best = i;
    Eigen::VectorXd v = es.eigenvectors().col(best).real();
    if (v.cwiseAbs().maxCoeff() < 1e-12) v = es.eigenvectors().col(best).imag();
    v /= v.cwiseAbs().maxCoeff();
    return v;
  }

  // e_k / e_0 of one perturbed start x* + S (amp v), stride by stride while x_k and y_k stay in the linear regime.
  std::vector<double> perturbedSeries(const Eigen::VectorXd& v, double amp) const {
    const Eigen::VectorXd& xs = a_.fixedPoint.x;
    const double e0 = std::abs(amp) * v.norm();
    Eigen::VectorXd x = xs + a_.scale.cwiseProduct(amp * v);
    std::vector<double> e{1.0};
    for (int k = 0; k < o_.decayStrides && k + 1 < static_cast<int>(ref_.size()); ++k) {
      const StrideStep st = map_->apply(x);
      if (!st.ok) {
        say("perturbed start (" + fmt("%+.1e", amp) + "): stride " + std::to_string(k + 1) + " failed (" + st.message +
            ")");
        break;
      }
      x = st.x;
      if (scaledDistance(x, xs, a_.scale) > o_.linearLimit ||
          scaledDistance(ref_[k + 1], xs, a_.scale) > o_.linearLimit)
        break;  // out of the linear regime
      e.push_back(scaledDistance(x, ref_[k + 1], a_.scale) / e0);
    }
    return e;
  }

  // A small perturbation along the dominant multiplier's eigenvector, in the linear regime: e_k = |S^-1 (x_k - y_k)|
  // against the unperturbed iterates (so the part of x_k - x* that the fixed point's residual drives, which grows or
  // settles at the same rates, cancels), until x_k or y_k is farther than linearLimit from x*. Four starts (+-amp,
  // +-2 amp); the mean of e_k / e_0 over the strides all of them completed is fitted, and the same strides of
  // |J^k v| / |v| give the prediction.
  void measureDecay() {
    const Eigen::VectorXd v = dominantDirection();
    Eigen::VectorXd y = v;
    a_.decayLinear.push_back(1.0);
    for (int k = 0; k < o_.decayStrides; ++k) {
      y = Js_ * y;
      a_.decayLinear.push_back(y.norm() / v.norm());
    }
    std::vector<std::vector<double>> series;
    for (double amp : {o_.perturbation, -o_.perturbation, 2 * o_.perturbation, -2 * o_.perturbation})
      if (std::vector<double> e = perturbedSeries(v, amp); e.size() >= 4) series.push_back(std::move(e));
    if (!series.empty()) {
      size_t n = series.front().size();
      for (const auto& e : series) n = std::min(n, e.size());
      a_.decay.assign(n, 0.0);
      for (const auto& e : series)
        for (size_t k = 0; k < n; ++k) a_.decay[k] += e[k] / series.size();
      a_.decayStarts = static_cast<int>(series.size());
      a_.decayRateMeasured = geometricRate(a_.decay, n);
      a_.decayRatePredicted = geometricRate(a_.decayLinear, n);
    }
    const double rate = std::isfinite(a_.decayRateMeasured) ? a_.decayRateMeasured : lmax_;
    say(std::string(rate < 1 ? "decay" : "growth") + " per stride (linear regime, " +
        std::to_string(a_.decay.empty() ? 0 : a_.decay.size() - 1) + " strides, " + std::to_string(a_.decayStarts) +
        " starts): " +
        (std::isfinite(a_.decayRateMeasured) ? "measured " + fmt("%.4f", a_.decayRateMeasured) : "not measured") +
        (std::isfinite(a_.decayRatePredicted) ? ", predicted " + fmt("%.4f", a_.decayRatePredicted) : ""));
  }

  // Stride length and duty factor over the whole fitted periods of the recorded run.
  void strideAndDuty(const std::vector<StrideSample>& rec, const OrbitSamples& os) {
    const double P = a_.orbit.period;
    double vx = 0;
    long nIn = 0, nAll = 0;
    for (const auto& s : rec) {
      if (s.t >= std::floor(rec.back().t / P) * P) break;  // whole periods only
      vx += os.channels[1][&s - rec.data()];
      for (bool c : s.contact) nIn += c, ++nAll;
    }
    const long nS = nAll / 4;
    a_.strideLength = nS ? vx / nS * P : NAN;
    a_.dutyFactor = nAll ? double(nIn) / nAll : NAN;
  }

  // The orbit: a continuous run of four full gait cycles (eight steps) from x*.
  void fitSteadyOrbit() {
    const double T = 2 * a_.fixedPoint.strideDuration;
    std::vector<StrideSample> rec;
    const bool stayed = map_->run(a_.fixedPoint.x, 4 * T, rec);
    const OrbitSamples os = orbitChannels(rec);
    OrbitFitOptions oo;
    oo.periodGuess = T;
    a_.orbit = stayed ? fitOrbit(os, oo) : OrbitFit{};
    if (!stayed) a_.orbit.message = "the continuous run from x* fell";
    if (a_.orbit.ok) strideAndDuty(rec, os);
    a_.orbitSamples = std::move(rec);
    say("orbit fit: " + (a_.orbit.ok
                             ? "period " + fmt("%.4f", a_.orbit.period) + " s, order " + std::to_string(a_.orbit.order)
                             : a_.orbit.message));
  }

  void writeVerdict() {
    const Multiplier& m0 = a_.floquet.multipliers.front();
    std::string dominant = fmt("max |lambda| %.3f", lmax_) + ", " + modeKind(m0, a_.stable) + "; dominant:";
    for (size_t i = 0; i < m0.dominant.size(); ++i) dominant += (i ? ", " : " ") + m0.dominant[i].first;
    const std::string strides = std::to_string(a_.reproduce.size()) + " strides";
    if (a_.stable) {
      a_.verdict = "stable limit cycle (" + dominant + "), fixed-point residual " + fmt("%.1e", a_.residualScaled) +
                   " (scaled); " +
                   (a_.reproduces ? "reproduces within the linear bound over " + strides
                    : a_.reproduceFailure.empty()
                        ? "does not reproduce: the strides from x* reach " + fmt("%.2e", a_.reproduceMax) +
                              " (scaled) against the linear bound " + fmt("%.2e", a_.reproduceBound)
                        : "does not reproduce: " + a_.reproduceFailure);
    } else {
      a_.verdict = "no stable cycle: the fixed point is unstable (" + dominant + "); " +
                   (a_.reproduceFailure.empty()
                        ? "the trot stays within a band of " + fmt("%.2e", a_.reproduceMax) + " (scaled) of x* over " +
                              strides + " from it (residual " + fmt("%.1e", a_.residualScaled) +
                              ", amplified by the unstable mode): bounded there but not periodic"
                        : "the strides from x* do not continue: " + a_.reproduceFailure);
    }
    writeVerdictNotes();
  }

  // What qualifies the verdict: an approximate x*, no linear-regime strides, a map not smooth at the step.
  void writeVerdictNotes() {
    const FixedPointResult& fp = a_.fixedPoint;
    if (fp.residualScaledMax > o_.fixedPoint.tolerance)
      a_.verdict += "; Ceres stalled at scaled residual " + fmt("%.1e", fp.residualScaledMax) + " (tolerance " +
                    fmt("%.0e", o_.fixedPoint.tolerance) + "): x* is approximate";
    if (a_.decay.empty())
      a_.verdict += "; no linear-regime strides (the iterates leave " + fmt("%.0e", o_.linearLimit) + " of x* at once)";
    if (a_.stepChecked && !a_.smooth)
      a_.verdict += "; warning: the stride map is not smooth at the finite-difference step " +
                    fmt("%.1e", o_.stepFraction) +
                    " (||J_h - J_h/10|| / ||J_h|| = " + fmt("%.2f", a_.stepRelativeDifference) +
                    "): the multipliers are not the local ones";
  }

  const CycleAnalysisOptions& o_;
  CycleAnalysis a_;
  std::unique_ptr<TrotStrideMap> map_;
  CycleScoreOptions so_;
  double lmax_ = NAN;                 // max |lambda| of the fixed point's multipliers
  Eigen::MatrixXd Js_;                // S^-1 J S
  std::vector<Eigen::VectorXd> ref_;  // y_k = P^k(x*), k = 0..
};

// A per-coordinate vector as {name: value} (empty object if it is not one value per coordinate).
nlohmann::ordered_json named(const std::vector<std::string>& names, const Eigen::VectorXd& v) {
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  if (v.size() == static_cast<int>(names.size()))
    for (size_t i = 0; i < names.size(); ++i) o[names[i]] = v[i];
  return o;
}

nlohmann::ordered_json finite(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

// The strides from the settled point (quick: the multipliers are at the last of them). rho_first / rho: the
// largest scaled stride-to-stride distance over the first / the last `window` strides; converging iff
// rho <= periodic_tolerance_scaled or both halves contract by sqrt(contraction) (cycle_score.hpp).
nlohmann::ordered_json settledIteratesJson(const CycleAnalysis& a) {
  nlohmann::ordered_json si = {{"strides", a.settledStrides},
                               {"window", a.convergenceWindow},
                               {"rho_first", finite(a.settledRhoFirst)},
                               {"rho_mid", finite(a.settledRhoMid)},
                               {"rho", finite(a.settledRho)},
                               {"periodic_tolerance_scaled", a.periodicTolerance},
                               {"contraction", a.contraction},
                               {"converging", a.converging}};
  if (!a.settledFailure.empty()) si["failure"] = a.settledFailure;
  return si;
}

nlohmann::ordered_json fixedPointJson(const CycleAnalysis& a) {
  const FixedPointResult& fp = a.fixedPoint;
  nlohmann::ordered_json f;
  f["ok"] = fp.ok;
  f["message"] = fp.message;
  f["residual_scaled_max"] = fp.residualScaledMax;
  f["residual_scaled_max_initial"] = fp.residualScaledMaxInitial;
  f["iterations"] = fp.iterations;
  f["map_evaluations"] = fp.mapEvaluations;
  f["seconds"] = fp.seconds;
  f["step_duration_s"] = fp.strideDuration;
  f["ceres"] = fp.ceresSummary;
  f["x"] = named(a.names, fp.x);
  f["residual"] = named(a.names, fp.residual);
  f["scale"] = named(a.names, a.scale);
  return f;
}

nlohmann::ordered_json multipliersJson(const FloquetResult& floquet) {
  using J = nlohmann::ordered_json;
  J m = J::array();
  for (const auto& mu : floquet.multipliers) {
    J d = J::array();
    for (const auto& [n, w] : mu.dominant) d.push_back({n, w});
    m.push_back({{"re", mu.value.real()}, {"im", mu.value.imag()}, {"magnitude", mu.magnitude}, {"dominant", d}});
  }
  return m;
}

nlohmann::ordered_json stepCheckJson(const CycleAnalysis& a) {
  return {{"step_fraction", a.stepFraction},
          {"max_multiplier_magnitude_at_step", a.floquet.maxMagnitude},
          {"max_multiplier_magnitude_at_step_over_10", finite(a.maxMagnitudeStepOver10)},
          {"relative_difference", a.stepRelativeDifference},
          {"smooth", a.smooth},
          {"columns_retried_at_step", a.jacobianInfo.shrunk},
          {"columns_one_sided_at_step", a.jacobianInfo.oneSided},
          {"columns_retried_at_step_over_10", a.jacobianInfoStepOver10.shrunk},
          {"columns_one_sided_at_step_over_10", a.jacobianInfoStepOver10.oneSided}};
}

nlohmann::ordered_json decayJson(const CycleAnalysis& a) {
  using J = nlohmann::ordered_json;
  const double rate = std::isfinite(a.decayRateMeasured) ? a.decayRateMeasured : a.floquet.maxMagnitude;
  return {{"kind", rate < 1 ? "decay" : "growth"},
          {"measured_rate", finite(a.decayRateMeasured)},
          {"linear_prediction_rate", finite(a.decayRatePredicted)},
          {"max_multiplier_magnitude", a.cycle ? J(a.floquet.maxMagnitude) : J(nullptr)},
          {"perturbation_scaled", a.perturbation},
          {"linear_limit_scaled", a.linearLimit},
          {"strides", a.decay.empty() ? 0 : static_cast<int>(a.decay.size()) - 1},
          {"starts", a.decayStarts},
          {"measured", a.decay},
          {"linear", a.decayLinear}};
}

nlohmann::ordered_json orbitJson(const CycleAnalysis& a) {
  using J = nlohmann::ordered_json;
  J ob;
  ob["ok"] = a.orbit.ok;
  ob["message"] = a.orbit.message;
  ob["period_s"] = a.orbit.period;
  ob["order"] = a.orbit.order;
  ob["iterations"] = a.orbit.iterations;
  ob["seconds"] = a.orbit.seconds;
  ob["stride_length_m"] = finite(a.strideLength);
  ob["duty_factor"] = finite(a.dutyFactor);
  ob["rms_by_order"] = a.orbit.rmsByOrder;
  J ch = J::array();
  for (const auto& c : a.orbit.channels)
    ch.push_back({{"name", c.name},
                  {"mean", c.mean},
                  {"a", c.a},
                  {"b", c.b},
                  {"rms_residual", c.rmsResidual},
                  {"rms_signal", c.rmsSignal}});
  ob["channels"] = ch;
  return ob;
}

}  // namespace

CycleAnalysis analyseTrotCycle(const Model& model, const RobotConfig& config, const ControllerParams& params,
                               StanceMode mode, double speed, const CycleAnalysisOptions& o) {
  return CycleAnalyser(o, speed).run(model, config, params, mode);
}

nlohmann::ordered_json CycleAnalysis::toJson() const {
  using J = nlohmann::ordered_json;
  J j;
  j["cycle"] = cycle;
  j["stable"] = stable;
  j["headline"] = headline;
  j["verdict"] = verdict;
  j["speed_m_s"] = speed;
  j["lateral_speed_m_s"] = lateralSpeed;
  j["yaw_rate_rad_s"] = yawRate;
  j["settled_speed_m_s"] = settledSpeed;
  j["stance_section"] = stanceSection;
  j["max_multiplier_magnitude"] = cycle ? J(floquet.maxMagnitude) : J(nullptr);
  j["quick"] = quick;
  if (quick) j["cycle_score"] = finite(cycleScore);  // the tuning's cycle score (null: none -> the objective's cap)
  if (!names.empty()) j["settled_iterates"] = settledIteratesJson(*this);
  if (!names.empty()) j["fixed_point"] = fixedPointJson(*this);
  j["multipliers"] = multipliersJson(floquet);
  j["floquet_seconds"] = floquetSeconds;
  if (jacobianSteps.size()) j["jacobian_steps"] = named(names, jacobianSteps);
  if (stepChecked) j["jacobian_step_check"] = stepCheckJson(*this);
  j["fixed_point_residual_scaled"] = finite(residualScaled);  // r, Euclidean (fixed_point.residual_scaled_max: max)
  j["reproduce_scaled_distance"] = reproduce;                 // d_k, k = 1..
  j["reproduce_band_scaled"] = band;                          // mean d_k: the band of the iterates
  j["reproduce_max_scaled"] = reproduceMax;                   // max d_k
  j["reproduce_bound_scaled"] =
      finite(reproduceBound);  // 2 (drift + noise) of the residual (cycle_analysis.cpp); null if unstable
  j["reproduces"] = reproduces;
  if (!reproduceFailure.empty()) j["reproduce_failure"] = reproduceFailure;
  // largest |x_k - x*| per coordinate over the reproduction strides (physical units)
  if (spread.size()) j["reproduce_spread"] = named(names, spread);
  j["decay"] = decayJson(*this);
  j["orbit"] = orbitJson(*this);
  return j;
}

namespace {

void writeMultiplierCsvs(const CycleAnalysis& a, const std::string& dir) {
  io::CsvWriter w(dir + "/multipliers.csv", {"re", "im", "magnitude"});
  for (const auto& m : a.floquet.multipliers) w.row({m.value.real(), m.value.imag(), m.magnitude});
  w.close();
  io::CsvWriter c(dir + "/unit_circle.csv", {"re", "im"});
  for (int i = 0; i <= 360; ++i) c.row({std::cos(i * M_PI / 180), std::sin(i * M_PI / 180)});
  c.close();
}

// J = dP/dx in scaled coordinates (S^-1 J S): rows = outputs, columns = inputs, in names order.
void writeScaledJacobian(const CycleAnalysis& a, const std::string& dir) {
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

void writeDecayCsv(const CycleAnalysis& a, const std::string& dir) {
  io::CsvWriter w(dir + "/decay.csv", {"stride", "measured", "linear", "max_multiplier_power"});
  for (size_t k = 0; k < a.decayLinear.size(); ++k)
    w.row({double(k), k < a.decay.size() ? a.decay[k] : NAN, a.decayLinear[k],
           std::pow(a.floquet.maxMagnitude, double(k))});
  w.close();
}

// The recorded orbit beside its Fourier fit, in degrees for the angles.
void writeOrbitCsv(const CycleAnalysis& a, const std::string& dir) {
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

void plotMultipliers(const CycleAnalysis& a, const std::string& dir) {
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
}

void plotDecay(const CycleAnalysis& a, const std::string& dir) {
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

void plotOrbit(const CycleAnalysis& a, const std::string& dir) {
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

}  // namespace

void writeCycleOutputs(const CycleAnalysis& a, const std::string& dir, bool plots) {
  io::ensureDirectory(dir);
  io::writeFileAtomic(dir + "/cycle.json", a.toJson().dump(2) + "\n");
  if (!a.cycle) return;
  writeMultiplierCsvs(a, dir);
  writeScaledJacobian(a, dir);
  if (!a.decay.empty()) writeDecayCsv(a, dir);
  const bool orbit = a.orbit.channels.size() == 5 && !a.orbitSamples.empty();
  if (orbit) writeOrbitCsv(a, dir);
  if (!plots) return;
  plotMultipliers(a, dir);
  if (!a.decay.empty()) plotDecay(a, dir);
  if (orbit) plotOrbit(a, dir);
}

}  // namespace gaittune::cycle
