// The robustness analysis (tune/robustness.hpp) on the hand-set trot (problems/params/hand.yaml, osc-closed,
// 1.5 m/s, the configuration that trots in tests/control): per scenario kind a tiny disturbance survives and a
// huge one falls, simulated from problem-file scenarios written here (not through the analysis' own scenario
// builder); the bisection's reported limit is bracketed by a survived probe below and a fallen one above,
// re-simulated the same independent way; the result does not depend on the thread count.
#include "gaittune/tune/robustness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/tune/evaluate.hpp"
#include "tune_test_support.hpp"

namespace gaittune::tune {
namespace {

using namespace gaittune::tune::testing;

constexpr double kWarmup = 2, kAfter = 2;  // s: short runs (CI), long enough to fall after a push

// The tiny problem turned into one run of the hand-set trot at 1.5 m/s, warm-up + kAfter seconds, with `extra`
// scenario lines (problem-file syntax, problems/README.md).
std::string problemText(const std::string& extra = "") {
  char d[64], w[64];
  std::snprintf(d, sizeof d, "duration_s: %.17g", kWarmup + kAfter);
  std::snprintf(w, sizeof w, "warmup_s: %.17g", kWarmup);
  return tinyProblemText({{"speed_m_s: 1.0", "speed_m_s: 1.5"},
                          {"duration_s: 1.5", d},
                          {"warmup_s: 0.5", w},
                          {"    perturb_seeds: [0, 1]\n", "    perturb_seeds: [0]\n" + extra}});
}

const ControllerParams& hand() {
  static const ControllerParams p = ControllerParams::load(kSrc + "/problems/params/hand.yaml");
  return p;
}

// Whether the hand-set trot falls in the scenario with these extra lines.
bool falls(const std::string& extra) {
  const Problem p = parseProblem(problemText(extra), "/tmp/robustness_test.yaml");
  const Evaluator ev(p, 0, 1);
  return ev.runOne(hand(), ev.runs().at(0)).summary.fell;
}

std::string push(double fx, double fy) {
  char b[160];
  std::snprintf(b, sizeof b, "    pushes:\n      - {time_s: %.17g, duration_s: 0.1, force_n: [%.17g, %.17g, 0]}\n",
                kWarmup, fx, fy);
  return b;
}
std::string line(const std::string& key, double v, const std::string& prefix = "") {
  char b[96];
  std::snprintf(b, sizeof b, "    %s: %s%.17g\n", key.c_str(), prefix.c_str(), v);
  return b;
}
std::string slope(double rad) { return line("terrain", rad, "slope:"); }
std::string noise(double h) {
  char b[96];
  std::snprintf(b, sizeof b, "    terrain: noise:%.17g:0.3:1\n", h);
  return b;
}

TEST(RobustnessScenarios, TheNominalTrotSurvives) { EXPECT_FALSE(falls("")); }

TEST(RobustnessScenarios, LateralPush) {
  EXPECT_FALSE(falls(push(0, 20)));
  EXPECT_TRUE(falls(push(0, 3000)));
  EXPECT_TRUE(falls(push(0, -3000)));
}

TEST(RobustnessScenarios, ForeAftPush) {
  EXPECT_FALSE(falls(push(20, 0)));
  EXPECT_TRUE(falls(push(3000, 0)));
  EXPECT_TRUE(falls(push(-3000, 0)));
}

TEST(RobustnessScenarios, MassScale) {
  EXPECT_FALSE(falls(line("mass_scale", 1.02)));
  EXPECT_FALSE(falls(line("mass_scale", 0.98)));
  EXPECT_TRUE(falls(line("mass_scale", 2)));
}

// A lighter robot is simulated lighter: over a run the feet carry its weight, so the mean summed vertical ground
// force is the scaled mass's weight (the controller keeps the nominal model; both runs trot to the end); a small
// change survives.
TEST(RobustnessScenarios, LighterIsSimulatedLighter) {
  EXPECT_FALSE(falls(line("mass_scale", 0.98)));
  auto meanGrfZ = [&](double m) {
    const Problem p = parseProblem(problemText(line("mass_scale", m)), "/tmp/robustness_test.yaml");
    const Evaluator ev(p, 0, 1);
    sim::Trajectory t;
    ev.runOne(hand(), ev.runs().at(0), &t);
    double sum = 0;
    int n = 0;
    for (int r = t.rows() / 2; r < t.rows(); ++r, ++n)
      for (const char* f : {"lf", "rf", "lh", "rh"}) sum += t.at(r, t.column(std::string(f) + "_foot_grf_z_n"));
    return sum / n / (p.robot->model.totalMass() * 9.81);
  };
  EXPECT_NEAR(meanGrfZ(1.0), 1.0, 0.05);
  EXPECT_NEAR(meanGrfZ(0.5), 0.5, 0.05);
}

// On ice from the start (a tenth of the friction) the trot falls within the run; a small change survives.
TEST(RobustnessScenarios, Friction) {
  EXPECT_FALSE(falls(line("friction_scale", 0.98)));
  EXPECT_TRUE(falls(line("friction_scale", 0.1)));
}

TEST(RobustnessScenarios, Slopes) {
  EXPECT_FALSE(falls(slope(0.005)));
  EXPECT_FALSE(falls(slope(-0.005)));
  EXPECT_TRUE(falls(slope(0.5)));
  EXPECT_TRUE(falls(slope(-0.5)));
}

TEST(RobustnessScenarios, RoughGround) {
  EXPECT_FALSE(falls(noise(0.002)));
  EXPECT_TRUE(falls(noise(0.2)));
}

RobustnessOptions quickOptions(std::vector<DisturbanceKind> kinds, int threads) {
  RobustnessOptions o;
  o.kinds = std::move(kinds);
  o.duration = kAfter;
  o.tolerance = 0.2;
  o.threads = threads;
  return o;
}

// The scenario lines of a probe of `kind` at `value`, written independently of robustnessProbeScenario.
std::string probeLines(DisturbanceKind kind, double value) {
  switch (kind) {
    case DisturbanceKind::LateralPush:
      return push(0, value);
    case DisturbanceKind::ForeAftPush:
      return push(value, 0);
    case DisturbanceKind::Heavier:
    case DisturbanceKind::Lighter:
      return line("mass_scale", value);
    case DisturbanceKind::Friction:
      return line("friction_scale", value);
    case DisturbanceKind::Uphill:
      return slope(value);
    case DisturbanceKind::Downhill:
      return slope(-value);
    case DisturbanceKind::Rough:
      return noise(value);
  }
  return "";
}

TEST(Robustness, EachLimitIsBracketedBySurvivedAndFallenProbesAndIndependentOfThreads) {
  const Problem p = parseProblem(problemText(), "/tmp/robustness_test.yaml");
  const Scenario nominal = robustnessNominal(p);
  ASSERT_EQ(nominal.warmup, kWarmup);
  ASSERT_EQ(nominal.speed, 1.5);
  const std::vector<DisturbanceKind> kinds{DisturbanceKind::Uphill, DisturbanceKind::Rough, DisturbanceKind::Downhill};
  int finished = 0;
  const RobustnessSummary a =
      analyseRobustness(p, hand(), nominal, quickOptions(kinds, 2), [&](const RobustnessKindResult&) { ++finished; });
  ASSERT_FALSE(a.nominalFell);
  EXPECT_EQ(finished, 3) << "progress once per kind";
  ASSERT_EQ(a.kinds.size(), 3u);
  for (const RobustnessKindResult& k : a.kinds) {
    SCOPED_TRACE(k.axis.name);
    for (const RobustnessSide& s : k.sides) {
      ASSERT_FALSE(s.atMax) << "the maxima are far beyond what this trot survives";
      // Every probe at or below the limit's distance that the bracket claims: lo survived, hi fell.
      const double dLo = std::abs(s.bracketLo - k.axis.nominal), dHi = std::abs(s.bracketHi - k.axis.nominal);
      EXPECT_LT(dLo, dHi);
      EXPECT_LE(dHi - dLo, 0.2 * dHi + k.axis.maxDistance / 1024 + 1e-12) << "tolerance reached";
      EXPECT_EQ(s.limit, s.bracketLo);
      bool sawLo = dLo == 0, sawHi = false;
      for (const RobustnessProbe& pr : s.probes) {
        if (pr.value == s.bracketLo) sawLo = sawLo || pr.survived;
        if (pr.value == s.bracketHi) sawHi = sawHi || !pr.survived;
      }
      EXPECT_TRUE(sawLo && sawHi) << "both ends of the bracket were probed with that outcome";
      // Re-simulated from problem-file scenarios: the limit survives, the fallen end falls.
      EXPECT_FALSE(falls(probeLines(k.axis.kind, s.bracketLo))) << "at " << s.bracketLo;
      EXPECT_TRUE(falls(probeLines(k.axis.kind, s.bracketHi))) << "at " << s.bracketHi;
    }
  }
  // (The two-sided pushes are not in this list: with the contact-point stance model this trot survives a 2000 N
  // push on one side for the 2 s that follow it here, so no bracket; tests/cli covers a push's report.)
  const RobustnessKindResult& lat = a.kinds[0];

  // One thread: the same probes, bit for bit.
  const RobustnessSummary b = analyseRobustness(p, hand(), nominal, quickOptions({DisturbanceKind::Uphill}, 1));
  ASSERT_EQ(b.kinds.size(), 1u);
  ASSERT_EQ(b.kinds[0].sides.size(), lat.sides.size());
  for (size_t s = 0; s < lat.sides.size(); ++s) {
    ASSERT_EQ(b.kinds[0].sides[s].probes.size(), lat.sides[s].probes.size());
    for (size_t i = 0; i < lat.sides[s].probes.size(); ++i) {
      EXPECT_EQ(b.kinds[0].sides[s].probes[i].value, lat.sides[s].probes[i].value);
      EXPECT_EQ(b.kinds[0].sides[s].probes[i].survived, lat.sides[s].probes[i].survived);
      const double fa = b.kinds[0].sides[s].probes[i].fellAt, fb = lat.sides[s].probes[i].fellAt;
      EXPECT_TRUE(fa == fb || (std::isnan(fa) && std::isnan(fb))) << fa << " vs " << fb;
    }
  }
}

TEST(Robustness, ANominalThatFallsIsReportedAndNothingIsBracketed) {
  // The trot on ice from the start: the nominal of this problem falls.
  const Problem p = parseProblem(problemText(line("friction_scale", 0.1)), "/tmp/robustness_test.yaml");
  Scenario nominal = p.scenarios.at(0);  // keeps the friction: a nominal that falls
  const RobustnessSummary s = analyseRobustness(p, hand(), nominal, quickOptions({DisturbanceKind::Heavier}, 1));
  EXPECT_TRUE(s.nominalFell);
  EXPECT_FALSE(s.nominal.survived);
  EXPECT_TRUE(s.kinds.at(0).sides.at(0).probes.empty());
  EXPECT_EQ(s.runs, 1);
}

TEST(Robustness, KindNamesAndBadOptions) {
  for (const auto& a : disturbanceAxes()) EXPECT_EQ(disturbanceKindFromName(a.name), a.kind);
  EXPECT_THROW(disturbanceKindFromName("sideways"), InputError);
  const Problem p = parseProblem(problemText(), "/tmp/robustness_test.yaml");
  RobustnessOptions o = quickOptions({DisturbanceKind::Heavier}, 1);
  o.duration = -1;
  EXPECT_THROW(analyseRobustness(p, hand(), robustnessNominal(p), o), InputError);
  o.duration = 1;
  o.tolerance = NAN;
  EXPECT_THROW(analyseRobustness(p, hand(), robustnessNominal(p), o), InputError);
}

}  // namespace
// docs/robustness.md's axis table and README's command table name each kind's unit, nominal and maximum (2000 N
// pushes in both directions, 2x / 0.5x mass, friction 0.1, 0.5 rad slopes, 0.2 m rough ground; the reference robot's)
// and the defaults
// (6 s after the warm-up, 5 % tolerance, pushes of 0.1 s, seed 0): the table in the code must say the same.
TEST(Robustness, AxesAndDefaultsAreTheDocumentedOnes) {
  struct Row {
    const char* name;
    const char* unit;
    double nominal, extreme;  // the magnitude at the maximum distance
    size_t sides;
  };
  const std::vector<Row> doc{{"lateral_push", "N", 0, 2000, 2},
                             {"fore_aft_push", "N", 0, 2000, 2},
                             {"heavier", "mass scale", 1, 2, 1},
                             {"lighter", "mass scale", 1, 0.5, 1},
                             {"friction", "friction scale", 1, 0.1, 1},
                             {"uphill", "rad", 0, 0.5, 1},
                             {"downhill", "rad", 0, 0.5, 1},
                             {"rough", "m", 0, 0.2, 1}};
  const auto& axes = disturbanceAxes();
  ASSERT_EQ(axes.size(), doc.size());
  for (size_t k = 0; k < doc.size(); ++k) {
    SCOPED_TRACE(doc[k].name);
    EXPECT_STREQ(axes[k].name, doc[k].name);
    EXPECT_STREQ(axes[k].unit, doc[k].unit);
    EXPECT_EQ(axes[k].nominal, doc[k].nominal);
    EXPECT_NEAR(std::abs(doc[k].extreme - doc[k].nominal), axes[k].maxDistance, 1e-12);
    EXPECT_EQ(axes[k].sides.size(), doc[k].sides);
  }
  const RobustnessOptions o;
  EXPECT_EQ(o.duration, 6);
  EXPECT_EQ(o.tolerance, 0.05);
  EXPECT_EQ(o.pushDuration, 0.1);
  EXPECT_EQ(o.roughWavelength, 0.3);
  EXPECT_EQ(o.seeds, (std::vector<std::uint64_t>{0}));
}

}  // namespace gaittune::tune
