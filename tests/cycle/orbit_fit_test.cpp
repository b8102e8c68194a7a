// Orbit fit against synthetic periodic signals of known period and harmonics, with the estimate's error compared
// with the asymptotic least-squares covariance computed here from the analytic model (independent of Ceres).
#include "gaittune/cycle/orbit_fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <random>

namespace gaittune::cycle {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kPeriod = 0.563;  // s
constexpr int kOrder = 3;

// One channel of the generating orbit, phase reference t = 0: y = m + Σ a_k cos(2πkt/T) + b_k sin(2πkt/T).
struct Harmonics {
  std::string name;
  double mean;
  std::array<double, kOrder> a, b;
  double noise;  // standard deviation of the added Gaussian noise, channel units
};

// Gait-like magnitudes in m, m/s and rad; roll has no second harmonic; every third harmonic ≫ the noise.
const std::vector<Harmonics>& gait() {
  static const std::vector<Harmonics> h = {
      {"z_m", 0.30, {0.010, 0.020, 0.004}, {0.005, -0.008, 0.003}, 2e-4},
      {"vx_m_s", 3.6, {0.05, 0.12, -0.02}, {-0.03, 0.04, 0.03}, 2e-3},
      {"roll_rad", 0.0, {0.03, 0.0, 0.01}, {0.02, 0.0, -0.008}, 5e-4},
      {"pitch_rad", 0.02, {0.01, 0.04, 0.006}, {0.015, -0.02, -0.01}, 5e-4},
  };
  return h;
}

double truth(const Harmonics& h, double t) {
  double y = h.mean;
  for (int k = 1; k <= kOrder; ++k)
    y += h.a[k - 1] * std::cos(kTwoPi * k * t / kPeriod) + h.b[k - 1] * std::sin(kTwoPi * k * t / kPeriod);
  return y;
}

// The generating coefficients re-expressed about the phase reference t0: with θ = θ' + kδ, δ = 2π t0 / T,
// a'_k = a_k cos kδ + b_k sin kδ and b'_k = −a_k sin kδ + b_k cos kδ.
Harmonics about(const Harmonics& h, double t0) {
  Harmonics r = h;
  const double delta = kTwoPi * t0 / kPeriod;
  for (int k = 1; k <= kOrder; ++k) {
    const double c = std::cos(k * delta), s = std::sin(k * delta);
    r.a[k - 1] = h.a[k - 1] * c + h.b[k - 1] * s;
    r.b[k - 1] = -h.a[k - 1] * s + h.b[k - 1] * c;
  }
  return r;
}

std::vector<double> uniformTimes(double t0, double t1, double rate) {
  std::vector<double> t;
  for (int k = 0; t0 + k / rate <= t1 + 1e-12; ++k) t.push_back(t0 + k / rate);
  return t;
}

OrbitSamples sample(const std::vector<Harmonics>& hs, const std::vector<double>& t, bool noisy, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  OrbitSamples s;
  s.t = t;
  for (const Harmonics& h : hs) {
    s.names.push_back(h.name);
    std::vector<double> y(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) y[k] = truth(h, t[k]) + (noisy ? h.noise * unit(rng) : 0.0);
    s.channels.push_back(std::move(y));
  }
  return s;
}

double stddev(const std::vector<double>& y) {
  double m = 0, v = 0;
  for (double x : y) m += x;
  m /= y.size();
  for (double x : y) v += (x - m) * (x - m);
  return std::sqrt(v / y.size());
}

// Asymptotic covariance of the weighted least-squares estimate (weights 1/σ_c², σ_c the channel's sample standard
// deviation, as the fit uses), noise variance σ_n²: Cov = A⁻¹ B A⁻¹, A = Σ w g gᵀ, B = Σ w² σ_n² g gᵀ, with g the
// analytic gradient of the model. Parameters [T, then per channel m, a_1, b_1, …, a_3, b_3] about t0.
struct Reference {
  std::vector<Harmonics> at;  // the truth about t0
  std::vector<double> sigma;  // channel sample standard deviations
  Eigen::MatrixXd cov;
  static constexpr int kPerChannel = 2 * kOrder + 1;
  static int index(int c, int i) { return 1 + c * kPerChannel + i; }  // i: 0 mean, 2k−1 a_k, 2k b_k

  // ∂y_c/∂parameters at t (only T and channel c's entries are non-zero)
  Eigen::VectorXd gradient(int c, double t, double t0) const {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(1 + static_cast<int>(at.size()) * kPerChannel);
    const double theta = kTwoPi * (t - t0) / kPeriod;
    g(index(c, 0)) = 1.0;
    for (int k = 1; k <= kOrder; ++k) {
      g(index(c, 2 * k - 1)) = std::cos(k * theta);
      g(index(c, 2 * k)) = std::sin(k * theta);
      g(0) += k * (at[c].a[k - 1] * std::sin(k * theta) - at[c].b[k - 1] * std::cos(k * theta)) * theta / kPeriod;
    }
    return g;
  }
};

Reference reference(const OrbitSamples& s) {
  Reference r;
  const double t0 = s.t.front();
  const int C = static_cast<int>(gait().size()), P = 1 + C * Reference::kPerChannel;
  for (int c = 0; c < C; ++c) {
    r.at.push_back(about(gait()[c], t0));
    r.sigma.push_back(stddev(s.channels[c]));
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(P, P), B = Eigen::MatrixXd::Zero(P, P);
  for (int c = 0; c < C; ++c) {
    const double w = 1.0 / (r.sigma[c] * r.sigma[c]), n2 = gait()[c].noise * gait()[c].noise;
    for (double t : s.t) {
      const Eigen::VectorXd g = r.gradient(c, t, t0);
      A.noalias() += w * g * g.transpose();
      B.noalias() += w * w * n2 * g * g.transpose();
    }
  }
  const Eigen::MatrixXd Ainv = A.inverse();
  r.cov = Ainv * B * Ainv;
  return r;
}

// 1 kHz from t = 0.7 s over 2.9 s ≈ 5.15 periods, so t0 ≠ 0 and the span is not a whole number of periods.
struct Noisy {
  OrbitSamples samples;
  Reference ref;
  OrbitFit fit;
};
const Noisy& noisy() {
  static const Noisy n = [] {
    Noisy r;
    r.samples = sample(gait(), uniformTimes(0.7, 3.6, 1000.0), true, 20240611u);
    r.ref = reference(r.samples);
    OrbitFitOptions o;
    o.periodGuess = kPeriod * 1.03;
    r.fit = fitOrbit(r.samples, o);
    return r;
  }();
  return n;
}

void expectPeriodWithinNoise(const OrbitFit& fit, const Reference& ref) {
  const double sdT = std::sqrt(ref.cov(0, 0));
  EXPECT_NEAR(fit.period, kPeriod, 1e-4 * kPeriod);
  EXPECT_NEAR(fit.period, kPeriod, 5.0 * sdT) << "standard deviation expected from the noise " << sdT << " s";
}

TEST(OrbitFit, NoisyGaitRecoversPeriodCoefficientsAndOrder) {
  const Noisy& n = noisy();
  const OrbitFit& fit = n.fit;
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_EQ(fit.order, kOrder) << fit.message;
  EXPECT_DOUBLE_EQ(fit.t0, 0.7);
  expectPeriodWithinNoise(fit, n.ref);
  ASSERT_EQ(fit.channels.size(), gait().size());
  const int K = static_cast<int>(n.samples.t.size());
  double expectedRho2 = 0;
  for (std::size_t c = 0; c < gait().size(); ++c) {
    const ChannelFit& ch = fit.channels[c];
    const Harmonics& h = n.ref.at[c];
    EXPECT_EQ(ch.name, h.name);
    ASSERT_EQ(ch.a.size(), static_cast<std::size_t>(kOrder));
    ASSERT_EQ(ch.b.size(), static_cast<std::size_t>(kOrder));
    auto sd = [&](int i) { return std::sqrt(n.ref.cov(Reference::index(c, i), Reference::index(c, i))); };
    EXPECT_NEAR(ch.mean, h.mean, 5.0 * sd(0)) << h.name;
    for (int k = 1; k <= kOrder; ++k) {
      EXPECT_NEAR(ch.a[k - 1], h.a[k - 1], 5.0 * sd(2 * k - 1)) << h.name << " a_" << k;
      EXPECT_NEAR(ch.b[k - 1], h.b[k - 1], 5.0 * sd(2 * k)) << h.name << " b_" << k;
    }
    // residual RMS ≈ the noise: the sample RMS of K normal draws has relative spread 1/√(2K)
    EXPECT_NEAR(ch.rmsResidual / h.noise, 1.0, 5.0 / std::sqrt(2.0 * K)) << h.name;
    EXPECT_DOUBLE_EQ(ch.rmsSignal, n.ref.sigma[c]) << h.name;
    expectedRho2 += std::pow(h.noise / n.ref.sigma[c], 2) / gait().size();
  }
  ASSERT_EQ(fit.rmsByOrder.size(), 8u);
  EXPECT_NEAR(fit.rmsByOrder[kOrder - 1] / std::sqrt(expectedRho2), 1.0, 5.0 / std::sqrt(2.0 * K));
  // nested models, each order warm-started from the previous one: ρ never rises with the order
  for (std::size_t i = 1; i < fit.rmsByOrder.size(); ++i) EXPECT_LE(fit.rmsByOrder[i], fit.rmsByOrder[i - 1] + 1e-12);
  EXPECT_GT(fit.iterations, 0);
  EXPECT_GT(fit.seconds, 0.0);
  EXPECT_NEAR(fit.finalCost, 0.5 * K * gait().size() * std::pow(fit.rmsByOrder[kOrder - 1], 2), 1e-9 * fit.finalCost);
}

TEST(OrbitFit, ValueReproducesTheGeneratingOrbitWithinTheNoise) {
  const Noisy& n = noisy();
  ASSERT_TRUE(n.fit.ok) << n.fit.message;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> when(n.samples.t.front(), n.samples.t.back());
  for (int i = 0; i < 400; ++i) {
    const double t = when(rng);
    for (std::size_t c = 0; c < gait().size(); ++c) {
      const Eigen::VectorXd g = n.ref.gradient(static_cast<int>(c), t, n.samples.t.front());
      const double sdY = std::sqrt(g.dot(n.ref.cov * g));  // standard deviation of the fitted value at t
      const double err = n.fit.value(static_cast<int>(c), t) - truth(gait()[c], t);
      // 8σ: the error at every t is bounded by √χ² of the 29 estimated parameters, far below 8 with any likelihood
      EXPECT_LT(std::abs(err), 8.0 * sdY) << gait()[c].name << " t = " << t;
      EXPECT_LT(std::abs(err), gait()[c].noise) << gait()[c].name << " t = " << t;
    }
  }
  EXPECT_TRUE(std::isnan(n.fit.value(-1, 1.0)));
  EXPECT_TRUE(std::isnan(n.fit.value(static_cast<int>(gait().size()), 1.0)));
}

TEST(OrbitFit, NoiselessGaitIsExactAndStopsAtTheTrueOrder) {
  const OrbitSamples s = sample(gait(), uniformTimes(0.7, 3.6, 1000.0), false, 0);
  OrbitFitOptions o;
  o.periodGuess = kPeriod * 0.95;
  const OrbitFit fit = fitOrbit(s, o);
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_EQ(fit.order, kOrder);  // the absolute floor stops the climb on round-off
  EXPECT_NEAR(fit.period, kPeriod, 1e-9 * kPeriod);
  for (std::size_t c = 0; c < gait().size(); ++c) {
    const Harmonics h = about(gait()[c], 0.7);
    EXPECT_NEAR(fit.channels[c].mean, h.mean, 1e-8);
    for (int k = 1; k <= kOrder; ++k) {
      EXPECT_NEAR(fit.channels[c].a[k - 1], h.a[k - 1], 1e-8) << h.name;
      EXPECT_NEAR(fit.channels[c].b[k - 1], h.b[k - 1], 1e-8) << h.name;
    }
  }
}

// +8 % on the 5-period record; −8 % on a 20-period record at 250 Hz, whose residual-versus-period side lobes are
// only ≈ 1/(k·20) apart, so a Levenberg–Marquardt started at the guess locks onto a wrong minimum without the scan.
TEST(OrbitFit, PeriodGuessEightPercentOffConverges) {
  const Noisy& n = noisy();
  const OrbitSamples longRecord = sample(gait(), uniformTimes(0.3, 0.3 + 20.0 * kPeriod, 250.0), true, 77u);
  const Reference longRef = reference(longRecord);
  struct Case {
    const OrbitSamples* samples;
    const Reference* ref;
    double off;
  };
  for (const Case& c : {Case{&n.samples, &n.ref, 1.08}, Case{&longRecord, &longRef, 0.92}}) {
    OrbitFitOptions o;
    o.periodGuess = kPeriod * c.off;
    const OrbitFit fit = fitOrbit(*c.samples, o);
    ASSERT_TRUE(fit.ok) << "guess x" << c.off << ": " << fit.message;
    EXPECT_EQ(fit.order, kOrder) << "guess x" << c.off;
    expectPeriodWithinNoise(fit, *c.ref);
  }
}

TEST(OrbitFit, MissingHarmonicDoesNotStopTheOrderEarly) {
  std::vector<Harmonics> odd = gait();  // harmonics 1 and 3 only, in every channel
  for (Harmonics& h : odd) h.a[1] = h.b[1] = 0.0;
  const OrbitSamples s = sample(odd, uniformTimes(0.0, 2.9, 1000.0), true, 99u);
  OrbitFitOptions o;
  o.periodGuess = kPeriod;
  const OrbitFit fit = fitOrbit(s, o);
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_EQ(fit.order, kOrder);
  EXPECT_NEAR(fit.period, kPeriod, 1e-4 * kPeriod);
}

TEST(OrbitFit, NonUniformSamplingIsDeterministic) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> when(0.0, 3.0);
  std::vector<double> t(2000);
  for (double& x : t) x = when(rng);
  std::sort(t.begin(), t.end());
  const OrbitSamples s = sample(gait(), t, true, 11u);
  OrbitFitOptions o;
  o.periodGuess = kPeriod * 1.05;
  const OrbitFit a = fitOrbit(s, o), b = fitOrbit(s, o);
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_EQ(a.order, kOrder);
  EXPECT_NEAR(a.period, kPeriod, 1e-4 * kPeriod);
  EXPECT_EQ(a.period, b.period);  // bitwise
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.rmsByOrder, b.rmsByOrder);
  EXPECT_EQ(a.channels[1].a, b.channels[1].a);
}

OrbitSamples nonPeriodic(bool ramp) {
  OrbitSamples s;
  s.t = uniformTimes(0.0, 2.9, 1000.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int c = 0; c < 3; ++c) {
    s.names.push_back(std::string(1, static_cast<char>('a' + c)));  // (GCC 12 warns falsely on "c" + to_string)
    std::vector<double> y;
    for (double t : s.t) y.push_back(ramp ? (c + 1) * t + 1e-3 * unit(rng) : unit(rng));
    s.channels.push_back(std::move(y));
  }
  return s;
}

TEST(OrbitFit, RampIsNotAnOrbit) {
  OrbitFitOptions o;
  o.periodGuess = kPeriod;
  const OrbitFit fit = fitOrbit(nonPeriodic(true), o);
  EXPECT_FALSE(fit.ok);
  EXPECT_TRUE(fit.message.find("poor fit") != std::string::npos || fit.message.find("ran away") != std::string::npos)
      << fit.message;
}

TEST(OrbitFit, WhiteNoiseIsNotAnOrbit) {
  OrbitFitOptions o;
  o.periodGuess = kPeriod;
  const OrbitFit fit = fitOrbit(nonPeriodic(false), o);
  EXPECT_FALSE(fit.ok);
  EXPECT_TRUE(fit.message.find("poor fit") != std::string::npos || fit.message.find("ran away") != std::string::npos)
      << fit.message;
}

TEST(OrbitFit, TooFewSamplesOrPeriodsOrBadInputFailWithoutThrowing) {
  OrbitFitOptions o;
  o.periodGuess = kPeriod;
  OrbitFit fit;
  // 1.5 periods
  EXPECT_NO_THROW(fit = fitOrbit(sample(gait(), uniformTimes(0.0, 1.5 * kPeriod, 1000.0), true, 1u), o));
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.message.find("too few periods"), std::string::npos) << fit.message;
  // 3 periods but 12 samples, fewer than twice the 17 coefficients per channel at order 8
  EXPECT_NO_THROW(fit =
                      fitOrbit(sample(gait(), uniformTimes(0.0, 3.0 * kPeriod, 11.0 / (3.0 * kPeriod)), true, 1u), o));
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.message.find("too few samples"), std::string::npos) << fit.message;
  // mismatched lengths, no period guess, no channels, unsorted time
  OrbitSamples s = sample(gait(), uniformTimes(0.0, 3.0, 1000.0), true, 1u);
  OrbitSamples shortChannel = s;
  shortChannel.channels[2].pop_back();
  EXPECT_NO_THROW(fit = fitOrbit(shortChannel, o));
  EXPECT_FALSE(fit.ok);
  EXPECT_FALSE(fit.message.empty());
  OrbitFitOptions noGuess;
  EXPECT_NO_THROW(fit = fitOrbit(s, noGuess));
  EXPECT_FALSE(fit.ok);
  EXPECT_FALSE(fit.message.empty());
  EXPECT_NO_THROW(fit = fitOrbit(OrbitSamples{}, o));
  EXPECT_FALSE(fit.ok);
  OrbitSamples unsorted = s;
  std::swap(unsorted.t[10], unsorted.t[11]);
  EXPECT_NO_THROW(fit = fitOrbit(unsorted, o));
  EXPECT_FALSE(fit.ok);
  EXPECT_TRUE(std::isnan(fit.value(0, 1.0)));
}

}  // namespace
}  // namespace gaittune::cycle
