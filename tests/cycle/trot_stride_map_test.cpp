// The trot's stride map on the quadruped: the mirror is an involution that maps the gait to itself, the map is
// deterministic, a settled trot has a fixed point whose local multipliers (the Jacobian does not depend on the
// step) predict the growth or decay of a small perturbation, and a falling parameter set has no cycle.
#include "gaittune/cycle/trot_stride_map.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gaittune/control/trot_controller.hpp"
#include "gaittune/cycle/cycle_analysis.hpp"
#include "gaittune/cycle/fixed_point.hpp"
#include "gaittune/cycle/quick_scorer.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/robot.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "support/robots.hpp"

using namespace gaittune;
using namespace gaittune::cycle;

namespace {
const Robot& robot() { return gaittune::testing::builtinRobot(); }
ControllerParams params(const char* file) {
  return ControllerParams::load(std::string(GAITTUNE_SOURCE_DIR) + "/problems/params/" + file);
}
// The tuning's quick analysis (8 s settling) of a parameter file at 1.5 m/s, osc-closed.
CycleAnalysisOptions quickOptions() {
  CycleAnalysisOptions o;
  o.quick = true;
  o.trot.settleTime = 8;
  return o;
}
CycleAnalysis quickAnalysis(const char* file, const CycleAnalysisOptions& o) {
  return analyseTrotCycle(robot().model, robot().config, params(file), StanceMode::OscClosed, 1.5, o);
}
// osc-closed at the paper's 3.6 m/s.
CycleAnalysis at36(const ControllerParams& p, const CycleAnalysisOptions& o) {
  return analyseTrotCycle(robot().model, robot().config, p, StanceMode::OscClosed, 3.6, o);
}
// The full analysis without the orbit fit, decayStrides strides per perturbed start.
CycleAnalysisOptions fullOptions(int decayStrides) {
  CycleAnalysisOptions o;
  o.orbit = false;
  o.decayStrides = decayStrides;
  return o;
}
// A 30 s osc-closed trot at 3.6 m/s from the start state; scored after the summary's default 5 s.
sim::SimulateSummary run30(const ControllerParams& p) {
  sim::Simulation s(robot().model, robot().config);
  TrotController c(robot().model, robot().config, p, StanceMode::OscClosed, 3.6);
  sim::startRun(s, c, sim::startState(s, sim::StartOptions{}));
  sim::SimulateOptions opt;
  opt.duration = 30;
  opt.commandedSpeed = 3.6;
  return sim::simulate(s, c, opt, nullptr);
}
}  // namespace

TEST(TrotStrideMap, MirrorIsAnInvolutionAndFlipsLateralCoordinates) {
  const TrotStrideMap map(robot().model, robot().config, params("hand.yaml"), StanceMode::OscClosed, 1.5);
  const Eigen::VectorXd x = map.reference();
  const Eigen::VectorXd m = map.mirror(x);
  EXPECT_LT((map.mirror(m) - x).cwiseAbs().maxCoeff(), 1e-12);
  const auto names = map.names();
  auto at = [&](const std::string& n) {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    ADD_FAILURE() << "no coordinate " << n;
    return 0;
  };
  EXPECT_EQ(m[at("z_m")], x[at("z_m")]);
  EXPECT_EQ(m[at("roll_rad")], -x[at("roll_rad")]);
  EXPECT_EQ(m[at("pitch_rad")], x[at("pitch_rad")]);
  EXPECT_EQ(m[at("vy_m_s")], -x[at("vy_m_s")]);
  EXPECT_EQ(m[at("q.lf_abad")], -x[at("q.rf_abad")]);
  EXPECT_EQ(m[at("q.lf_hip")], x[at("q.rf_hip")]);
  EXPECT_EQ(m[at("q.lh_knee")], x[at("q.rh_knee")]);
  EXPECT_EQ(m[at("ctrl.lf.a0_rad")], -x[at("ctrl.rf.a0_rad")]);
  EXPECT_EQ(m[at("ctrl.lf.phi0_rad")], x[at("ctrl.rf.phi0_rad")]);
  EXPECT_EQ(m[at("phase.pair0.liftoff_age_s")], x[at("phase.pair1.liftoff_age_s")]);
  // The settled trot is left-right symmetric to within the map's scatter: P(x) (already mirrored) ~ x.
  const StrideStep s = map.apply(x);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_LT((s.x - x).cwiseQuotient(map.scale()).norm(), 10.0);
  EXPECT_GT(s.duration, 0.1);
  EXPECT_LT(s.duration, 0.6);
  // Deterministic.
  const StrideStep s2 = map.apply(x);
  EXPECT_EQ((s2.x - s.x).cwiseAbs().maxCoeff(), 0.0);
}

// The Jacobian's columns on threads (each stride in a world of its own): the same bits as on one thread, and as
// the one world reused stride after stride before (the cycle.json of two trots compared leaf
// by leaf when the change was made).
TEST(TrotStrideMap, JacobianOnThreadsIsTheSameBitsAsOnOneThread) {
  const TrotStrideMap map(robot().model, robot().config, params("hand.yaml"), StanceMode::OscClosed, 1.5);
  auto jacobian = [&](int threads) {
    Eigen::MatrixXd J;
    std::string why;
    tbb::task_arena arena(threads);
    EXPECT_TRUE(arena.execute([&] { return mapJacobian(map, map.reference(), 1e-3, J, &why); })) << why;
    return J;
  };
  const Eigen::MatrixXd one = jacobian(1), two = jacobian(2);
  ASSERT_EQ(one.rows(), map.dimension());
  ASSERT_EQ(two.rows(), map.dimension());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), sizeof(double) * one.size()), 0);
  // And apply itself is history-free: the reference's stride is the same bits before and after the Jacobian.
  const StrideStep a = map.apply(map.reference());
  jacobian(2);
  const StrideStep b = map.apply(map.reference());
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), sizeof(double) * a.x.size()), 0);
}

// The settled speed a steady turn reports is its forward speed in the heading frame: after 7-8 s of a 0.5 rad/s
// turn the torso faces about backwards, where the world x velocity is near minus the forward speed.
TEST(TrotStrideMap, ASteadyTurnsSettledSpeedIsItsForwardSpeed) {
  TrotCycleOptions o;
  o.yawRate = 0.5;
  o.settleTime = 8;
  const TrotStrideMap m(robot().model, robot().config, params("hand.yaml"), StanceMode::OscClosed, 1.5, o);
  EXPECT_NEAR(m.settledSpeed(), 1.5, 0.3);
}

TEST(TrotStrideMap, FallingParametersHaveNoCycle) {
  EXPECT_THROW(TrotStrideMap(robot().model, robot().config, params("hand.yaml"), StanceMode::OscClosed, 3.6), NoCycle);
  const CycleAnalysis a = at36(params("hand.yaml"), CycleAnalysisOptions{});
  EXPECT_FALSE(a.cycle);
  EXPECT_FALSE(a.stable);
  EXPECT_NE(a.verdict.find("no stable cycle"), std::string::npos) << a.verdict;
  EXPECT_TRUE(a.toJson()["max_multiplier_magnitude"].is_null());
}

// The tuning's scorer keys its cache by the whole held command: a turn at the same forward speed is another cycle,
// asked again it is the cached one (these parameters fall at 3.6 m/s, so both are NaN, quickly).
TEST(QuickCycleScorer, CachesEachHeldCommandApart) {
  const QuickCycleScorer score(std::make_shared<const Robot>(robot()), StanceMode::OscClosed);
  const ControllerParams p = params("hand.yaml");
  EXPECT_TRUE(std::isnan(score(p, {3.6, 0, 0})));
  EXPECT_EQ(score.cached(), 1u);
  EXPECT_TRUE(std::isnan(score(p, {3.6, 0, 0.3})));
  EXPECT_TRUE(std::isnan(score(p, {3.6, 0.2, 0})));
  EXPECT_EQ(score.cached(), 3u);
  EXPECT_TRUE(std::isnan(score(p, {3.6, 0, 0.3})));
  EXPECT_EQ(score.cached(), 3u);
}

// A trot without flight (the second quadruped, 30 kg on 0.5 m legs, on the scaled defaults at 0.5 m/s: a Froude
// number of 0.05, where its pairs' stances meet) has no top of flight; the stride map cuts it at the torso's apex
// in the landed pair's stance instead. The section is that apex (no height above it from the touchdown on, with the
// landed pair on the ground), Ceres finds the fixed point, and a small perturbation grows at the rate its
// multipliers predict (these gains, not tuned for this robot, make an unstable cycle: period doubling). A flying
// trot (the built-in robot's defaults at 1.5 m/s) keeps the flight section.
TEST(TrotCycle, AWalkingTrotIsCutAtItsApexInStanceAndGrowsAsItsMultipliersPredict) {
  EXPECT_FALSE(
      TrotStrideMap(robot().model, robot().config, params("hand.yaml"), StanceMode::OscClosed, 1.5).stanceSection());
  const Robot& qb = gaittune::testing::secondRobot();
  const RobotScale sc = robotScale(qb);
  const ControllerParams p = ControllerParams{}.scaledTo(sc.mass, sc.length, sc.height);
  const TrotStrideMap map(qb.model, qb.config, p, StanceMode::OscClosed, 0.5);
  ASSERT_TRUE(map.stanceSection());
  std::vector<StrideSample> record;
  const StrideStep step = map.apply(map.reference(), &record);
  ASSERT_TRUE(step.ok) << step.message;
  size_t landed = 0;  // the first sample with pair 0 (lf, rh) on the ground
  while (landed < record.size() && !(record[landed].contact[0] && record[landed].contact[3])) ++landed;
  ASSERT_LT(landed, record.size());
  EXPECT_TRUE(record.back().contact[0] && record.back().contact[3]);
  for (size_t k = landed; k < record.size(); ++k) EXPECT_LE(record[k].state.q[2], step.x[0] + 1e-5) << k;

  const CycleAnalysis a = analyseTrotCycle(qb.model, qb.config, p, StanceMode::OscClosed, 0.5, fullOptions(12));
  ASSERT_TRUE(a.cycle) << a.verdict;
  EXPECT_TRUE(a.stanceSection);
  EXPECT_LT(a.fixedPoint.residualScaledMax, 1e-6) << a.fixedPoint.ceresSummary;
  EXPECT_GT(a.floquet.maxMagnitude, 1.0) << a.verdict;
  ASSERT_TRUE(std::isfinite(a.decayRateMeasured)) << a.verdict;
  EXPECT_GT(a.decayRateMeasured, 1.0);
  EXPECT_NEAR(a.decayRateMeasured, a.decayRatePredicted, 0.1 * a.decayRatePredicted);
}

// The controller's defaults (hand.yaml) at 1.5 m/s: a stable limit cycle. The stride map is smooth (the Jacobian
// does not change when its step shrinks tenfold), Ceres reaches the fixed point, 20 strides from it stay within the
// linear bound of its residual, and a small perturbation decays at the rate the multipliers predict (a simulated
// measurement, independent of the Jacobian).
TEST(TrotCycle, TheDefaultTrotIsAStableLimitCycleThatDecaysAsItsMultipliersPredict) {
  CycleAnalysisOptions o;
  o.decayStrides = 12;
  // No orbit fit: with the contact-point stance model a free run is not periodic enough for the fit's acceptance;
  // the fit itself is tested on synthetic gaits (orbit_fit_test.cpp).
  o.orbit = false;
  const CycleAnalysis a =
      analyseTrotCycle(robot().model, robot().config, params("hand.yaml"), StanceMode::OscClosed, 1.5, o);
  ASSERT_TRUE(a.cycle) << a.verdict;
  EXPECT_LT(a.fixedPoint.residualScaledMax, 1e-6) << a.fixedPoint.ceresSummary;
  EXPECT_LT(a.fixedPoint.residualScaledMax, a.fixedPoint.residualScaledMaxInitial);
  ASSERT_TRUE(a.stepChecked);
  EXPECT_LT(a.stepRelativeDifference, 0.05);
  EXPECT_NEAR(a.maxMagnitudeStepOver10, a.floquet.maxMagnitude, 0.05 * a.floquet.maxMagnitude);
  EXPECT_TRUE(a.stable) << a.verdict;
  EXPECT_EQ(a.stable, a.floquet.maxMagnitude < 1);
  EXPECT_TRUE(a.reproduces) << a.verdict;
  EXPECT_EQ(static_cast<int>(a.reproduce.size()), o.reproduceStrides);
  EXPECT_EQ(a.verdict.find("no stable cycle"), std::string::npos) << a.verdict;
  ASSERT_GE(a.decay.size(), 6u);
  ASSERT_TRUE(std::isfinite(a.decayRateMeasured)) << a.verdict;
  EXPECT_LT(a.decayRateMeasured, 1.0);
  EXPECT_NEAR(a.decayRateMeasured, a.decayRatePredicted, 0.1 * a.decayRatePredicted);
}

// The tuning's scorer skips the multipliers where its score does not use them (iterates not converging: the
// defaults asked for 2 m/s, above the speed they were set for): the score is the same bits with and without them,
// and a converging trot (the tuned 3.6 m/s one) still gets its multipliers.
TEST(TrotCycle, TheQuickScoreSkipsTheMultipliersOnlyWhereTheScoreDoesNotUseThem) {
  CycleAnalysisOptions skip = quickOptions();
  skip.quickMultipliersWhenNotConverging = false;
  auto at2 = [](const CycleAnalysisOptions& o) {
    return analyseTrotCycle(robot().model, robot().config, params("hand.yaml"), StanceMode::OscClosed, 2.0, o);
  };
  const CycleAnalysis full = at2(quickOptions()), skipped = at2(skip);
  ASSERT_TRUE(full.cycle && skipped.cycle) << skipped.verdict;
  ASSERT_FALSE(full.converging) << full.verdict;
  EXPECT_TRUE(full.floquet.ok);
  EXPECT_FALSE(skipped.floquet.ok) << "no Jacobian";
  EXPECT_EQ(std::memcmp(&full.cycleScore, &skipped.cycleScore, sizeof(double)), 0)
      << full.cycleScore << " vs " << skipped.cycleScore;
  EXPECT_FALSE(skipped.stable);
  const CycleAnalysis converging = at36(params("trot-3.6.yaml"), skip);
  ASSERT_TRUE(converging.converging) << converging.verdict;
  EXPECT_TRUE(converging.floquet.ok);
  EXPECT_TRUE(converging.stable);
  EXPECT_EQ(converging.cycleScore, converging.floquet.maxMagnitude);
}

// The shipped 3.6 m/s trot (the best of problems/trot-3.6.yaml): the quick analysis (the tuning's) converges onto a
// cycle at the command within 0.05 m/s, so a search scored by it sees it as stable; the full analysis finds the fixed
// point, which reproduces, and a perturbation decays per stride at the rate the multipliers predict.
TEST(TrotCycle, TheTunedThreePointSixTrotRunsAtTheCommandAndDecaysAsItsMultipliersPredict) {
  const ControllerParams p = params("trot-3.6.yaml");
  const CycleAnalysis q = at36(p, quickOptions());
  ASSERT_TRUE(q.cycle) << q.verdict;
  EXPECT_TRUE(q.converging) << q.verdict;
  EXPECT_LT(q.cycleScore, 1.0);
  EXPECT_NEAR(q.settledSpeed, 3.6, 0.05);
  const CycleAnalysis a = at36(p, fullOptions(8));
  ASSERT_TRUE(a.cycle) << a.verdict;
  EXPECT_TRUE(a.stable) << a.verdict;
  EXPECT_TRUE(a.reproduces) << a.verdict;
  EXPECT_LT(a.floquet.maxMagnitude, 1.0);
  ASSERT_TRUE(std::isfinite(a.decayRateMeasured)) << a.verdict;
  EXPECT_LT(a.decayRateMeasured, 1.0);
  EXPECT_NEAR(a.decayRateMeasured, a.decayRatePredicted, 0.1 * a.decayRatePredicted);
  EXPECT_NEAR(a.settledSpeed, 3.6, 0.05);
}

// The same trot over 30 s from the start state: at the command, its stance tracking roll and pitch within the
// paper's 0.1 deg (Fig. 9) over the summary's scored window (after 5 s).
TEST(TrotCycle, TheTunedThreePointSixTrotTracksWithinTheFigureNineTracking) {
  const sim::SimulateSummary t = run30(params("trot-3.6.yaml"));
  ASSERT_FALSE(t.fell) << t.fallReason;
  EXPECT_NEAR(t.meanSpeedX, 3.6, 0.05);
  EXPECT_LT(t.stanceRollErrRmsDeg, 0.1);
  EXPECT_LT(t.stancePitchErrRmsDeg, 0.1);
}

// The quick analysis (8 s settling, as the tuning) of the defaults asked for 2 m/s: their strides wander in a band,
// so they neither reach the tolerance nor contract between the first and the last window, and the score is the band
// formula of the last window's rho, above 1 whatever the local multiplier at the last iterate. (If the defaults ever
// converge at 2 m/s, this test needs another wandering parameter set: it guards that a non-converging trot cannot
// score < 1.)
TEST(TrotCycle, TheQuickScoreOfAWanderingTrotIsAboveOne) {
  const CycleAnalysisOptions o = quickOptions();
  const ControllerParams p = params("hand.yaml");
  const CycleAnalysis a = analyseTrotCycle(robot().model, robot().config, p, StanceMode::OscClosed, 2.0, o);
  ASSERT_TRUE(a.cycle) << a.verdict;
  EXPECT_EQ(a.settledStrides, o.convergenceStrides);
  EXPECT_EQ(a.convergenceWindow, o.convergenceWindow);
  ASSERT_GT(a.settledRho, o.periodicTolerance) << "the trot converged: " << a.verdict;
  const double half = std::sqrt(o.contraction);
  ASSERT_FALSE(a.settledRhoMid <= half * a.settledRhoFirst && a.settledRho <= half * a.settledRhoMid)
      << "the trot contracts: " << a.verdict;
  EXPECT_FALSE(a.converging);
  EXPECT_FALSE(a.stable);
  EXPECT_GT(a.cycleScore, 1.0);
  EXPECT_NEAR(a.cycleScore, 1 + 0.25 * std::log10(1 + a.settledRho / 0.01), 1e-12);
  // The multipliers are those of the last iterate, which is where the reported fixed_point.x is.
  EXPECT_TRUE(std::isfinite(a.floquet.maxMagnitude));
  const StrideStep st =
      TrotStrideMap(robot().model, robot().config, p, StanceMode::OscClosed, 2.0, o.trot).apply(a.fixedPoint.x);
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_LT((st.x - a.fixedPoint.x - a.fixedPoint.residual).cwiseQuotient(a.scale).cwiseAbs().maxCoeff(), 1e-9);
  const auto j = a.toJson();
  EXPECT_EQ(j["cycle_score"].get<double>(), a.cycleScore);
  EXPECT_EQ(j["settled_iterates"]["rho"].get<double>(), a.settledRho);
  EXPECT_EQ(j["settled_iterates"]["rho_first"].get<double>(), a.settledRhoFirst);
  EXPECT_FALSE(j["settled_iterates"]["converging"].get<bool>());
}

// The quick analysis of the stable cycle above (TheDefaultTrotIsAStableLimitCycle...): its settled point is still
// off x* (the settling run's control grid is not synchronised with TOF, the map's is), so its first strides move by
// more than the tolerance, but iterated by the map it contracts: converging, and the score is the local max |lambda|
// at the last iterate, below 1 (the gate the optimiser needs to reward a stable cycle).
TEST(TrotCycle, TheQuickScoreOfAConvergingTrotIsItsMultiplier) {
  const CycleAnalysisOptions o = quickOptions();
  const CycleAnalysis a = quickAnalysis("hand.yaml", o);
  ASSERT_TRUE(a.cycle) << a.verdict;
  EXPECT_EQ(a.settledStrides, o.convergenceStrides);
  EXPECT_GT(a.settledRhoFirst, o.periodicTolerance) << "already periodic after settling: " << a.verdict;
  const double half = std::sqrt(o.contraction);
  EXPECT_TRUE(a.settledRho <= o.periodicTolerance ||
              (a.settledRhoMid <= half * a.settledRhoFirst && a.settledRho <= half * a.settledRhoMid))
      << a.verdict;
  EXPECT_TRUE(a.converging) << a.verdict;
  EXPECT_EQ(a.cycleScore, a.floquet.maxMagnitude);
  EXPECT_LT(a.cycleScore, 1.0) << a.verdict;
  EXPECT_TRUE(a.stable) << a.verdict;
  // The last iterate is close to the cycle: one more stride moves it by no more than the last window did.
  ASSERT_EQ(a.fixedPoint.residual.size(), a.scale.size());
  EXPECT_LE(a.fixedPoint.residual.cwiseQuotient(a.scale).norm(), a.settledRho + 1e-12);
}

// docs/cycle.md "The stride map": 77 coordinates for the quadruped, z, roll, pitch, omega, the forward and lateral
// velocity, 12 joint angles, 12 joint rates, 4 knee actuator positions and 41 values of the controller's memory;
// "Fixed point and multipliers" gives their scales (1 cm, 0.01 rad, 0.1 rad/s, 0.05 m/s, 0.01 rad for joints, 0.2
// rad/s for joint rates, 0.02 s for the clocks' ages, 1 J for the energy, 0.01 for the rest of the memory).
TEST(TrotStrideMap, CoordinatesAndScalesAreTheDocumentedOnes) {
  const TrotStrideMap map(robot().model, robot().config, params("hand.yaml"), StanceMode::OscClosed, 1.5);
  const auto names = map.names();
  const Eigen::VectorXd s = map.scale();
  ASSERT_EQ(map.dimension(), 77);
  ASSERT_EQ(static_cast<int>(names.size()), 77);
  ASSERT_EQ(s.size(), 77);
  const std::vector<std::pair<std::string, double>> torso{{"z_m", 0.01},     {"roll_rad", 0.01}, {"pitch_rad", 0.01},
                                                          {"wx_rad_s", 0.1}, {"wy_rad_s", 0.1},  {"wz_rad_s", 0.1},
                                                          {"vx_m_s", 0.05},  {"vy_m_s", 0.05}};
  for (size_t i = 0; i < torso.size(); ++i) {
    EXPECT_EQ(names[i], torso[i].first);
    EXPECT_EQ(s[i], torso[i].second) << names[i];
  }
  int joints = 0, rates = 0, deltas = 0, memory = 0, clocks = 0, energies = 0;
  for (size_t i = torso.size(); i < names.size(); ++i) {
    const std::string& n = names[i];
    if (n.rfind("q.", 0) == 0) {
      ++joints;
      EXPECT_EQ(s[i], 0.01) << n;
    } else if (n.rfind("qd.", 0) == 0) {
      ++rates;
      EXPECT_EQ(s[i], 0.2) << n;
    } else if (n.rfind("delta.", 0) == 0) {
      ++deltas;
      EXPECT_EQ(s[i], 0.01) << n;
    } else {
      ++memory;
      if (n.find("energy") != std::string::npos) {
        ++energies;
        EXPECT_EQ(s[i], 1.0) << n;
      } else if (n == "ctrl.yaw_rate_cmd_rad_s") {
        EXPECT_EQ(s[i], 0.1) << n << ": a rate, as the torso's";
      } else if (n.size() > 6 && n.compare(n.size() - 6, 6, "_age_s") == 0) {
        ++clocks;
        EXPECT_EQ(s[i], 0.02) << n;
      } else if (n.size() > 13 && n.compare(n.size() - 13, 13, "last_stance_s") == 0) {
        // A slip docs/cycle.md states: the code picks 0.02 by the name's first "_s", here "_stance". If it is
        // fixed, this becomes 0.02 and the doc's exception goes.
        EXPECT_EQ(s[i], 0.01) << n;
      } else {
        EXPECT_EQ(s[i], 0.01) << n << ": lengths, angles and the speed integral at 1 cm / 0.01 rad";
      }
    }
  }
  EXPECT_EQ(joints, 12);
  EXPECT_EQ(rates, 12);
  EXPECT_EQ(deltas, 4);
  EXPECT_EQ(memory, 41);
  EXPECT_GE(energies, 1) << "the thrust energy is remembered";
  EXPECT_GE(clocks, 1) << "the phase clocks are remembered as ages";
}
