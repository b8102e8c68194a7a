// Gait phase machine on scripted contact sequences: debouncing, touchdown/liftoff/firm events, TOF in flight and
// the extension it starts, steps without flight (the other pair lifted at touchdown, reported as noFlight).
#include "gaittune/control/gait_phase.hpp"

#include <gtest/gtest.h>

namespace gaittune {
namespace {

// feet [lf, rf, lh, rh]: pair 0 = lf + rh, pair 1 = rf + lh.
PhaseInput input(double t, bool pair0, bool pair1, double vz = 0, double slip = 0) {
  PhaseInput in;
  in.time = t;
  in.contact = {pair0, pair1, pair1, pair0};
  in.slip = {slip, slip, slip, slip};
  in.vz = vz;
  in.expectedStance = 0.2;
  return in;
}

struct Script {
  GaitPhaseMachine m;
  double t = 0;
  static constexpr double dt = 1e-3;
  PhaseTimings timings;
  Script() {
    timings.debounce = 0.003;
    timings.firmTime = 0.005;
    timings.firmMaxTime = 0.06;
    timings.minStance = 0.04;
    timings.extendLead = 0.05;
    m.setTimings(timings);
    m.reset(0, 0);
  }
  // Runs n steps of the same contacts; returns the step index of the first occurrence of each event (or -1).
  PhaseEvents run(int n, bool p0, bool p1, double vz = 0, double slip = 0, int* firstTof = nullptr) {
    PhaseEvents any;
    for (int i = 0; i < n; ++i) {
      t += dt;
      const PhaseEvents& e = m.update(input(t, p0, p1, vz, slip));
      any.tof |= e.tof;
      if (e.tof && firstTof && *firstTof < 0) *firstTof = i;
      for (int p = 0; p < 2; ++p) {
        any.touchdown[p] = any.touchdown[p] || e.touchdown[p];
        any.liftoff[p] = any.liftoff[p] || e.liftoff[p];
        any.firm[p] = any.firm[p] || e.firm[p];
        any.extend[p] = any.extend[p] || e.extend[p];
      }
      any.noFlight |= e.noFlight;
    }
    return any;
  }
};

TEST(GaitPhase, TrotWithFlightSequence) {
  Script s;
  EXPECT_EQ(s.m.pair(0), PairPhase::Stance);
  EXPECT_EQ(s.m.pair(1), PairPhase::Swing);
  // Pair 1's feet still touch during its swing (scuffing): ignored, no touchdown.
  auto e = s.run(100, true, true);
  EXPECT_FALSE(e.touchdown[1]);
  e = s.run(60, true, false);
  EXPECT_FALSE(e.extend[1]) << "in a trot with flight the swing pair extends at TOF, not during the stance";
  EXPECT_EQ(s.m.pair(1), PairPhase::Swing);
  // Pair 0 lifts off: a 2-step blip off is debounced away, 3 steps are a liftoff.
  e = s.run(2, false, false, 0.2);
  EXPECT_FALSE(e.liftoff[0]);
  e = s.run(1, true, false, 0.2);
  e = s.run(5, false, false, 0.2);
  EXPECT_TRUE(e.liftoff[0]);
  EXPECT_TRUE(s.m.inFlight());
  EXPECT_EQ(s.m.phase(), GaitPhase::Flight);
  // TOF: vz crossing zero downward in flight, exactly once; the pair that has swung longer (pair 1) extends then.
  EXPECT_EQ(s.m.pair(1), PairPhase::Swing);
  int first = -1;
  e = s.run(10, false, false, -0.1, 0, &first);
  EXPECT_TRUE(e.tof);
  EXPECT_EQ(first, 0);
  EXPECT_TRUE(e.extend[1]);
  EXPECT_FALSE(e.extend[0]);
  EXPECT_EQ(s.m.pair(1), PairPhase::Extend);
  e = s.run(10, false, false, 0.1);
  e = s.run(10, false, false, -0.1);
  EXPECT_FALSE(e.tof) << "one TOF per flight";
  // Pair 1 touches down with slipping feet: touchdown after the debounce, not firm while slipping.
  e = s.run(2, false, true, -0.3, 0.5);
  EXPECT_FALSE(e.touchdown[1]);
  e = s.run(2, false, true, -0.3, 0.5);
  EXPECT_TRUE(e.touchdown[1]);
  EXPECT_FALSE(e.noFlight);
  EXPECT_EQ(s.m.pair(1), PairPhase::Touchdown);
  EXPECT_EQ(s.m.phase(), GaitPhase::Touchdown);
  e = s.run(10, false, true, -0.3, 0.5);
  EXPECT_FALSE(e.firm[1]);
  // Feet stop slipping: firm after firmTime.
  e = s.run(4, false, true, -0.3, 0.0);
  EXPECT_FALSE(e.firm[1]);
  e = s.run(2, false, true, -0.3, 0.0);
  EXPECT_TRUE(e.firm[1]);
  EXPECT_EQ(s.m.pair(1), PairPhase::Stance);
  EXPECT_EQ(s.m.steps(), 1);
}

TEST(GaitPhase, FirmFootholdTimesOut) {
  Script s;
  s.run(160, true, false);
  s.run(5, false, false, 0.1);
  s.run(5, false, false, -0.1);  // TOF: pair 1 extends
  ASSERT_EQ(s.m.pair(1), PairPhase::Extend);
  auto e = s.run(4, false, true, -0.1, 1.0);
  EXPECT_TRUE(e.touchdown[1]);
  e = s.run(55, false, true, -0.1, 1.0);
  EXPECT_FALSE(e.firm[1]);
  e = s.run(5, false, true, -0.1, 1.0);
  EXPECT_TRUE(e.firm[1]) << "torso control engages after firm_max_time even on slipping feet";
}

TEST(GaitPhase, StepWithoutFlightLiftsTheOtherPair) {
  Script s;
  // Without flight pair 1 extends once pair 0 has stood expectedStance + extendLead = 0.25 s.
  s.run(245, true, false);
  ASSERT_EQ(s.m.pair(1), PairPhase::Swing);
  s.run(10, true, false);
  ASSERT_EQ(s.m.pair(1), PairPhase::Extend);
  // Pair 1 lands while pair 0 is still on the ground: no flight, no TOF.
  auto e = s.run(4, true, true, 0.05);
  EXPECT_TRUE(e.touchdown[1]);
  EXPECT_TRUE(e.noFlight);
  EXPECT_FALSE(e.tof);
  EXPECT_TRUE(e.liftoff[0]) << "the other pair is lifted at touchdown";
  EXPECT_EQ(s.m.pair(0), PairPhase::Swing);
  EXPECT_EQ(s.m.phase(), GaitPhase::Touchdown);
  EXPECT_EQ(s.m.noFlightSteps(), 1);
  // Pair 0's feet still on the ground while it lifts: not a touchdown (it is in swing).
  e = s.run(20, true, true);
  EXPECT_FALSE(e.touchdown[0]);
  EXPECT_EQ(s.m.phase(), GaitPhase::Liftoff);
  e = s.run(20, false, true);
  EXPECT_EQ(s.m.phase(), GaitPhase::Stance);
  EXPECT_EQ(s.m.steps(), 1);
  // A stance shorter than min_stance does not end on a contact loss.
  s.run(220, false, true);  // pair 0 extends (0.25 s after pair 1's touchdown)
  ASSERT_EQ(s.m.pair(0), PairPhase::Extend);
  e = s.run(4, true, true);
  EXPECT_TRUE(e.touchdown[0]);
  e = s.run(10, false, false);
  EXPECT_FALSE(e.liftoff[0]);
  e = s.run(40, false, false);
  EXPECT_TRUE(e.liftoff[0]);
}

// Event times inside the step: the raw flag's change time (PhaseInput::contactLag) carries through the debounce
// into the event time, and the share of the detecting step before the event moves from 1 to 0 as the
// change crosses a tick, so the event time is a continuous function of when the foot really landed.
TEST(GaitPhase, ContinuousTouchdownTimeIsContinuousAcrossATick) {
  constexpr double dt = 1e-3;
  struct Seen {
    double touchdownTime = 0, oldShare = 0;
    int step = -1;
  };
  auto land = [&](double landAt) {
    GaitPhaseMachine m;
    PhaseTimings t;
    t.debounce = 0.003;
    t.extendLead = 0.05;
    m.setTimings(t);
    m.reset(0, 0);
    Seen seen;
    for (int k = 1; k <= 400 && seen.step < 0; ++k) {
      const double now = k * dt;
      const bool stand0 = now < 0.2, down1 = now >= landAt;
      PhaseInput in = input(now, stand0, down1, stand0 ? 0 : (now < 0.25 ? 0.1 : -0.1));
      in.dt = dt;
      const double lag = now - landAt;  // the change happened this long before `now`, if in this step
      if (down1 && lag < dt) in.contactLag[1] = in.contactLag[2] = lag;
      const PhaseEvents& e = m.update(in);
      if (e.touchdown[1]) seen = {m.touchdownTime(1), e.oldShare, k};
    }
    return seen;
  };
  const double tick = 0.300, eps = 1e-7;
  const Seen before = land(tick - eps), after = land(tick + eps);
  ASSERT_GE(before.step, 0);
  ASSERT_GE(after.step, 0);
  EXPECT_NEAR(before.touchdownTime, tick - eps + 0.003, 1e-12);
  EXPECT_NEAR(after.touchdownTime, tick + eps + 0.003, 1e-12);
  EXPECT_EQ(after.step, before.step + 1) << "detected one step later";
  EXPECT_NEAR(before.oldShare, 1.0, 1e-3);  // the old law held for (almost) all of that step
  EXPECT_NEAR(after.oldShare, 0.0, 1e-3);   // and the new one for (almost) all of the next
}

}  // namespace
}  // namespace gaittune
