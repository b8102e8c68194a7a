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
// Ground: heights (the apex for the thrust law, the soles for touchdown) are measured from the plane through the
// feet's latest contacts, level across the heading and sloping along it; on a slope the torso keeps the ground's
// pitch, so the legs, placed and extended in the torso's heading frame, meet the ground as on flat ground.
//
// Events (gait_phase.hpp): the controller interpolates touchdown from the sole's height and liftoff from the
// normal force, and the thrust from the knee rate's zero crossing; in a step with a phase event it blends the
// previous phase's commands (the law computed on a copy of the state with the phases frozen) and the new ones by
// PhaseEvents::oldShare, so that the commands are a continuous function of the event time.
//
// Legend: legs in RobotConfig::feet order [lf, rf, lh, rh]; pairs (lf, rh) and (rf, lh); leg angle phi (foot
// ahead of the hip > 0) and lateral angle a (foot toward +y > 0) in the heading frame (yaw only), length r
// hip-to-foot-centre; gamma roll, beta pitch (Z-Y-X Euler angles of the torso).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gaittune/control/command.hpp"
#include "gaittune/control/controller_params.hpp"
#include "gaittune/control/gain_schedule.hpp"
#include "gaittune/control/gait_phase.hpp"
#include "gaittune/control/stance_solve.hpp"
#include "gaittune/dynamics/operational_space.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune {

enum class StanceMode { OscClosed, OscOpen, HipTorque };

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

// A swing leg's plan, in the heading frame.
struct SwingPlan {
  double phi0 = 0, a0 = 0, r0 = 0;  // at liftoff
  double rExt0 = 0, tExtend = 0;    // length and time when extension began
  double phiTd = 0, aTd = 0;        // touchdown targets
  double rCmd = 0;                  // last commanded length
  bool frozen = false;              // targets fixed at top of flight until touchdown
};

// Everything the controller carries from one control step to the next, as plain data: a copy restores it, and
// the stride maps of the cycle layer read and write its continuous part (TrotController::memory). Per leg arrays
// in [lf, rf, lh, rh] order, per knee arrays in RobotConfig::knees order, per pair arrays by pair.
struct TrotState {
  GaitPhaseMachine phase;
  std::array<SwingPlan, 4> swing{};
  std::array<double, 4> deltaEst{}, deltaCmd{};  // per knee: the delta actuator's model and its command
  std::array<double, 4> deltaTd{};               // per leg: knee set-point at touchdown (flexion)
  // For interpolating event times inside a step: the previous step's sole heights (above the ground plane),
  // normal forces (two steps) and raw contact flags, and each pair's mean knee rate.
  std::array<double, 4> prevSole{}, prevFn{}, prevFn2{};
  std::array<bool, 4> prevContact{};
  std::array<double, 2> prevRate{};
  std::array<double, 4> groundZ{};  // per leg: the sole's world height at its latest contact
  std::array<double, 2> thrustDelta{};
  std::array<bool, 2> compressing{}, thrustDone{}, splineOn{};
  std::array<CubicSpline, 2> rollSpline{}, pitchSpline{};
  double t0 = 0;                     // s, the run's start (the speed ramp's)
  double iVx = 0;                    // m, the speed integral's placement term
  double stepDistance = 0;           // m, forward distance since the last touchdown (the mean-speed integral)
  double energy = 0;                 // J, thrust energy of the coming stance
  double hMax = 0;                   // m, highest base height above ground since the last touchdown
  double lastApex = 0;               // m, the last top of flight's height
  double betaD = 0, gammaD = 0;      // rad, pitch and roll set-points chosen at top of flight
  double rollDes = 0, pitchDes = 0;  // rad, the torso splines' values this step (NaN without torso control)
  // The commands (control/command.hpp) as ramped this step: forward and lateral speed in the heading frame, the
  // commanded yaw rate (rate mode; 0 in heading mode) and the heading reference (the heading mode's target, else
  // the integral of the commanded yaw rate from the start heading); yawRateCmd is the rate the laws regulate to,
  // the command plus gait.k_heading times the heading error, rate-limited at gait.yaw_accel. The schedule's step
  // in effect, the time its ramp began and the values it began from; psi the torso's yaw in the latest step.
  double speedCmd = 0, lateralCmd = 0, yawRateFf = 0, yawRateCmd = 0;  // m/s, m/s, rad/s, rad/s
  double headingRef = 0, psi = 0;                                      // rad
  int commandStep = -1;
  double rampStart = 0;
  std::array<double, 3> rampFrom{};
};

// One row of the controller's telemetry (Controller::telemetry, trajectory.csv columns of the same names).
struct TrotTelemetry {
  double phase = 0, pair0Phase = 0, pair1Phase = 0;  // GaitPhase, PairPhase as numbers
  double torsoControl = 0, tof = 0;                  // 0/1
  double rollDesRad = 0, pitchDesRad = 0, rollDesDeg = 0, pitchDesDeg = 0;
  double steps = 0, noFlightSteps = 0;
  double thrustEnergyJ = 0, apexHeightM = 0, speedCmdMS = 0, stanceTimeEstS = 0, svdRank = 0;
  double lateralCmdMS = 0, yawRateCmdRadS = 0, headingCmdRad = NAN;
  double footTargetXM = 0, speedIntegralM = 0;
};

class TrotController final : public Controller {
 public:
  TrotController(const Model& model, const RobotConfig& config, const ControllerParams& params, StanceMode mode,
                 CommandSchedule commands, double controlRate = 1000);
  TrotController(const Model& model, const RobotConfig& config, const ControllerParams& params, StanceMode mode,
                 double speed, double controlRate = 1000)
      : TrotController(model, config, params, mode, CommandSchedule(speed), controlRate) {}
  // A gain schedule over the command (control/gain_schedule.hpp): every step the parameters are the schedule's at
  // the ramped forward and lateral speed commands and the yaw-rate command the laws regulate to, interpolated
  // between its stages.
  TrotController(const Model& model, const RobotConfig& config, const GainSchedule& gains, StanceMode mode,
                 CommandSchedule commands, double controlRate = 1000);
  std::string name() const override;
  void reset(const RobotState& initial, double time) override;
  void compute(double time, const RobotState& state, const ContactReadings& contacts, Commands& out) override;
  std::span<const std::string> telemetryNames() const override { return telemetryNames_; }
  std::span<const double> telemetry() const override { return telemetryRow_; }

  const ControllerParams& params() const { return p_; }
  const TrotState& state() const { return s_; }
  const CommandSchedule& commands() const { return commands_; }
  const GaitPhaseMachine& phases() const { return s_.phase; }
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

  // Stride maps (cycle layer) treat robot + controller as one state: the continuous part of TrotState that outlives
  // a top of flight (speed integral, step distance, thrust energy, swing start points, delta actuator model, ground
  // heights, phase clocks as ages before `time`), its names, and the left-right mirror of the whole state (lf <->
  // rf, lh <-> rh, so pair 0 <-> 1; lateral quantities change sign). The discrete state is kept as it is.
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
  // The torso's attitude and velocities of one step, in the frames the laws use.
  struct Torso {
    Mat3 R, Rrp;                          // world <- torso; heading <- torso (roll and pitch only)
    double gamma = 0, beta = 0, psi = 0;  // roll, pitch, yaw
    double gammaDot = 0, betaDot = 0, omegaZ = 0;
    Vec3 vW, vH;  // base velocity in world and heading frames
  };
  static Torso torsoOf(const RobotState& x);
  PhaseTimings phaseTimings() const;

  // Kinematics. Each leg's angles and sole height are sensed once per step (senseLegs), before the laws read them.
  struct LegNow {
    double phi = 0, a = 0, r = 0;  // heading-frame leg angle, lateral angle and length (legKinematics)
    double sole = 0;               // height of the foot sphere's lowest point above z = 0
  };
  Vec3 legKinematics(int leg, const Vec3& foot, const Mat3& Rrp, double& phi, double& a, double& r) const;
  void senseLegs(const RobotState& x, const Torso& t);
  double groundUnder() const;      // the ground plane's height under the torso
  double groundSlope() const;      // ... its slope along the heading (rise per metre forward)
  double groundAt(int leg) const;  // ... under the leg's hip
  double kneeFlexion(int leg, double qKnee) const;
  double touchdownLength(int f) const;  // step.leg_length_td, fore legs td_length_split / 2 shorter, hind longer

  // The law of one step, in the order it runs (computeLaw); `freeze` keeps the phases as they were.
  void computeLaw(double time, const RobotState& x, const ContactReadings& c, const Torso& t, Commands& out,
                  bool freeze);
  PhaseInput phaseInput(double time, const ContactReadings& c, double vz) const;
  void trackGround(const ContactReadings& c);
  void onTopOfFlight(double height, const Torso& t);
  void onTouchdown(int pair, double time, double height, bool noFlight, const Torso& t);
  void onLiftoff(int pair);
  void onFirm(int pair, double expectedStance, const Torso& t);
  void updateCommands(double time, const Torso& t);
  void planStep(double apex);
  void planTouchdown(int pair, const Vec3& vH, double omegaZ);
  void swingLegs(double time, const RobotState& x, const Torso& t, Commands& out);
  void stanceKnees(double time, const RobotState& x, bool freeze);
  void updateKneeModel(Commands& out);
  void stanceTorso(double time, const RobotState& x, const ContactReadings& c, const Torso& t, Commands& out);
  void stanceOsc(int pair, const RobotState& x, const ContactReadings& c, Commands& out);
  void stanceHip(int pair, const Torso& t, double gd, double gdd, double bd, double bdd, Commands& out);
  void record(const PhaseInput& in, bool tof);

  const Model& model_;
  const RobotConfig& config_;
  ControllerParams p_;
  StanceMode mode_;
  CommandSchedule commands_;
  GainSchedule gains_;  // empty: p_ fixed
  double dt_;
  bool direct_ = false;  // direct-drive knees (RobotConfig::kneeActuation)
  std::array<Leg, 4> legs_;
  std::array<int, 4> mirrorFoot_{1, 0, 3, 2};  // the foot on the other side (same hip x, opposite y)
  double hipSpanX_ = 1;                        // fore-aft distance of the hips (the ground plane's slope)
  double groundMass_ = 0;

  TrotState s_;
  // Per step, not state: what this step sensed, and what the stance solve and the law of this step computed.
  std::array<LegNow, 4> legNow_{};
  int oscSolvedPair_ = -1;  // the pair whose joints Eq. 55 set this step
  StanceDiagnostics diag_;
  TrotTelemetry tel_;
  DynamicsWorkspace ws_;
  OperationalSpace os_;
  Eigen::VectorXd tauKnown_, tauPassive_;
  Commands oldOut_;  // the frozen law's commands in a step with an event (preallocated)
  std::vector<std::string> telemetryNames_;
  std::vector<double> telemetryRow_;
};

}  // namespace gaittune
