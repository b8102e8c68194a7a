// Steady gait orbit as a truncated Fourier series with one period shared by all channels, fitted by nonlinear
// least squares with Ceres: the period, the harmonic order chosen by the residual, the fitted orbit to draw.
//
// Model, channel c, order N:  y_c(t) = m_c + Σ_{k=1..N} [a_ck cos(kθ) + b_ck sin(kθ)],  θ = 2π (t − t0) / T.
// Legend: t sample time (s); t0 phase reference = first sample time; T period (s), shared by all channels;
// m_c mean; a_ck, b_ck cosine/sine coefficients of harmonic k (channel units); σ_c the channel's standard deviation
// about its mean, by which its residuals are divided so channels in m, m/s and rad weigh alike; K samples,
// C channels. "Normalised RMS residual" ρ_N = sqrt( Σ_c Σ_k ((y_ck − ŷ_c(t_k)) / σ_c)² / (K·C) ): 0 is a perfect
// fit, ≈ 1 means the series explains nothing of the channels' variation.
//
// Steps: (1) scan T over ±15 % of the guess with the linear least-squares solution at low order (exact for fixed
// T, cheap) and refine the best grid point parabolically — a plain Levenberg–Marquardt from a poor period can lock
// onto a side lobe; (2) for N = 1..maxOrder, Ceres (automatic differentiation, T and all coefficients free,
// T bounded to ±25 % of the guess) started from the previous order's period with the linear solution there.
//
// Order rule: the chosen order is the smallest N that no higher order tried beats by more than
//   max(improvement · ρ_N, rmsFloor), i.e. ρ_N − min_{M>N} ρ_M ≤ max(improvement · ρ_N, rmsFloor).
// Comparing with every higher order (not only N+1) keeps a missing harmonic (a_2 = b_2 = 0 but a_3 ≠ 0) from
// stopping the search early; the absolute floor keeps noiseless data from climbing to maxOrder on round-off.
//
// Failures (ok = false, message says why; nothing throws): malformed input; fewer than 2·periodGuess of data or
// fewer than 2·(2·maxOrder+1) samples; a Ceres failure or no convergence at the chosen order; the period at the
// ±25 % bound at any order ("period ran away"); ρ at the chosen order above maxResidual (not periodic at about
// the guessed period — a ramp or noise gives ρ ≈ 1). On a poor fit the fitted series is still filled in.
#pragma once

#include <string>
#include <vector>

namespace gaittune::cycle {

struct OrbitSamples {                         // uniformly or non-uniformly sampled, t strictly ascending
  std::vector<double> t;                      // s
  std::vector<std::string> names;             // channel names, e.g. "z_m", "vx_m_s", "roll_rad", "pitch_rad"
  std::vector<std::vector<double>> channels;  // channels[c][k] at t[k]
};

struct OrbitFitOptions {
  double periodGuess = 0;     // s, required > 0 (the caller knows roughly: mean time between events)
  int maxOrder = 8;           // highest harmonic tried, ≥ 1
  double improvement = 0.05;  // relative drop in ρ a higher order must bring to be chosen (see the order rule)
  double rmsFloor = 1e-6;     // absolute drop in ρ below which a higher order never counts as better
  double maxResidual = 0.2;   // ρ at the chosen order above this → ok = false (poor fit, not periodic)
  int maxIterations = 100;    // Ceres iterations per order
};

struct ChannelFit {
  std::string name;
  double mean = 0;           // m_c
  std::vector<double> a, b;  // a[k-1] = a_ck, b[k-1] = b_ck, k = 1..order
  double rmsResidual = 0;    // RMS of y − ŷ over the samples, channel units
  double rmsSignal = 0;      // σ_c: RMS of y − mean(y) over the samples, channel units
};

struct OrbitFit {
  bool ok = false;
  std::string message;   // why not, e.g. too few samples, did not converge, period ran away, poor fit
  double period = 0;     // T, s (at the chosen order)
  int order = 0;         // N chosen by the order rule
  int iterations = 0;    // Ceres iterations summed over all orders tried
  double seconds = 0;    // wall time of the whole fit, s
  double finalCost = 0;  // Ceres cost ½ Σ ((y − ŷ)/σ_c)² at the chosen order
  double t0 = 0;         // phase reference (first sample time), s
  std::vector<ChannelFit> channels;
  std::vector<double> rmsByOrder;  // ρ_N for each order tried, N = 1..maxOrder (fewer if the fit stopped early)
  double value(int channel, double t) const;  // the fitted series ŷ_channel(t); NaN for a bad channel index
};

OrbitFit fitOrbit(const OrbitSamples& samples, const OrbitFitOptions& options);

}  // namespace gaittune::cycle
