// The cycle verdict for people: a plain first line that says whether the trot is a stable cycle, what
// that means for the robot and what to try, with no "nan"; and the multiplier plot scaled so that the unit circle
// and every multiplier are on the picture.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>
#include <string>

#include "gaittune/cycle/cycle_analysis.hpp"
#include "gaittune/io/files.hpp"
#include "support/temp_dir.hpp"

namespace gaittune::cycle {
namespace {

CycleAnalysis withMultipliers(std::initializer_list<std::complex<double>> values) {
  CycleAnalysis a;
  a.cycle = true;
  for (const auto& v : values) a.floquet.multipliers.push_back({v, std::abs(v), {{"vx", 1.0}}});
  a.floquet.ok = true;
  a.floquet.maxMagnitude = a.floquet.multipliers.empty() ? 0 : a.floquet.multipliers.front().magnitude;
  return a;
}

TEST(CycleVerdict, StableSaysHowFastAPushDiesOut) {
  CycleAnalysis a = withMultipliers({{0.5, 0.3}, {0.5, -0.3}, {0.2, 0}});
  a.stable = true;
  a.decayRateMeasured = 0.58;
  const std::string s = plainVerdict(a);
  EXPECT_EQ(s,
            "stable: a push that changes the stride dies out by a factor 0.58 per stride (half of it is gone "
            "after 2 strides)");
  // Without a measured decay the largest multiplier predicts it; no NaN is ever printed.
  a.decayRateMeasured = NAN;
  const std::string p = plainVerdict(a);
  EXPECT_EQ(p.rfind("stable: a push that changes the stride dies out by a factor 0.583 per stride", 0), 0u) << p;
  EXPECT_EQ(p.find("nan"), std::string::npos) << p;
}

TEST(CycleVerdict, UnstableSaysTheTrotDoesNotFallButNeverRepeatsAndWhatToTry) {
  CycleAnalysis a = withMultipliers({{-1.2, 1.315}, {-1.2, -1.315}, {0.4, 0}});
  a.stable = false;
  const std::string s = plainVerdict(a);
  EXPECT_EQ(s.rfind("not a stable cycle: the trot does not fall, but its strides never repeat (a small change of a "
                    "stride grows by a factor 1.78 per stride); try ",
                    0),
            0u)
      << s;
  EXPECT_NE(s.find("lower speed"), std::string::npos) << s;
  EXPECT_NE(s.find("--budget"), std::string::npos) << s;
  EXPECT_EQ(s.find('\n'), std::string::npos) << "one line";
  // A stride that fails from the fixed point is no "does not fall".
  a.reproduceFailure = "the trot fell (torso low) at t = 3.2 s";
  EXPECT_EQ(plainVerdict(a).rfind("not a stable cycle: a stride fails (the trot fell", 0), 0u) << plainVerdict(a);
}

TEST(CycleVerdict, NoCycleSaysWhyWithoutRepeatingItself) {
  CycleAnalysis a;
  a.verdict = "no stable cycle: the trot fell (roll) at t = 2.5 s during the settling run";
  const std::string s = plainVerdict(a);
  EXPECT_EQ(s.rfind("not a stable cycle: the trot fell (roll) at t = 2.5 s during the settling run; try ", 0), 0u) << s;
}

// The xrange of the multiplier plot's gnuplot script: "set xrange [-h:h]".
double plotHalfWidth(const std::string& script) {
  std::istringstream in(io::readFile(script));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("set xrange [", 0) == 0) return std::stod(line.substr(line.find(':') + 1));
  return NAN;
}

TEST(CycleVerdict, MultiplierPlotShowsTheUnitCircleAndEveryMultiplier) {
  // The case: an unstable pair at |lambda| = 1.78 was off the fixed +-1.2 picture.
  const std::string d = gaittune::testing::uniqueTempDir("cycle_plot");
  CycleAnalysis a = withMultipliers({{-1.2, 1.315}, {-1.2, -1.315}, {0.4, 0}});
  a.names = {"vx", "vz", "z"};
  a.scale = Eigen::VectorXd::Ones(3);
  a.floquet.J = Eigen::MatrixXd::Identity(3, 3);
  writeCycleOutputs(a, d, true);
  const double h = plotHalfWidth(d + "/multipliers.png.gnuplot");
  for (const auto& m : a.floquet.multipliers) {
    EXPECT_GT(h, std::abs(m.value.real())) << "Re in view";
    EXPECT_GT(h, std::abs(m.value.imag())) << "Im in view";
  }
  EXPECT_NEAR(h, 1.1 * 1.78, 0.01);
  EXPECT_NE(io::readFile(d + "/multipliers.png.gnuplot").find("set key outside"), std::string::npos)
      << "the legend off the points";
  // Small multipliers: the unit circle still whole, with a margin.
  EXPECT_EQ(multiplierPlotHalfWidth(withMultipliers({{0.3, 0}}).floquet), 1.2);
  EXPECT_EQ(multiplierPlotHalfWidth(withMultipliers({{0, 3}}).floquet), 1.1 * 3);
}

}  // namespace
}  // namespace gaittune::cycle
