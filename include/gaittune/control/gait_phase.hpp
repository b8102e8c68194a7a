// Gait phase machine of the trot (paper Fig. 6): the diagonal pairs LF+RH (pair 0) and RF+LH (pair 1) cycle
// through swing, extension, touchdown (feet may still slip) and stance (firm foothold, torso control on); the
// robot is in flight when no pair holds the ground, and top of flight (TOF) is the base's vertical velocity
// crossing zero downward in flight. Phase changes come from debounced contact flags.
//
// Legend: feet in RobotConfig order [lf, rf, lh, rh]; pairFeet(p) the two feet of pair p.
//   Swing -> Extend       at TOF (the pair that swung longer); without flight, when the other pair has stood
//                         T_st + extend_lead
//   Extend -> Touchdown   a foot of the pair has touched for `debounce` (contacts in Swing are scuffs, ignored);
//                         the other pair, if still on the ground, is lifted (a step without flight: no TOF,
//                         reported as noFlight so the step controller plans at touchdown instead)
//   Touchdown -> Stance   both feet on the ground and slower than firm_slip_speed for firm_time, or after
//                         firm_max_time
//   Touchdown/Stance -> Swing  both feet off for `debounce` (after min_stance), or the other pair touched down
// Event times: estimates inside the control step (the raw flag's change from PhaseInput::contactLag plus the
// debounce, slip and TOF crossings interpolated, timed rules exactly), and PhaseEvents::oldShare the part of the step
// before the earliest event. Why: with events on the 1 ms grid an event moving across a tick shifts every clock and
// set-point slew it starts by a whole step, and the stride map of the cycle analysis jumps (docs/cycle.md); with
// continuous times and the old law holding for oldShare of the step, both sides of a tick give the same trajectory.
#pragma once

#include <array>

namespace gaittune {

enum class PairPhase { Swing = 0, Extend = 1, Touchdown = 2, Stance = 3 };
// Whole-robot phase recorded in the trajectory: 0 flight, 1 touchdown, 2 stance, 3 liftoff (a pair lifting with a
// foot still on the ground).
enum class GaitPhase { Flight = 0, Touchdown = 1, Stance = 2, Liftoff = 3 };

struct PhaseTimings {
  double debounce = 0.003, firmSlipSpeed = 0.05, firmTime = 0.005, firmMaxTime = 0.06, minStance = 0.04;
  double extendLead = 0.05;
};

struct PhaseInput {
  double time = 0;
  std::array<bool, 4> contact{};  // raw contact flags
  std::array<double, 4> slip{};   // m/s
  double vz = 0;                  // base vertical velocity, world frame (m/s)
  double expectedStance = 0.3;    // s, T_st of the step controller
  double dt = 1e-3;               // s, control period
  // How long before `time` each foot's raw flag took its current value, when it changed this step (in [0, dt];
  // from the controller's interpolation of foot height / normal force).
  std::array<double, 4> contactLag{};
};

struct PhaseEvents {
  bool tof = false;                 // top of flight this step
  std::array<bool, 2> touchdown{};  // pair touched down this step
  std::array<bool, 2> liftoff{};    // pair left the ground (or was lifted) this step
  std::array<bool, 2> firm{};       // pair's foothold became firm this step (torso control starts)
  std::array<bool, 2> extend{};     // pair began extending for touchdown
  bool noFlight = false;            // with touchdown: no TOF since the previous touchdown
  // The earliest event time of this step, and the share of the step before it, a = (t_ev - (time - dt)) / dt in
  // (0, 1]: the previous phase's control law holds for that part of the step (one step of
  // latency, so that the law's switch is a continuous function of the event time). 0 without events.
  double oldShare = 0;
};

class GaitPhaseMachine {
 public:
  static constexpr std::array<std::array<int, 2>, 2> kPairFeet{{{0, 3}, {1, 2}}};
  GaitPhaseMachine() = default;
  explicit GaitPhaseMachine(PhaseTimings t) : t_(t) {}
  void setTimings(const PhaseTimings& t) { t_ = t; }
  // Starts with pair `stancePair` on the ground (firm) and the other in swing.
  void reset(double time, int stancePair = 0);
  const PhaseEvents& update(const PhaseInput& in);

  PairPhase pair(int p) const { return pair_[p]; }
  bool onGround(int p) const { return pair_[p] == PairPhase::Touchdown || pair_[p] == PairPhase::Stance; }
  double phaseStart(int p) const { return start_[p]; }  // time the pair entered its current phase
  double touchdownTime(int p) const { return tdTime_[p]; }
  double liftoffTime(int p) const { return loTime_[p]; }
  double lastStanceDuration(int p) const { return lastStance_[p]; }
  bool footContact(int f) const { return deb_[f]; }  // debounced
  bool inFlight() const { return !onGround(0) && !onGround(1); }
  GaitPhase phase() const;
  int steps() const { return steps_; }
  int noFlightSteps() const { return noFlight_; }
  const PhaseEvents& events() const { return ev_; }

  // Stride maps (cycle layer) treat robot + controller as one state. The machine's continuous memory: per pair the
  // ages (time - t) of its phase entry, touchdown and liftoff, and its last stance duration (kMemorySize values).
  static constexpr int kMemorySize = 8;
  void memory(double time, double* m) const;
  void setMemory(double time, const double* m);
  // Left-right mirror: feet lf <-> rf, lh <-> rh, hence pair 0 <-> pair 1.
  void mirror();
  // The discrete state (pair phases, debounced flags, TOF bookkeeping) equals other's.
  bool sameMode(const GaitPhaseMachine& other) const;

 private:
  void enter(int p, PairPhase ph, double t);
  double eventTime(double tEv, double t, double dt) const;  // clamped into the step; records the old share
  PhaseTimings t_;
  std::array<PairPhase, 2> pair_{PairPhase::Stance, PairPhase::Swing};
  std::array<double, 2> start_{}, tdTime_{}, loTime_{}, lastStance_{0, 0}, firmSince_{-1, -1};
  std::array<bool, 4> deb_{};
  std::array<double, 4> rawSince_{}, debTime_{}, slowSince_{}, slipLast_{};
  std::array<bool, 4> rawLast_{};
  double vzLast_ = 0, now_ = 0, dtNow_ = 1e-3;
  bool tofSinceTouchdown_ = false, flightTofDone_ = false;
  int steps_ = 0, noFlight_ = 0;
  PhaseEvents ev_;
};

}  // namespace gaittune
