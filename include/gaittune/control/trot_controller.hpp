// The hybrid trot controller of the paper's Fig. 6 (Sec. 5): a gait phase machine, a Raibert-style step
// controller at top of flight, PD swing servos planned in leg angle / leg length, and one of three stance
// (torso) controllers:
//   osc-closed  Eqs. 49, 51-55 with Lambda~_t, J~_t^T, b~_t of the closed-chain recursive algorithm (Table 2), each
//               stance foot pinned at its contact point (the sphere's point -r n from its centre, n the sensed
//               ground normal: the lowest point on flat ground), where the sphere rolls
//   osc-open    the same with Lambda_t, J-bar_t^T, b_t of the open-chain algorithm fed with the measured ground
//               forces at those contact points (Eq. 50; its printed J~ read as the open-chain J-bar, the only one
//               Table 1 provides)
//   hip-torque  the baseline of Sec. 5.2, Eqs. 56-57 (ab/ad on roll, hip swing on pitch, per stance leg)
//
// Legs: RobotConfig::legs (model/robot_description.hpp), any quadruped's kinematics; knee quantities in flexion.
//
// Knees (series springs, model/robot_io.hpp KneeSpring): the knee is driven only through its spring set-point
// delta, never by a direct motor torque in stance. S_st therefore holds the stance legs' ab/ad and hip joints
// (A = J~^T S_st^T is 6 x 4); the knee spring torques k (theta0 + delta - theta) - c thetadot are known from the
// state and the controller's model of the delta actuator and enter the right-hand side of Eq. 55 like the swing
// torques. Why: realising an OSC knee torque through delta (delta = theta - theta0 + tau/k) would need delta to
// follow 1 kHz torque changes, but the actuator moves at most 10 rad/s (2800 N*m/s of spring torque) and its
// travel is also what injects the thrust energy E; with knees excluded the OSC stays exact at every step.
// Direct-drive knees: the knee motors emulate the same spring (its torque at the modelled set-point delta is the
// knee command in swing and before the foothold is firm), and S_st holds all six stance joints, the paper's choice.
// Thrust: at maximum leg compression (the stance pair's mean knee flexion rate crossing zero) delta drops by
// d so that each knee gains E/2 of spring energy: 1/2 k ((c + d)^2 - c^2) = E/2, c the compression.
//
// Continuous events (phase.continuous_events, gait_phase.hpp): the controller interpolates touchdown from the
// sole's height and liftoff from the normal force, and the thrust from the knee rate's zero crossing; in a step
// with a phase event it blends the previous phase's commands (computed on a copy of the controller with the phases
// frozen) and the new ones by PhaseEvents::oldShare. The copy is a scratch controller built once and copy-assigned
// on event steps: equal-sized Eigen and std::vector members are assigned in place, so these steps allocate nothing.
//
// Legend: legs in RobotConfig::feet order [lf, rf, lh, rh]; pairs (lf, rh) and (rf, lh); leg angle phi (foot
// ahead of the hip > 0) and lateral angle a (foot toward +y > 0) in the heading frame (yaw only), length r
// hip-to-foot-centre; gamma roll, beta pitch (Z-Y-X Euler angles of the torso).
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaittune/control/controller_params.hpp"
#include "gaittune/control/gait_phase.hpp"
#include "gaittune/control/stance_solve.hpp"
#include "gaittune/dynamics/operational_space.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune {

enum class StanceMode { OscClosed, OscOpen, HipTorque };

namespace detail {
// The model and robot a TrotController is bound to. Reference members would delete the controller's copy
// assignment; this base keeps them as references and lets assignment go ahead between controllers of one robot.
struct TrotBinding {
  const Model& model_;
  const RobotConfig& config_;
  TrotBinding(const Model& model, const RobotConfig& config) : model_(model), config_(config) {}
  TrotBinding(const TrotBinding&) = default;
  TrotBinding& operator=(const TrotBinding& o) {
    if (&o.model_ != &model_ || &o.config_ != &config_)
      throw std::logic_error("TrotController assigned from a controller of another robot");
    return *this;
  }
};
}  // namespace detail

// What the stance controller did in the last control step (tests, diagnostics).
struct StanceDiagnostics {
  bool active = false;  // torso control ran this step
  int pair = -1;
  Vec6 xddDesired = Vec6::Zero();  // [omegadot; pdd] in torso coordinates
  Vec6 xddPassive = Vec6::Zero();  // Eq. 53
  TruncatedSolveInfo svd;
  // Joint indices (nv - 6 numbering) of S_st's columns: ab/ad and hip of both stance legs, and their knees when
  // the knees are direct-drive (six columns).
  int stanceJoints[6] = {-1, -1, -1, -1, -1, -1};
  int numStanceJoints = 0;
};

class TrotController final : public Controller, private detail::TrotBinding {
 public:
  TrotController(const Model& model, const RobotConfig& config, const ControllerParams& params, StanceMode mode,
                 double speed, double controlRate = 1000);
  std::string name() const override;
  void reset(const RobotState& initial, double time) override;
  void compute(double time, const RobotState& state, const ContactReadings& contacts, Commands& out) override;
  std::span<const std::string> telemetryNames() const override { return telemetryNames_; }
  std::span<const double> telemetry() const override { return telemetry_; }

  const ControllerParams& params() const { return p_; }
  const GaitPhaseMachine& phases() const { return phase_; }
  const StanceDiagnostics& stance() const { return diag_; }
  double kneeSpringTorque(int leg, const RobotState& x) const;  // the controller's model of the spring torque

  static StanceMode modeFromName(const std::string& name);  // InputError for an unknown name

  // Touchdown leg angle phi and lateral angle a (each clamped to +-maxAngle) that put the foot x ahead of and y
  // beside the leg's root at leg length r (heading frame), as legInverse realises them: x = r sin phi,
  // y = r cos phi sin a.
  static void touchdownAngles(double x, double y, double r, double maxAngle, double& phi, double& a);
  // Joint angles that put foot `leg` at leg angle phi, lateral angle a and length r from its root: the foot at
  // (r sin phi, r cos phi sin a, -r cos phi cos a) in the heading frame, Rrp the torso's roll and pitch (heading <-
  // torso without yaw; identity: the angles in torso coordinates); now: the state whose joint angles start Newton
  // on a leg that is not in-line (else the stand pose).
  void legInverse(int leg, const Mat3& Rrp, double phi, double a, double r, double& qa, double& qh, double& qk,
                  const RobotState* now = nullptr) const;

  // Stride maps (cycle layer) treat robot + controller as one state: the controller's continuous memory that
  // outlives a top of flight (speed integral, thrust energy, swing start points, delta actuator model, phase clocks
  // as ages before `time`), its names, and the left-right mirror of the whole controller state (lf <-> rf,
  // lh <-> rh, so pair 0 <-> 1; lateral quantities change sign). The discrete state is kept as it is.
  std::vector<std::string> memoryNames() const;
  Eigen::VectorXd memory(double time) const;
  void setMemory(double time, const Eigen::Ref<const Eigen::VectorXd>& m);
  void mirror();
  bool sameMode(const TrotController& other) const;  // same discrete state (phases, plan flags)

 private:
  struct Leg {
    const LegDescription* desc = nullptr;  // RobotConfig::legs (kinematics, signs)
    int abad = 0, hip = 0, knee = 0;       // joint indices (0 .. nv - 7)
    int kneeSlot = -1;                     // index into RobotConfig::knees (and Commands::kneeDelta)
    int pair = 0;
    bool front = true;
    Vec3 hipPos = Vec3::Zero();      // the leg's root in torso coordinates (the ab/ad origin on an in-line leg)
    Vec3 rootOffset = Vec3::Zero();  // root - ab/ad joint origin
    Vec3 standGuess = Vec3::Zero();  // stand pose of the leg's joints (Newton's start near a straight knee)
  };
  struct SwingPlan {
    double phi0 = 0, a0 = 0, r0 = 0;  // at liftoff
    double rExt0 = 0, tExtend = 0;    // length and time when extension began
    double phiTd = 0, aTd = 0;        // touchdown targets
    double rCmd = 0;                  // last commanded length
    bool frozen = false;
  };
  void legKinematics(int leg, const RobotState& x, const Mat3& Rrp, double& phi, double& a, double& r) const;
  double soleHeight(int leg, const RobotState& x, const Mat3& R, const Mat3& Rrp) const;
  bool groundEstimate() const { return p_.groundEstimate > 0.5; }
  bool speedMean() const { return p_.speedMean > 0.5; }
  double groundUnder() const;      // the estimated ground height under the torso (step.ground_estimate)
  double groundSlope() const;      // ... its slope along the heading (rise per metre forward)
  double groundAt(int leg) const;  // ... under the leg's hip
  double kneeFlexion(int leg, double qKnee) const;
  void planTouchdown(int pair, const Vec3& vH, double omegaZ);
  bool direct_ = false;     // direct-drive knees (RobotConfig::kneeActuation)
  int oscSolvedPair_ = -1;  // the pair whose joints Eq. 55 set this step
  void planStep(double height);
  void stanceOsc(int pair, const RobotState& x, const ContactReadings& c, Commands& out);
  void stanceHip(int pair, const RobotState& x, Commands& out);
  double expectedStance() const;
  // Leg f's touchdown length: step.leg_length_td, the fore legs step.td_length_split / 2 shorter, the hind longer.
  double touchdownLength(int f) const { return p_.legLengthTd + (legs_[f].front ? -0.5 : 0.5) * p_.tdLengthSplit; }
  PhaseInput phaseInput(double time, const RobotState& x, const ContactReadings& c, const Mat3& Rrp, double vz) const;
  void computeLaw(double time, const RobotState& state, const ContactReadings& contacts, Commands& out, bool freeze);

  // The scratch copy for continuous-event steps (see the header comment). Copying or assigning a controller leaves
  // the target's own scratch alone: a copy makes its scratch on its first event step.
  struct Scratch {
    std::unique_ptr<TrotController> c;
    Commands out;
    Scratch() = default;
    Scratch(const Scratch&) {}
    Scratch& operator=(const Scratch&) { return *this; }
  };
  ControllerParams p_;
  StanceMode mode_;
  double speed_, dt_;
  std::array<Leg, 4> legs_;
  double stepDistance_ = 0;  // step.speed_mean: forward distance since the last touchdown (per-step sum)
  GaitPhaseMachine phase_;
  std::array<SwingPlan, 4> swing_;             // per leg
  std::array<int, 4> mirrorFoot_{1, 0, 3, 2};  // the foot on the other side (same hip x, opposite y)
  DynamicsWorkspace ws_;
  OperationalSpace os_;
  double groundMass_ = 0;
  Eigen::VectorXd tauKnown_, tauPassive_;
  std::array<double, 4> deltaEst_{}, deltaCmd_{};
  // Continuous events: the previous step's foot sole heights, normal forces (two steps) and raw contact flags, and
  // each pair's mean knee rate, for interpolating event times inside the step.
  std::array<double, 4> prevSole_{}, prevFn_{}, prevFn2_{};
  std::array<bool, 4> prevContact_{};
  std::array<double, 2> prevRate_{};
  std::array<double, 4> deltaTd_{};  // per leg: knee set-point at touchdown (flexion)
  // step.ground_estimate: each foot's sole height at its latest contact (world z), and the fore-aft distance of the
  // hips over which the fore-hind difference of those heights is a slope along the heading.
  std::array<double, 4> groundZ_{};
  double hipSpanX_ = 1;
  std::array<double, 2> thrustDelta_{};
  std::array<bool, 2> compressing_{}, thrustDone_{};
  std::array<CubicSpline, 2> rollSpline_, pitchSpline_;  // per pair
  std::array<bool, 2> splineOn_{};
  double t0_ = 0, iVx_ = 0, energy_ = 0, hMax_ = 0, lastApex_ = 0, betaD_ = 0, gammaD_ = 0;
  double rollDes_ = 0, pitchDes_ = 0, speedCmd_ = 0;
  StanceDiagnostics diag_;
  std::vector<std::string> telemetryNames_;
  std::vector<double> telemetry_;
  Scratch scratch_;
};

}  // namespace gaittune
