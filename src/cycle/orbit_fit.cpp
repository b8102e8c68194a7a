// Steady gait orbit fit: period scan with linear least squares, then Ceres per harmonic order (see the header).
#include "gaittune/cycle/orbit_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>

namespace gaittune::cycle {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kScanRange = 0.15;   // period scan: ±15 % of the guess
constexpr double kGuardRange = 0.25;  // the period must stay within ±25 % of the guess
constexpr int kScanOrderMax = 3;      // the scan fits at most this many harmonics
constexpr int kJetStride = 10;        // derivatives per dynamic automatic-differentiation pass

// The data as the fit sees it: τ = t − t0 and z_c = (y_c − ȳ_c)/σ_c, so coefficients are O(1) in every channel.
struct Scaled {
  std::vector<double> tau;
  std::vector<std::vector<double>> z;
  std::vector<double> mean, sigma;  // σ_c as used for scaling (1 for a constant channel)
  std::vector<double> sd;           // the channels' standard deviations about their means
  int K = 0, C = 0;
};

// Linear least squares of all channels at a fixed period: x = argmin Σ_c Σ_k (z_ck − φ(θ_k)ᵀ x_c)², with
// φ = [1, cos θ, sin θ, …, cos Nθ, sin Nθ]. Normal equations: the columns are close to orthogonal over ≥ 2 periods,
// so the Gram matrix is well conditioned (≈ K/2 on the diagonal) unless the sampling aliases a harmonic.
struct LinearSolution {
  bool ok = false;
  Eigen::MatrixXd x;  // (2N+1) × C
  double sse = 0;     // Σ over channels and samples of squared scaled residuals
};

void basis(double theta, int order, double* phi) {
  phi[0] = 1.0;
  for (int k = 1; k <= order; ++k) {
    phi[2 * k - 1] = std::cos(k * theta);
    phi[2 * k] = std::sin(k * theta);
  }
}

LinearSolution linearFit(const Scaled& d, double period, int order) {
  const int P = 2 * order + 1;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(P, P), H = Eigen::MatrixXd::Zero(P, d.C);
  Eigen::VectorXd phi(P);
  for (int k = 0; k < d.K; ++k) {
    basis(kTwoPi * d.tau[k] / period, order, phi.data());
    G.selfadjointView<Eigen::Lower>().rankUpdate(phi);
    for (int c = 0; c < d.C; ++c) H.col(c) += phi * d.z[c][k];
  }
  LinearSolution s;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(G.selfadjointView<Eigen::Lower>());
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-10)) return s;
  s.x = ldlt.solve(H);
  for (int k = 0; k < d.K; ++k) {
    basis(kTwoPi * d.tau[k] / period, order, phi.data());
    for (int c = 0; c < d.C; ++c) {
      const double r = d.z[c][k] - phi.dot(s.x.col(c));
      s.sse += r * r;
    }
  }
  s.ok = std::isfinite(s.sse);
  return s;
}

// One scaled residual z_ck − ŷ_c(τ_k) with parameter blocks [T] and x_c = [m, a_1, b_1, …, a_N, b_N]. The
// harmonics come from cos θ, sin θ by the angle-addition recurrence: two trigonometric calls per residual
// whatever N, and the error grows only like N·ε.
template <typename J>
J residual(double tau, double z, int order, const J& period, const J* x) {
  using std::cos;
  using std::sin;
  const J theta = kTwoPi * tau / period;
  const J c1 = cos(theta), s1 = sin(theta);
  J ck = c1, sk = s1, y = x[0];
  for (int k = 1; k <= order; ++k) {
    y += x[2 * k - 1] * ck + x[2 * k] * sk;
    if (k < order) {
      const J cn = ck * c1 - sk * s1;
      sk = sk * c1 + ck * s1;
      ck = cn;
    }
  }
  return z - y;
}

// Fixed-size automatic differentiation (Jets on the stack, one pass) for the usual orders; it is what the fit
// spends its time in. Higher orders use the dynamic-size variant.
constexpr int kFixedOrders = 12;
template <int N>
struct FixedResidual {
  double tau, z;
  template <typename J>
  bool operator()(const J* period, const J* x, J* r) const {
    r[0] = residual(tau, z, N, period[0], x);
    return true;
  }
};
struct DynamicResidual {
  double tau, z;
  int order;
  template <typename J>
  bool operator()(J const* const* p, J* r) const {
    r[0] = residual(tau, z, order, p[0][0], p[1]);
    return true;
  }
};

template <int N>
ceres::CostFunction* fixedCost(double tau, double z) {
  return new ceres::AutoDiffCostFunction<FixedResidual<N>, 1, 1, 2 * N + 1>(new FixedResidual<N>{tau, z});
}
template <int... I>
ceres::CostFunction* fixedCost(int order, double tau, double z, std::integer_sequence<int, I...>) {
  using Make = ceres::CostFunction* (*)(double, double);
  static constexpr Make make[] = {&fixedCost<I + 1>...};
  return make[order - 1](tau, z);
}
ceres::CostFunction* sampleCost(int order, double tau, double z) {
  if (order <= kFixedOrders) return fixedCost(order, tau, z, std::make_integer_sequence<int, kFixedOrders>{});
  auto* cost = new ceres::DynamicAutoDiffCostFunction<DynamicResidual, kJetStride>(new DynamicResidual{tau, z, order});
  cost->AddParameterBlock(1);
  cost->AddParameterBlock(2 * order + 1);
  cost->SetNumResiduals(1);
  return cost;
}

struct OrderFit {
  bool usable = false, converged = false, ranAway = false;
  std::string ceresMessage;
  double cost = 0, rho = 0;
  int iterations = 0;
  int P = 0;  // coefficients per channel
  // [x_0, …, x_{C−1}, T]: one buffer, so Ceres (which orders parameter blocks by address) sees the same order in
  // every run and the fit is bitwise reproducible
  std::vector<double> buffer;
  double* x(int c) { return buffer.data() + c * P; }
  const double* x(int c) const { return buffer.data() + c * P; }
  double& period() { return buffer.back(); }
  double period() const { return buffer.back(); }
};

OrderFit fitOrder(const Scaled& d, int order, double periodStart, const Eigen::MatrixXd& x0,
                  const OrbitFitOptions& opt) {
  const int P = 2 * order + 1;
  OrderFit f;
  f.P = P;
  f.buffer.resize(static_cast<std::size_t>(d.C) * P + 1);
  for (int c = 0; c < d.C; ++c)
    for (int i = 0; i < P; ++i) f.x(c)[i] = x0(i, c);
  f.period() = periodStart;

  ceres::Problem problem;
  for (int c = 0; c < d.C; ++c) {
    for (int k = 0; k < d.K; ++k) {
      problem.AddResidualBlock(sampleCost(order, d.tau[k], d.z[c][k]), nullptr, &f.period(), f.x(c));
    }
  }
  const double lo = (1.0 - kGuardRange) * opt.periodGuess, hi = (1.0 + kGuardRange) * opt.periodGuess;
  problem.SetParameterLowerBound(&f.period(), 0, lo);
  problem.SetParameterUpperBound(&f.period(), 0, hi);

  // No residual holds two channels' coefficients: eliminate them (Schur) and leave a 1×1 system in T.
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (int c = 0; c < d.C; ++c) ordering->AddElementToGroup(f.x(c), 0);
  ordering->AddElementToGroup(&f.period(), 1);

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.linear_solver_ordering = ordering;
  so.num_threads = 1;  // deterministic
  so.max_num_iterations = opt.maxIterations;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  f.usable = summary.IsSolutionUsable();
  f.converged = summary.termination_type == ceres::CONVERGENCE;
  f.ceresMessage = summary.message;
  f.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  f.cost = summary.final_cost;
  f.rho = std::sqrt(2.0 * f.cost / (static_cast<double>(d.K) * d.C));
  const double margin = 1e-9 * opt.periodGuess;
  f.ranAway = !(f.period() > lo + margin && f.period() < hi - margin);
  return f;
}

// The period minimising the low-order linear residual over ±15 % of the guess. Side lobes of harmonic k sit
// ≈ T/(k·M) apart for M periods of data, so the grid takes ≥ 6 points per lobe of the highest scanned harmonic;
// the best point is refined by the parabola through it and its neighbours.
double scanPeriod(const Scaled& d, double guess, int order) {
  const double periods = (d.tau.back() - d.tau.front()) / guess;
  const double step = 1.0 / (6.0 * order * periods * (1.0 + kScanRange));
  const int n = std::clamp(static_cast<int>(std::ceil(2.0 * kScanRange / step)) + 1, 31, 4001);
  std::vector<double> T(n), sse(n);
  int best = -1;
  for (int i = 0; i < n; ++i) {
    T[i] = guess * (1.0 - kScanRange + 2.0 * kScanRange * i / (n - 1));
    const LinearSolution s = linearFit(d, T[i], order);
    sse[i] = s.ok ? s.sse : std::numeric_limits<double>::infinity();
    if (s.ok && (best < 0 || sse[i] < sse[best])) best = i;
  }
  if (best < 0) return guess;
  if (best == 0 || best == n - 1 || !std::isfinite(sse[best - 1]) || !std::isfinite(sse[best + 1])) return T[best];
  const double h = T[best + 1] - T[best];
  const double curvature = sse[best - 1] - 2.0 * sse[best] + sse[best + 1];
  if (!(curvature > 0)) return T[best];
  const double shift = 0.5 * (sse[best - 1] - sse[best + 1]) / curvature;  // in grid steps, |shift| ≤ 1/2
  return T[best] + std::clamp(shift, -0.5, 0.5) * h;
}

std::string validate(const OrbitSamples& s, const OrbitFitOptions& o) {
  std::ostringstream m;
  if (!(o.periodGuess > 0) || !std::isfinite(o.periodGuess)) return "periodGuess must be a positive period (s)";
  if (o.maxOrder < 1) return "maxOrder must be at least 1";
  if (!(o.improvement >= 0) || !(o.rmsFloor >= 0) || !(o.maxResidual > 0) || o.maxIterations < 1)
    return "improvement and rmsFloor must be ≥ 0, maxResidual > 0, maxIterations ≥ 1";
  if (s.channels.empty()) return "no channels";
  if (s.names.size() != s.channels.size()) return "names and channels differ in number";
  const std::size_t K = s.t.size();
  for (std::size_t c = 0; c < s.channels.size(); ++c) {
    if (s.channels[c].size() != K) {
      m << "channel " << s.names[c] << " has " << s.channels[c].size() << " samples, t has " << K;
      return m.str();
    }
    for (double y : s.channels[c])
      if (!std::isfinite(y)) return "channel " + s.names[c] + " holds a non-finite sample";
  }
  for (std::size_t k = 0; k < K; ++k) {
    if (!std::isfinite(s.t[k])) return "t holds a non-finite time";
    if (k > 0 && !(s.t[k] > s.t[k - 1])) return "t is not strictly ascending";
  }
  const std::size_t needed = 2 * (2 * static_cast<std::size_t>(o.maxOrder) + 1);
  if (K < needed) {
    m << "too few samples: " << K << ", need at least " << needed << " (twice the " << 2 * o.maxOrder + 1
      << " coefficients per channel at order " << o.maxOrder << ")";
    return m.str();
  }
  const double span = s.t.back() - s.t.front();
  if (span < 2.0 * o.periodGuess) {
    m << "too few periods: the samples span " << span << " s, need at least 2 guessed periods (" << 2.0 * o.periodGuess
      << " s)";
    return m.str();
  }
  return "";
}

// The samples as the fit sees them (Scaled): times from the first, channels about their means in their SDs.
Scaled scaleSamples(const OrbitSamples& samples) {
  Scaled d;
  d.K = static_cast<int>(samples.t.size());
  d.C = static_cast<int>(samples.channels.size());
  const double t0 = samples.t.front();
  d.tau.resize(d.K);
  for (int k = 0; k < d.K; ++k) d.tau[k] = samples.t[k] - t0;
  d.z.assign(d.C, std::vector<double>(d.K));
  d.mean.resize(d.C);
  d.sigma.resize(d.C);
  d.sd.resize(d.C);
  for (int c = 0; c < d.C; ++c) {
    const std::vector<double>& y = samples.channels[c];
    double mean = 0, var = 0;
    for (double v : y) mean += v;
    mean /= d.K;
    for (double v : y) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / d.K);
    d.mean[c] = mean;
    d.sd[c] = sd;
    d.sigma[c] = sd > 0 ? sd : 1.0;  // a constant channel is fitted exactly by its mean in any unit
    for (int k = 0; k < d.K; ++k) d.z[c][k] = (y[k] - mean) / d.sigma[c];
  }
  return d;
}

// Ceres at every order 1..maxOrder, each warm-started from the one before; counts iterations and residuals into
// out. Returns why it stopped early ("" when every order was fitted).
std::string fitOrders(const Scaled& d, double scanned, const OrbitFitOptions& options, std::vector<OrderFit>& fits,
                      OrbitFit& out) {
  double periodStart = scanned;
  for (int N = 1; N <= options.maxOrder; ++N) {
    // warm start from order N−1: its period, and the linear solution there (which contains order N−1's fit)
    const LinearSolution init = linearFit(d, periodStart, N);
    if (!init.ok) {
      std::ostringstream m;
      m << "the samples do not resolve harmonic " << N << " at period " << periodStart
        << " s (too sparse or aliased sampling)";
      return m.str();
    }
    fits.push_back(fitOrder(d, N, periodStart, init.x, options));
    const OrderFit& f = fits.back();
    out.iterations += f.iterations;
    out.rmsByOrder.push_back(f.rho);
    if (!f.usable) return "Ceres failed at order " + std::to_string(N) + ": " + f.ceresMessage;
    if (f.ranAway) {
      std::ostringstream m;
      m << "period ran away at order " << N << ": T = " << f.period() << " s reached the ±25 % bound of the guess "
        << options.periodGuess << " s (no orbit near the guessed period)";
      return m.str();
    }
    periodStart = f.period();
  }
  return "";
}

// The order rule (header): smallest N that no higher order beats by more than max(improvement·ρ_N, rmsFloor).
int chooseOrder(const std::vector<OrderFit>& fits, const OrbitFitOptions& options) {
  const int maxN = static_cast<int>(fits.size());
  int chosen = maxN;
  for (int N = 1; N < maxN && chosen == maxN; ++N) {
    double bestAfter = std::numeric_limits<double>::infinity();
    for (int M = N + 1; M <= maxN; ++M) bestAfter = std::min(bestAfter, fits[M - 1].rho);
    const double rho = fits[N - 1].rho;
    if (rho - bestAfter <= std::max(options.improvement * rho, options.rmsFloor)) chosen = N;
  }
  return chosen;
}

}  // namespace

double OrbitFit::value(int channel, double t) const {
  if (channel < 0 || channel >= static_cast<int>(channels.size()) || !(period > 0))
    return std::numeric_limits<double>::quiet_NaN();
  const ChannelFit& f = channels[channel];
  const double theta = kTwoPi * (t - t0) / period;
  double y = f.mean;
  for (std::size_t k = 1; k <= f.a.size(); ++k)
    y += f.a[k - 1] * std::cos(k * theta) + f.b[k - 1] * std::sin(k * theta);
  return y;
}

namespace {

// The chosen order's coefficients back in the channels' units, with each channel's RMS residual.
void storeChannels(const Scaled& d, const OrderFit& f, int chosen, const OrbitSamples& samples, OrbitFit& out) {
  out.channels.resize(d.C);
  for (int c = 0; c < d.C; ++c) {
    ChannelFit& ch = out.channels[c];
    const double s = d.sigma[c];
    ch.name = samples.names[c];
    ch.mean = d.mean[c] + s * f.x(c)[0];
    ch.a.resize(chosen);
    ch.b.resize(chosen);
    for (int k = 1; k <= chosen; ++k) {
      ch.a[k - 1] = s * f.x(c)[2 * k - 1];
      ch.b[k - 1] = s * f.x(c)[2 * k];
    }
    ch.rmsSignal = d.sd[c];
    double sse = 0;
    for (int k = 0; k < d.K; ++k) {
      const double r = samples.channels[c][k] - out.value(c, samples.t[k]);
      sse += r * r;
    }
    ch.rmsResidual = std::sqrt(sse / d.K);
  }
}

}  // namespace

OrbitFit fitOrbit(const OrbitSamples& samples, const OrbitFitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  OrbitFit out;
  auto finish = [&](bool ok, std::string message) {
    out.ok = ok;
    out.message = std::move(message);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  };
  if (std::string why = validate(samples, options); !why.empty()) return finish(false, why);

  out.t0 = samples.t.front();
  const Scaled d = scaleSamples(samples);
  const double scanned = scanPeriod(d, options.periodGuess, std::min(options.maxOrder, kScanOrderMax));
  std::vector<OrderFit> fits;
  if (std::string why = fitOrders(d, scanned, options, fits, out); !why.empty()) return finish(false, why);

  const int chosen = chooseOrder(fits, options);
  const OrderFit& f = fits[chosen - 1];
  out.order = chosen;
  out.period = f.period();
  out.finalCost = f.cost;
  storeChannels(d, f, chosen, samples, out);

  std::ostringstream m;
  if (!f.converged) {
    m << "did not converge at order " << chosen << " in " << options.maxIterations << " iterations: " << f.ceresMessage;
    return finish(false, m.str());
  }
  if (f.rho > options.maxResidual) {
    m << "poor fit: normalised RMS residual " << f.rho << " at order " << chosen << " exceeds " << options.maxResidual
      << " (not periodic near the guessed period " << options.periodGuess << " s)";
    return finish(false, m.str());
  }
  m << "order " << chosen << ", T = " << f.period() << " s, normalised RMS residual " << f.rho;
  return finish(true, m.str());
}

}  // namespace gaittune::cycle
