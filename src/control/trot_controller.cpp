#include "gaittune/control/trot_controller.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <utility>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"

namespace gaittune {

namespace {
double smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}
// Z-Y-X Euler angles (roll gamma, pitch beta, yaw psi) of world <- base.
Vec3 eulerZYX(const Mat3& R) {
  return Vec3(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0)));
}

// The telemetry columns, in order, and where each value is.
struct TelemetryColumn {
  const char* name;
  double TrotTelemetry::*field;
};
constexpr TelemetryColumn kTelemetry[] = {
    {"phase", &TrotTelemetry::phase},
    {"pair0_phase", &TrotTelemetry::pair0Phase},
    {"pair1_phase", &TrotTelemetry::pair1Phase},
    {"torso_control", &TrotTelemetry::torsoControl},
    {"roll_des_rad", &TrotTelemetry::rollDesRad},
    {"pitch_des_rad", &TrotTelemetry::pitchDesRad},
    {"tof", &TrotTelemetry::tof},
    {"steps", &TrotTelemetry::steps},
    {"no_flight_steps", &TrotTelemetry::noFlightSteps},
    {"thrust_energy_j", &TrotTelemetry::thrustEnergyJ},
    {"apex_height_m", &TrotTelemetry::apexHeightM},
    {"speed_cmd_m_s", &TrotTelemetry::speedCmdMS},
    {"lateral_cmd_m_s", &TrotTelemetry::lateralCmdMS},
    {"yaw_rate_cmd_rad_s", &TrotTelemetry::yawRateCmdRadS},
    {"heading_cmd_rad", &TrotTelemetry::headingCmdRad},
    {"stance_time_est_s", &TrotTelemetry::stanceTimeEstS},
    {"svd_rank", &TrotTelemetry::svdRank},
    {"foot_target_x_m", &TrotTelemetry::footTargetXM},
    {"speed_integral_m", &TrotTelemetry::speedIntegralM},
    {"roll_des_deg", &TrotTelemetry::rollDesDeg},
    {"pitch_des_deg", &TrotTelemetry::pitchDesDeg},
};
}  // namespace

TrotController::TrotController(const Model& model, const RobotConfig& config, const GainSchedule& gains,
                               StanceMode mode, CommandSchedule commands, double controlRate)
    : TrotController(model, config, gains.at(0.0), mode, std::move(commands), controlRate) {
  if (gains.size() > 1) gains_ = gains;
}

StanceMode TrotController::modeFromName(const std::string& n) {
  if (n == "osc-closed") return StanceMode::OscClosed;
  if (n == "osc-open") return StanceMode::OscOpen;
  if (n == "hip-torque") return StanceMode::HipTorque;
  throw InputError("", "--controller", "osc-closed, osc-open or hip-torque (got '" + n + "')");
}

std::string TrotController::name() const {
  switch (mode_) {
    case StanceMode::OscClosed:
      return "osc-closed";
    case StanceMode::OscOpen:
      return "osc-open";
    default:
      return "hip-torque";
  }
}

TrotController::TrotController(const Model& model, const RobotConfig& config, const ControllerParams& params,
                               StanceMode mode, CommandSchedule commands, double controlRate)
    : model_(model),
      config_(config),
      p_(params),
      mode_(mode),
      commands_(std::move(commands)),
      dt_(1.0 / controlRate),
      ws_(model),
      os_(model.nv) {
  if (config.legs.size() != 4)
    throw InputError(config.sourceFile, "feet",
                     "a quadruped whose four legs the trot can drive: " +
                         (config.legsError.empty() ? std::string("no leg description") : config.legsError));
  if (!config.hasKneeModel())
    throw InputError(config.sourceFile, "knee_spring",
                     "a knee spring on every leg (series, or emulated by direct-drive knees: knee_actuation: direct)");
  direct_ = config.kneeActuation == KneeActuation::Direct;
  for (int f = 0; f < 4; ++f) {
    Leg& L = legs_[f];
    const LegDescription& D = config.legs[f];
    L.desc = &D;
    L.abad = D.joint[0];
    L.hip = D.joint[1];
    L.knee = D.joint[2];
    L.hipPos = D.root;
    L.rootOffset = D.root - D.chain.abadOrigin;
    L.front = D.front;
    L.pair = D.pair;
    for (size_t k = 0; k < config.knees.size(); ++k)
      if (config.knees[k] == D.chain.body[2]) L.kneeSlot = static_cast<int>(k);
    if (L.kneeSlot < 0)
      throw InputError(config.sourceFile, "knee_spring.joints",
                       "every leg's knee (" + model.bodies[D.chain.body[2]].jointName + " is missing)");
    if (config.standPose.size() == model.numJoints())
      for (int i = 0; i < 3; ++i) L.standGuess[i] = config.standPose[D.joint[i]];
  }
  for (int f = 0; f < 4; ++f)
    for (int g = 0; g < 4; ++g)
      if ((legs_[g].hipPos - Vec3(legs_[f].hipPos.x(), -legs_[f].hipPos.y(), legs_[f].hipPos.z())).norm() < 1e-9)
        mirrorFoot_[f] = g;
  double front = 0, hind = 0;
  for (const Leg& L : legs_) (L.front ? front : hind) += L.hipPos.x() / 2;
  hipSpanX_ = front - hind;
  groundMass_ = p_.groundMass > 0 ? p_.groundMass : groundMassHeuristic(model);
  tauKnown_ = Eigen::VectorXd::Zero(model.numJoints());
  tauPassive_ = Eigen::VectorXd::Zero(model.numJoints());
  oldOut_.resize(model, config);
  for (const auto& col : kTelemetry) telemetryNames_.emplace_back(col.name);
  telemetryRow_.assign(telemetryNames_.size(), 0.0);
  s_.phase.setTimings(phaseTimings());
}

PhaseTimings TrotController::phaseTimings() const {
  return {p_.debounce, p_.firmSlipSpeed, p_.firmTime, p_.firmMaxTime, p_.minStance, p_.extendLead};
}

double TrotController::kneeSpringTorque(int leg, const RobotState& x) const {
  const Leg& L = legs_[leg];
  return config_.kneeSpringTorque(L.kneeSlot, x.q[7 + L.knee], x.nu[6 + L.knee], s_.deltaEst[L.kneeSlot]);
}

double TrotController::kneeFlexion(int leg, double qKnee) const {
  return config_.kneeFlexion(legs_[leg].kneeSlot, qKnee);
}

double TrotController::touchdownLength(int f) const {
  return p_.legLengthTd + (legs_[f].front ? -0.5 : 0.5) * p_.tdLengthSplit;
}

// The heading-frame leg vector from the leg's root to the foot (model/robot_description.hpp), its leg angle, lateral
// angle and length, from the foot's position in the torso frame.
Vec3 TrotController::legKinematics(int leg, const Vec3& foot, const Mat3& Rrp, double& phi, double& a,
                                   double& r) const {
  const Vec3 d = Rrp * (foot - legs_[leg].desc->root);
  r = d.norm();
  phi = std::asin(std::clamp(d.x() / r, -1.0, 1.0));
  a = std::atan2(d.y(), -d.z());
  return d;
}

// Joint angles that put the foot at leg angle phi, lateral angle a and length r from the root (heading frame): the
// closed form on an in-line leg, else Newton steps from the current joint angles (the stand pose when the knee is
// near straight, so the knee stays on its branch).
void TrotController::legInverse(int leg, const Mat3& Rrp, double phi, double a, double r, double& qa, double& qh,
                                double& qk, const RobotState* x) const {
  const Leg& L = legs_[leg];
  const double cphi = std::cos(phi);
  const Vec3 dH(r * std::sin(phi), r * cphi * std::sin(a), -r * cphi * std::cos(a));
  const Vec3 d = Rrp.transpose() * dH;
  Vec3 guess = L.standGuess;
  if (x) {
    const Vec3 now(x->q[7 + L.abad], x->q[7 + L.hip], x->q[7 + L.knee]);
    if (kneeFlexion(leg, now[2]) > 0.1) guess = now;
  }
  const bool atRoot = L.rootOffset.isZero(0);
  const LegInverseResult res = gaittune::legInverse(L.desc->chain, atRoot ? d : Vec3(L.rootOffset + d), guess, true, 12,
                                                    1e-12, atRoot ? r : 0.0);
  qa = res.q[0];
  qh = res.q[1];
  qk = res.q[2];
}

// Each leg's angles, and the height of its foot sphere's lowest point above z = 0: base height, the hip's height,
// and the leg vector's vertical component (yaw does not change it, so the heading-frame leg vector serves). The
// feet come from the whole tree's kinematics in the torso frame, which the stance's Tables 1-2 then reuse.
void TrotController::senseLegs(const RobotState& x, const Torso& t) {
  taskFrameKinematics(model_, ws_, x.q, x.nu);
  for (int f = 0; f < 4; ++f) {
    LegNow& n = legNow_[f];
    const int b = model_.frames[config_.feet[f]].body;
    const Vec3 foot = ws_.p1[b] + ws_.R1[b] * model_.frames[config_.feet[f]].X_body.r;
    const Vec3 d = legKinematics(f, foot, t.Rrp, n.phi, n.a, n.r);
    n.sole = x.q[2] + (t.R * legs_[f].hipPos).z() + d.z() - config_.footRadius;  // root
  }
}

// The ground as the plane through the feet's latest contacts, level across the heading and sloping along it by the
// fore-hind difference of those heights over the hips' fore-aft distance. Why the latest contacts: in flight, where
// the apex is measured, no foot touches, and a trot's four latest contacts surround the torso.
double TrotController::groundUnder() const {
  return (s_.groundZ[0] + s_.groundZ[1] + s_.groundZ[2] + s_.groundZ[3]) / 4;
}

double TrotController::groundSlope() const {
  return ((s_.groundZ[0] + s_.groundZ[1]) - (s_.groundZ[2] + s_.groundZ[3])) / (2 * hipSpanX_);
}

double TrotController::groundAt(int leg) const { return groundUnder() + groundSlope() * legs_[leg].hipPos.x(); }

TrotController::Torso TrotController::torsoOf(const RobotState& x) {
  Torso t;
  t.R = x.baseOrientation().normalized().toRotationMatrix();
  const Mat3& R = t.R;
  const Vec3 e = eulerZYX(R);
  t.gamma = e[0], t.beta = e[1], t.psi = e[2];
  // R = Rz(psi) Ry(beta) Rx(gamma): the first column's horizontal part is cos(beta) (cos psi, sin psi) and the last
  // row cos(beta) (.., sin gamma, cos gamma), so the heading rotation and the Euler rates need no trigonometry.
  const double cb = std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0));
  const bool upright = cb > 1e-12;  // pitched +-90 deg the heading is undefined; the torso has fallen by then
  const double cpsi = upright ? R(0, 0) / cb : 1.0, spsi = upright ? R(1, 0) / cb : 0.0;
  t.Rrp.row(0) = cpsi * R.row(0) + spsi * R.row(1);  // Rz(-psi) R
  t.Rrp.row(1) = cpsi * R.row(1) - spsi * R.row(0);
  t.Rrp.row(2) = R.row(2);
  const Vec3 w = x.nu.head<3>();
  t.vW = R * x.nu.segment<3>(3);
  t.vH = Vec3(cpsi * t.vW.x() + spsi * t.vW.y(), -spsi * t.vW.x() + cpsi * t.vW.y(), t.vW.z());
  t.omegaZ = (R * w).z();
  const double tb = upright ? -R(2, 0) / cb : 0.0, cg = upright ? R(2, 2) / cb : 1.0, sg = upright ? R(2, 1) / cb : 0.0;
  t.gammaDot = w.x() + sg * tb * w.y() + cg * tb * w.z();
  t.betaDot = cg * w.y() - sg * w.z();
  return t;
}

void TrotController::reset(const RobotState& x, double time) {
  TrotState& s = s_;
  s = TrotState{};
  s.phase.setTimings(phaseTimings());
  s.t0 = time;
  s.phase.reset(time, 0);
  s.prevContact.fill(true);
  s.energy = p_.thrustEnergy;
  s.rollDes = s.pitchDes = std::nan("");
  const Torso t = torsoOf(x);
  senseLegs(x, t);
  // The start stands on its feet: their soles are the first ground contacts.
  for (int f = 0; f < 4; ++f) s.groundZ[f] = legNow_[f].sole;
  s.hMax = s.lastApex = x.q[2] - groundUnder();
  s.headingRef = s.psi = t.psi;  // a run holds the heading it starts on unless asked otherwise
  s.betaD = p_.pitchNominal - std::atan(groundSlope());
  for (int f = 0; f < 4; ++f) {
    const Leg& L = legs_[f];
    // The knee actuators start holding the stand pose (the spring carrying a quarter of the weight).
    const double th = x.q[7 + L.knee];
    // Foot under the hip: the knee carries F * L2 sin(theta / 2) on an in-line leg, F a quarter of the weight;
    // elsewhere the knee's column of the leg Jacobian gives the moment arm.
    const double load = model_.totalMass() * model_.gravity.norm() / 4;
    const LegChain& C = L.desc->chain;
    double lever;
    if (C.inLine) {
      lever = C.shank * std::sin(kneeFlexion(f, th) / 2);
    } else {
      Vec3 p;
      Mat3 J;
      legFootJacobian(C, Vec3(x.q[7 + L.abad], x.q[7 + L.hip], th), p, J);
      lever = config_.kneeSign[L.kneeSlot] * J.col(2).z();  // knee torque per unit upward foot force, as flexion
    }
    s.deltaEst[L.kneeSlot] = s.deltaCmd[L.kneeSlot] =
        kneeFlexion(f, th) - config_.kneeRest[L.kneeSlot] - load * lever / config_.spring.stiffness;
    SwingPlan& sw = s.swing[f];
    sw.phi0 = legNow_[f].phi, sw.a0 = legNow_[f].a, sw.r0 = legNow_[f].r;
    sw.rCmd = sw.r0;
    sw.phiTd = sw.phi0;
    sw.aTd = sw.a0;
  }
  for (int f = 0; f < 4; ++f) s.deltaTd[f] = s.deltaEst[legs_[f].kneeSlot];
  // Pair 0 starts in stance: torso control holds the start attitude, level at the end of the first stance.
  s.rollSpline[0] = {time, p_.stanceTime, t.gamma, 0, 0, 0};
  s.pitchSpline[0] = {time, p_.stanceTime, t.beta, 0, s.betaD, 0};
  s.splineOn[0] = true;
  diag_ = {};
  tel_ = {};
}

// Raibert placement for the pair about to land: neutral point v T_st / 2 plus proportional and integral terms
// on the forward speed error; laterally a proportional law about a nominal, the placement a commanded lateral
// speed and yaw rate ask for (each hip moves at v_y + omega x_hip in a turn; step.lateral_neutral_gain times
// that T_st / 2; and the feet toward the turn's centre for its centripetal acceleration v_x omega, as far as a
// pendulum of the flight height leans for it, times step.k_centripetal), and fore/hind lateral scissoring on the
// yaw-rate error. The nominal is zero without steering commands.
void TrotController::planTouchdown(int pair, const Vec3& vH, double omegaZ) {
  const double T = p_.stanceTime;
  const double x = p_.neutralGain * vH.x() * T / 2 + p_.kVx * (vH.x() - s_.speedCmd) + s_.iVx;
  const double ey = vH.y() - s_.lateralCmd;
  const double lean = p_.kCentripetal * p_.heightTof * s_.speedCmd * s_.yawRateCmd / model_.gravity.norm();
  const double yBase = p_.neutralGain * ey * T / 2 + p_.kVy * ey + p_.lateralNeutralGain * s_.lateralCmd * T / 2 - lean;
  const double turn = p_.lateralNeutralGain * s_.yawRateCmd * T / 2;
  for (int f : GaitPhaseMachine::kPairFeet[pair]) {
    SwingPlan& sw = s_.swing[f];
    const Vec3& hip = legs_[f].hipPos;
    const double y = yBase + turn * hip.x() + (legs_[f].front ? 1 : -1) * p_.kYaw * (omegaZ - s_.yawRateCmd);
    touchdownAngles(x - p_.neutralGain * s_.yawRateCmd * T / 2 * hip.y(), y, touchdownLength(f), p_.maxTdAngle,
                    sw.phiTd, sw.aTd);
  }
  tel_.footTargetXM = x;
}

// The commands of this step: each speed ramps from its value when the schedule's step began toward the step's, at
// gait.accel (the yaw-rate command at gait.yaw_accel). Heading: a rate command integrates into the heading
// reference (the commanded path's heading), a heading mode's target replaces it. In heading mode the rate the laws
// regulate to is gait.k_heading times the heading error (clamped to gait.yaw_rate_max, rate-limited at
// gait.yaw_accel), so a straight run holds its heading and a turn ends on the heading asked for, without a stiff
// yaw damper; in rate mode it is the command itself (a heading error there would be a neutral mode of the stride
// map, multiplier 1, since nothing in a rate command says which heading is right).
void TrotController::updateCommands(double time, const Torso& t) {
  const int k = commands_.indexAt(time - s_.t0);
  const CommandStep& c = commands_.step(k);
  if (k != s_.commandStep) {
    s_.commandStep = k;
    s_.rampStart = s_.t0 + c.t;
    s_.rampFrom = {s_.speedCmd, s_.lateralCmd, s_.yawRateFf};
  }
  const double tau = std::max(0.0, time - s_.rampStart);
  auto ramp = [tau](double from, double to, double a) { return from + std::clamp(to - from, -a * tau, a * tau); };
  s_.speedCmd = ramp(s_.rampFrom[0], c.vx, p_.accel);
  s_.lateralCmd = ramp(s_.rampFrom[1], c.vy, p_.accel);
  s_.yawRateFf = c.headingMode() ? 0.0 : ramp(s_.rampFrom[2], c.wz, p_.yawAccel);
  s_.headingRef = c.headingMode() ? c.heading : s_.headingRef + s_.yawRateFf * dt_;
  s_.psi = t.psi;
  if (!c.headingMode()) {
    s_.yawRateCmd = s_.yawRateFf;
    return;
  }
  const double want = std::clamp(p_.kHeading * wrapAngle(s_.headingRef - t.psi), -p_.yawRateMax, p_.yawRateMax);
  s_.yawRateCmd += std::clamp(want - s_.yawRateCmd, -p_.yawAccel * dt_, p_.yawAccel * dt_);
}

// The leg vector (r sin phi, r cos phi sin a, -r cos phi cos a) of legInverse puts the foot x = r sin phi ahead of
// and y = r cos phi sin a beside the root: phi from x, then a from y on the leg's projection r cos phi (asin(y / r)
// landed short by 1 - cos phi, 17 % at phi = 0.6 rad).
void TrotController::touchdownAngles(double x, double y, double r, double maxAngle, double& phi, double& a) {
  phi = std::clamp(std::asin(std::clamp(x / r, -1.0, 1.0)), -maxAngle, maxAngle);
  a = std::clamp(std::asin(std::clamp(y / (r * std::cos(phi)), -1.0, 1.0)), -maxAngle, maxAngle);
}

// Thrust energy for the coming stance from the apex (TOF) height above the ground, rate-limited; pitch/roll
// set-points, the pitch the ground's (nose up uphill).
void TrotController::planStep(double apex) {
  s_.lastApex = apex;
  const double want = std::clamp(p_.thrustEnergy + p_.kHeight * (p_.heightTof - apex), 0.0, p_.thrustMax);
  s_.energy += std::clamp(want - s_.energy, -p_.thrustRate, p_.thrustRate);
  s_.betaD = p_.pitchNominal - std::atan(groundSlope());
  s_.gammaD = 0;
}

PhaseInput TrotController::phaseInput(double time, const ContactReadings& c, double vz) const {
  PhaseInput in;
  in.time = time;
  in.dt = dt_;
  for (int f = 0; f < 4; ++f) {
    in.contact[f] = c.feet[f].inContact;
    in.slip[f] = c.feet[f].slipSpeed;
  }
  in.vz = vz;
  in.expectedStance = p_.stanceTime;
  for (int f = 0; f < 4; ++f) {
    if (in.contact[f] == s_.prevContact[f]) continue;
    double a = 1;  // fraction of the step before the change
    if (in.contact[f]) {
      // Touchdown: the sole's height above the ground plane crossing zero between the two steps.
      const double sole = legNow_[f].sole - groundAt(f);
      a = s_.prevSole[f] > sole ? s_.prevSole[f] / (s_.prevSole[f] - sole) : 1;
    } else {
      // Liftoff: the normal force extrapolated to zero from the last two steps with contact.
      a = s_.prevFn2[f] > s_.prevFn[f] ? s_.prevFn[f] / (s_.prevFn2[f] - s_.prevFn[f]) : 1;
    }
    in.contactLag[f] = (1 - std::clamp(a, 0.0, 1.0)) * dt_;
  }
  return in;
}

void TrotController::compute(double time, const RobotState& x, const ContactReadings& c, Commands& out) {
  // The step's events, on a copy of the phase machine: with one, the previous phase's law holds for the part of
  // the step before it (top of flight is only planning, a continuous function of the state).
  const Torso t = torsoOf(x);
  senseLegs(x, t);
  GaitPhaseMachine probe = s_.phase;
  const double a = probe.update(phaseInput(time, c, t.vW.z())).oldShare;
  if (a <= 0) {
    computeLaw(time, x, c, t, out, false);
    return;
  }
  const TrotState before = s_;  // plain data: copied in place, no allocation
  oldOut_.tau = out.tau;
  oldOut_.kneeDelta = out.kneeDelta;
  computeLaw(time, x, c, t, oldOut_, true);
  s_ = before;
  computeLaw(time, x, c, t, out, false);
  out.tau = a * oldOut_.tau + (1 - a) * out.tau;
  const auto& sp = config_.spring;
  for (int k = 0; k < out.kneeDelta.size(); ++k) {  // (direct-drive knees: the blend is in tau)
    out.kneeDelta[k] = a * oldOut_.kneeDelta[k] + (1 - a) * out.kneeDelta[k];
    const double step =
        std::clamp(out.kneeDelta[k] - before.deltaEst[k], -sp.deltaRateMax * dt_, sp.deltaRateMax * dt_);
    s_.deltaEst[k] = std::clamp(before.deltaEst[k] + step, sp.deltaMin, sp.deltaMax);
  }
}

void TrotController::computeLaw(double time, const RobotState& x, const ContactReadings& c, const Torso& t,
                                Commands& out, bool freeze) {
  updateCommands(time, t);
  if (gains_.size() > 1) {  // the schedule's gains at this step's command (the phase machine's timings with them)
    gains_.at(s_.speedCmd, s_.lateralCmd, s_.yawRateCmd, p_);
    s_.phase.setTimings(phaseTimings());
  }
  const PhaseInput in = phaseInput(time, c, t.vW.z());
  static const PhaseEvents kNone{};
  const PhaseEvents& ev = freeze ? kNone : s_.phase.update(in);
  if (!freeze) {
    trackGround(c);
    s_.stepDistance += t.vH.x() * dt_;  // the integral of the forward speed, per step
  }
  const double height = x.q[2] - groundUnder();
  s_.hMax = std::max(s_.hMax, height);

  if (ev.tof) onTopOfFlight(height, t);
  for (int p = 0; p < 2; ++p) {
    if (ev.touchdown[p]) onTouchdown(p, time, height, ev.noFlight, t);
    if (ev.liftoff[p]) onLiftoff(p);
    if (ev.extend[p])
      for (int f : GaitPhaseMachine::kPairFeet[p]) {
        s_.swing[f].rExt0 = s_.swing[f].rCmd;
        s_.swing[f].tExtend = s_.phase.phaseStart(p);
      }
    if (ev.firm[p]) onFirm(p, in.expectedStance, t);
  }
  swingLegs(time, x, t, out);
  stanceKnees(time, x, freeze);
  updateKneeModel(out);
  stanceTorso(time, x, c, t, out);
  // Direct-drive knees: the motors emulate the spring at the modelled set-point, except where the OSC solved them.
  if (direct_)
    for (int f = 0; f < 4; ++f)
      if (legs_[f].pair != oscSolvedPair_) out.tau[legs_[f].knee] += kneeSpringTorque(f, x);
  if (!freeze) record(in, ev.tof);
}

// The soles' heights, for the next step's event interpolation, and the ground plane from the feet in contact.
// Heights are tracked through the stance, not sampled at touchdown: a sample depends on which 1 ms step the
// touchdown falls in, which made the stride map rough.
void TrotController::trackGround(const ContactReadings& c) {
  for (int f = 0; f < 4; ++f) {
    s_.prevSole[f] = legNow_[f].sole - groundAt(f);  // (the plane before this step's update)
    s_.prevFn2[f] = s_.prevFn[f];
    s_.prevFn[f] = c.feet[f].force_W.z();
    s_.prevContact[f] = c.feet[f].inContact;
  }
  for (int f = 0; f < 4; ++f)
    if (c.feet[f].inContact) s_.groundZ[f] = legNow_[f].sole;
}

// Top of flight: the thrust of the coming stance, and the landing pair's targets frozen (the pair that has swung
// longer).
void TrotController::onTopOfFlight(double height, const Torso& t) {
  planStep(height);
  const int landing = s_.phase.liftoffTime(0) <= s_.phase.liftoffTime(1) ? 0 : 1;
  planTouchdown(landing, t.vH, t.omegaZ);
  for (int f : GaitPhaseMachine::kPairFeet[landing]) s_.swing[f].frozen = true;
}

// Touchdown of pair p: the speed integral on the mean forward speed since the previous touchdown (a trot's speed
// dips and recovers within a step, so regulating the touchdown sample would leave the mean off the command), and
// the knee springs at rest at the planned touchdown length (a knee still flexed from swing is then preloaded).
void TrotController::onTouchdown(int p, double time, double height, bool noFlight, const Torso& t) {
  if (noFlight) planStep(s_.hMax);  // a step without flight: plan now, apex = highest point since last touchdown
  s_.hMax = height;
  double v = t.vH.x();
  const double tTd = s_.phase.touchdownTime(p), tPrev = std::max(s_.phase.touchdownTime(1 - p), s_.t0);
  const double afterTouchdown = t.vH.x() * (time - tTd);  // this step's part after the event: the next step's
  if (tTd - tPrev > 1e-3) v = (s_.stepDistance - afterTouchdown) / (tTd - tPrev);
  s_.stepDistance = afterTouchdown;
  s_.iVx = std::clamp(s_.iVx + p_.kiVx * (v - s_.speedCmd), -p_.iVxMax, p_.iVxMax);
  const auto& feet = GaitPhaseMachine::kPairFeet[p];
  for (int f : feet) {
    double qa, qh, qk;
    legInverse(f, Mat3::Identity(), 0, 0, touchdownLength(f), qa, qh, qk);
    s_.deltaTd[f] = kneeFlexion(f, qk) - config_.kneeRest[legs_[f].kneeSlot] - p_.tdPreload;
  }
  s_.thrustDelta[p] = 0;
  s_.thrustDone[p] = s_.compressing[p] = s_.splineOn[p] = false;
  for (int f : feet) s_.swing[f].frozen = false;
}

void TrotController::onLiftoff(int p) {
  for (int f : GaitPhaseMachine::kPairFeet[p]) {
    SwingPlan& sw = s_.swing[f];
    sw.phi0 = legNow_[f].phi, sw.a0 = legNow_[f].a, sw.r0 = legNow_[f].r;
    sw.rCmd = sw.r0;
    sw.frozen = false;
  }
  s_.splineOn[p] = false;
}

// A firm foothold: the torso's roll and pitch splines from now to the set-points over the rest of the stance.
void TrotController::onFirm(int p, double expectedStance, const Torso& t) {
  const double tFirm = s_.phase.phaseStart(p);
  const double Trem = std::max(expectedStance - (tFirm - s_.phase.touchdownTime(p)), p_.splineMin);
  s_.rollSpline[p] = {tFirm, Trem, t.gamma, t.gammaDot, s_.gammaD, 0};
  s_.pitchSpline[p] = {tFirm, Trem, t.beta, t.betaDot, s_.betaD - p_.pitchCentre * (t.beta - s_.betaD), 0};
  s_.splineOn[p] = true;
}

// Swing legs: PD servos on the joint angles of the planned leg angle / length; knees through their springs. In the
// last swing.retraction_time before the expected touchdown the swing leg sweeps back at swing.retraction of the
// torso's forward speed (1: the foot lands at rest on the ground), held that far ahead before. Why: a foot that
// lands sliding skids and sticks, and that stick-slip makes the stride map wander.
void TrotController::swingLegs(double time, const RobotState& x, const Torso& t, Commands& out) {
  out.tau.setZero();
  for (int p = 0; p < 2; ++p) {
    if (s_.phase.onGround(p)) continue;
    if (!s_.swing[GaitPhaseMachine::kPairFeet[p][0]].frozen) planTouchdown(p, t.vH, t.omegaZ);
    const double tLo = s_.phase.liftoffTime(p);
    const double s = smooth((time - tLo) / std::max(1e-3, p_.swingFraction * p_.stanceTime));
    for (int f : GaitPhaseMachine::kPairFeet[p]) {
      SwingPlan& sp = s_.swing[f];
      const Leg& L = legs_[f];
      double phi = sp.phi0 + (sp.phiTd - sp.phi0) * s;
      const double a = sp.a0 + (sp.aTd - sp.a0) * s;
      const double rTd = touchdownLength(f);
      const bool extending = s_.phase.pair(p) != PairPhase::Swing;
      if (!extending)
        sp.rCmd = sp.r0 + (rTd - p_.retract - sp.r0) * smooth((time - tLo) / p_.retractTime);
      else
        sp.rCmd = sp.rExt0 + (rTd - sp.rExt0) * smooth((time - sp.tExtend) / p_.extendTime);
      // phi ahead by the sweep still to come, phiRate the sweep (foot speed -k v_x). The offset comes in with the
      // swing (s), so that the target does not jump when the extension begins.
      double phiRate = 0;
      if (p_.retraction > 0) {
        double tau = p_.retractionTime;  // before the extension: the whole sweep still to come
        if (extending) {
          // Time to touchdown: the sole, at the touchdown length, falling with the torso's vertical speed.
          const double h = legNow_[f].sole - (rTd - sp.rCmd) * std::cos(sp.phiTd) * std::cos(sp.aTd) - groundAt(f);
          const double g = -model_.gravity.z(), vz = t.vW.z();
          tau = (vz + std::sqrt(std::max(0.0, vz * vz + 2 * g * std::max(h, 0.0)))) / g;
        }
        const double rate = p_.retraction * t.vH.x() / (rTd * std::cos(sp.phiTd));
        phi += s * rate * std::min(tau, p_.retractionTime);
        if (tau < p_.retractionTime) phiRate = -s * rate;
      }
      double qa, qh, qk;
      legInverse(f, t.Rrp, phi, a, sp.rCmd, qa, qh, qk, &x);
      out.tau[L.abad] = p_.kpAbad * (qa - x.q[7 + L.abad]) - p_.kdAbad * x.nu[6 + L.abad];
      out.tau[L.hip] = p_.kpHip * (qh - x.q[7 + L.hip]) - p_.kdHip * x.nu[6 + L.hip];
      if (phiRate != 0) {
        // The hip rate that sweeps phi at phiRate (the joint's sign and scale from the leg inverse).
        constexpr double kEps = 1e-4;
        double qa2, qh2, qk2;
        legInverse(f, t.Rrp, phi + kEps, a, sp.rCmd, qa2, qh2, qk2, &x);
        out.tau[L.hip] += p_.kdHip * phiRate * (qh2 - qh) / kEps;
      }
      out.tau[L.knee] = p_.kpKnee * (qk - x.q[7 + L.knee]) - p_.kdKnee * x.nu[6 + L.knee];
      s_.deltaCmd[L.kneeSlot] = kneeFlexion(f, qk) - config_.kneeRest[L.kneeSlot];
    }
  }
}

// Stance knees: spring at rest at touchdown; at maximum compression (the knee rate's zero crossing, not before
// min_stance) the thrust drop of delta, E/2 per knee.
void TrotController::stanceKnees(double time, const RobotState& x, bool freeze) {
  for (int p = 0; p < 2; ++p) {
    if (!s_.phase.onGround(p)) continue;
    const auto& feet = GaitPhaseMachine::kPairFeet[p];
    const double rate = 0.5 * (config_.kneeSign[legs_[feet[0]].kneeSlot] * x.nu[6 + legs_[feet[0]].knee] +
                               config_.kneeSign[legs_[feet[1]].kneeSlot] * x.nu[6 + legs_[feet[1]].knee]);
    const bool early = time - s_.phase.touchdownTime(p) < p_.minStance;
    if (rate > 0) s_.compressing[p] = true;
    double before = 0;  // share of this step before the thrust began
    if (!freeze && !s_.thrustDone[p] && s_.compressing[p] && !early && rate <= 0) {
      s_.thrustDone[p] = true;
      double d = 0;
      for (int f : feet) {
        const double comp =
            std::max(0.0, kneeFlexion(f, x.q[7 + legs_[f].knee]) - config_.kneeRest[legs_[f].kneeSlot] - s_.deltaTd[f]);
        d += -comp + std::sqrt(comp * comp + s_.energy / config_.spring.stiffness);
      }
      s_.thrustDelta[p] = d / 2;
      const double aRate = s_.prevRate[p] > 0 ? s_.prevRate[p] / (s_.prevRate[p] - rate) : 0;
      const double aEarly = (s_.phase.touchdownTime(p) + p_.minStance - (time - dt_)) / dt_;
      before = std::clamp(std::max(aRate, aEarly), 0.0, 1.0);
    }
    for (int f : feet) s_.deltaCmd[legs_[f].kneeSlot] = s_.deltaTd[f] - (1 - before) * s_.thrustDelta[p];
    if (!freeze) s_.prevRate[p] = rate;
  }
}

// The controller's model of the delta actuators (the same rate limit and travel as the simulated ones).
void TrotController::updateKneeModel(Commands& out) {
  const auto& sp = config_.spring;
  for (int k = 0; k < 4; ++k) {
    s_.deltaCmd[k] = std::clamp(s_.deltaCmd[k], sp.deltaMin, sp.deltaMax);
    const double step = std::clamp(s_.deltaCmd[k] - s_.deltaEst[k], -sp.deltaRateMax * dt_, sp.deltaRateMax * dt_);
    s_.deltaEst[k] = std::clamp(s_.deltaEst[k] + step, sp.deltaMin, sp.deltaMax);
    if (!direct_) out.kneeDelta[k] = s_.deltaCmd[k];
  }
}

// Stance legs: damping until the foothold is firm, then torso control of the pair that touched down last.
void TrotController::stanceTorso(double time, const RobotState& x, const ContactReadings& c, const Torso& t,
                                 Commands& out) {
  oscSolvedPair_ = -1;
  diag_.active = false;
  diag_.pair = -1;
  s_.rollDes = s_.pitchDes = std::nan("");
  int controlled = -1;
  for (int p = 0; p < 2; ++p) {
    if (!s_.phase.onGround(p)) continue;
    const bool on = s_.phase.pair(p) == PairPhase::Stance && s_.splineOn[p];
    if (on && (controlled < 0 || s_.phase.touchdownTime(p) > s_.phase.touchdownTime(controlled))) controlled = p;
    for (int f : GaitPhaseMachine::kPairFeet[p]) {
      const Leg& L = legs_[f];
      out.tau[L.abad] = -p_.tdDamping * x.nu[6 + L.abad];
      out.tau[L.hip] = -p_.tdDamping * x.nu[6 + L.hip];
    }
  }
  if (controlled < 0) return;
  double gd, gdd, bd, bdd;
  s_.rollSpline[controlled].eval(time, gd, gdd);
  s_.pitchSpline[controlled].eval(time, bd, bdd);
  s_.rollDes = gd;
  s_.pitchDes = bd;
  diag_.active = true;
  diag_.pair = controlled;
  if (mode_ == StanceMode::HipTorque) {
    stanceHip(controlled, t, gd, gdd, bd, bdd, out);
    return;
  }
  diag_.xddDesired[0] = p_.kRoll * (gd - t.gamma) + p_.kdRoll * (gdd - t.gammaDot);  // Eq. 51
  diag_.xddDesired[1] = p_.kPitch * (bd - t.beta) + p_.kdPitch * (bdd - t.betaDot);  // Eq. 52
  stanceOsc(controlled, x, c, out);
}

// Eqs. 56-57, signed so that a positive error torques the torso back (the joint's reaction on the torso is -tau
// about x / y; a joint whose axis points the other way gets the opposite sign); plus fore/hind ab/ad yaw-rate
// damping.
void TrotController::stanceHip(int pair, const Torso& t, double gd, double gdd, double bd, double bdd, Commands& out) {
  for (int f : GaitPhaseMachine::kPairFeet[pair]) {
    const Leg& L = legs_[f];
    out.tau[L.abad] = L.desc->sign[0] * (p_.hipKRoll * (t.gamma - gd) + p_.hipKdRoll * (t.gammaDot - gdd) +
                                         (L.front ? 1 : -1) * p_.hipKYaw * (t.omegaZ - s_.yawRateCmd));
    out.tau[L.hip] = L.desc->sign[1] * (p_.hipKPitch * (t.beta - bd) + p_.hipKdPitch * (t.betaDot - bdd));
  }
}

// Eqs. 53-55 for the stance pair p: passive accelerations from the knee springs alone, desired roll/pitch
// accelerations (already in diag_.xddDesired[0..1]), stance ab/ad + hip torques by the truncated pseudoinverse.
void TrotController::stanceOsc(int p, const RobotState& x, const ContactReadings& c, Commands& out) {
  const int nj = model_.numJoints();
  std::array<int, 4> frames{};
  std::array<Vec3, 4> forces{}, offsets{};
  int n = 0;
  // The contact point of foot f: its sphere's point along the sensed ground normal, -r n from the centre (the
  // sphere's lowest point on flat ground; world z when the foot reads no contact).
  auto contactOffset = [&](int f) {
    const Vec3 nrm = c.feet[f].inContact ? c.feet[f].normal_W : Vec3::UnitZ();
    return Vec3(-config_.footRadius * nrm);
  };
  if (mode_ == StanceMode::OscClosed) {
    // Pinned at each stance foot's contact point now (the material point the sphere rolls on), not at its centre.
    for (int f : GaitPhaseMachine::kPairFeet[p])
      if (s_.phase.footContact(f)) frames[n] = config_.feet[f], offsets[n++] = contactOffset(f);
    if (n == 0)
      for (int f : GaitPhaseMachine::kPairFeet[p]) frames[n] = config_.feet[f], offsets[n++] = contactOffset(f);
    const ContactSet cs{std::span<const int>(frames.data(), n), {}, std::span<const Vec3>(offsets.data(), n)};
    oscClosedRecursive(model_, ws_, cs, groundMass_, os_);  // kinematics from senseLegs
  } else {
    // The sensed forces at their contact points (their moment about the sphere's centre included).
    for (int f = 0; f < 4; ++f)
      if (c.feet[f].inContact) {
        frames[n] = config_.feet[f];
        offsets[n] = contactOffset(f);
        forces[n++] = c.feet[f].force_W;
      }
    const ContactSet cs{std::span<const int>(frames.data(), n), std::span<const Vec3>(forces.data(), n),
                        std::span<const Vec3>(offsets.data(), n)};
    oscOpenRecursive(model_, ws_, cs, os_);  // kinematics from senseLegs
  }
  // Known joint torques: the swing servos (already in out.tau) and every knee's spring.
  tauKnown_.setZero();
  tauPassive_.setZero();
  for (int f = 0; f < 4; ++f) {
    const Leg& L = legs_[f];
    const double spring = kneeSpringTorque(f, x) + out.tau[L.knee];
    // Direct-drive knees of the stance pair are in S_st too (all six stance joints): Eq. 55 solves for their torque
    // on top of the emulated spring, which stays known. Why on top: a diagonal pair of point feet cannot turn the
    // torso about the line through them, so A has rank 5 and the truncated solve zeroes that direction; solving
    // for the whole knee torque would let it drop the leg spring's support with it.
    tauKnown_[L.knee] = spring;
    if (L.pair == p) {
      tauPassive_[L.knee] = spring;
    } else {
      tauKnown_[L.abad] = out.tau[L.abad];
      tauKnown_[L.hip] = out.tau[L.hip];
    }
  }
  const auto JT = os_.JbarT.rightCols(nj);
  // Eq. 53: passive torso acceleration.
  const Vec6 rhsP = JT * tauPassive_ - os_.b;
  diag_.xddPassive = os_.Lambda.llt().solve(rhsP);  // Lambda~ is positive definite: no pivoting needed
  Vec6& xdd = diag_.xddDesired;
  xdd.tail<4>() = diag_.xddPassive.tail<4>();
  // Yaw: passive (the paper) plus rate damping; or, with stance.yaw_passive false, only the damping: on a leg plane
  // offset from the ab/ad axis the springs' passive yaw is not small.
  if (!p_.yawPassive) xdd[2] = 0;
  xdd[2] += -p_.kYawRate * (x.nu[2] - s_.yawRateCmd);
  // Eq. 55 with S_st = the stance legs' ab/ad and hip joints (series-spring knees), and their knees (direct drive).
  const int m = direct_ ? 6 : 4;
  StanceMatrix A(6, m);
  int col = 0;
  for (int f : GaitPhaseMachine::kPairFeet[p]) {
    const Leg& L = legs_[f];
    A.col(col) = JT.col(L.abad);
    diag_.stanceJoints[col++] = L.abad;
    A.col(col) = JT.col(L.hip);
    diag_.stanceJoints[col++] = L.hip;
    if (direct_) {
      A.col(col) = JT.col(L.knee);
      diag_.stanceJoints[col++] = L.knee;
    }
  }
  const Vec6 r = os_.Lambda * xdd + os_.b - JT * tauKnown_;
  double wts[6];
  p_.taskWeights(wts);
  StanceVector tau;
  diag_.numStanceJoints = m;
  diag_.svd = weightedTruncatedSolve(A, r, wts, p_.sigmaCut, tau);
  for (int k = 0; k < m; ++k) out.tau[diag_.stanceJoints[k]] = tau[k];
  if (direct_)
    for (int f : GaitPhaseMachine::kPairFeet[p]) out.tau[legs_[f].knee] += tauKnown_[legs_[f].knee];
  oscSolvedPair_ = p;
}

void TrotController::record(const PhaseInput& in, bool tof) {
  TrotTelemetry& T = tel_;
  T.phase = static_cast<double>(s_.phase.phase());
  T.pair0Phase = static_cast<double>(s_.phase.pair(0));
  T.pair1Phase = static_cast<double>(s_.phase.pair(1));
  T.torsoControl = diag_.active ? 1 : 0;
  T.tof = tof ? 1 : 0;
  T.rollDesRad = s_.rollDes;
  T.pitchDesRad = s_.pitchDes;
  T.rollDesDeg = s_.rollDes * 180 / M_PI;
  T.pitchDesDeg = s_.pitchDes * 180 / M_PI;
  T.steps = s_.phase.steps();
  T.noFlightSteps = s_.phase.noFlightSteps();
  T.thrustEnergyJ = s_.energy;
  T.apexHeightM = s_.lastApex;
  T.speedCmdMS = s_.speedCmd;
  T.lateralCmdMS = s_.lateralCmd;
  T.yawRateCmdRadS = s_.yawRateCmd;
  T.headingCmdRad = s_.headingRef;
  T.stanceTimeEstS = in.expectedStance;
  T.svdRank = diag_.active && mode_ != StanceMode::HipTorque ? diag_.svd.rank : 0;
  T.speedIntegralM = s_.iVx;
  for (size_t i = 0; i < telemetryRow_.size(); ++i) telemetryRow_[i] = T.*(kTelemetry[i].field);
}

namespace {
constexpr const char* kFootNames[] = {"lf", "rf", "lh", "rh"};
constexpr int kSwingMemory = 5;  // phi0, a0, r0, rExt0, extension age
// memory()'s length: speed integral, step distance, thrust energy, the swing plans, the knee models, the ground
// heights and the phase machine.
constexpr int kMemorySize = 3 + 4 * kSwingMemory + 4 + 4 + 2 + GaitPhaseMachine::kMemorySize;
}  // namespace

std::vector<std::string> TrotController::memoryNames() const {
  std::vector<std::string> n{"ctrl.speed_integral_m", "ctrl.step_distance_m", "ctrl.thrust_energy_j"};
  for (const char* f : kFootNames)
    for (const char* k : {".phi0_rad", ".a0_rad", ".r0_m", ".r_extend0_m", ".extend_age_s"})
      n.push_back(std::string("ctrl.") + f + k);
  for (const char* f : kFootNames) n.push_back(std::string("ctrl.") + f + ".delta_model_rad");
  for (const char* f : kFootNames) n.push_back(std::string("ctrl.") + f + ".ground_m");
  for (const char* k : {"ctrl.heading_error_rad", "ctrl.yaw_rate_cmd_rad_s"}) n.push_back(k);
  for (const char* p : {"pair0", "pair1"})
    for (const char* k : {".phase_age_s", ".touchdown_age_s", ".liftoff_age_s", ".last_stance_s"})
      n.push_back(std::string("phase.") + p + k);
  return n;
}

Eigen::VectorXd TrotController::memory(double time) const {
  Eigen::VectorXd m(kMemorySize);
  m[0] = s_.iVx;
  m[1] = s_.stepDistance;
  m[2] = s_.energy;
  int i = 3;
  for (int f = 0; f < 4; ++f) {
    const SwingPlan& sw = s_.swing[f];
    for (double v : {sw.phi0, sw.a0, sw.r0, sw.rExt0, time - sw.tExtend}) m[i++] = v;
  }
  for (int f = 0; f < 4; ++f) m[i++] = s_.deltaEst[legs_[f].kneeSlot];
  for (int f = 0; f < 4; ++f) m[i++] = s_.groundZ[f];
  // Relative, since the stride map's sections have no yaw; 0 in rate mode, where it steers nothing.
  m[i++] = s_.commandStep >= 0 && commands_.step(s_.commandStep).headingMode() ? wrapAngle(s_.headingRef - s_.psi) : 0;
  m[i++] = s_.yawRateCmd;
  s_.phase.memory(time, m.data() + i);
  return m;
}

void TrotController::setMemory(double time, const Eigen::Ref<const Eigen::VectorXd>& m) {
  if (m.size() != kMemorySize || !m.allFinite())
    throw InputError("", "controller memory", "a finite vector of memoryNames().size() values");
  s_.iVx = m[0];
  s_.stepDistance = m[1];
  s_.energy = m[2];
  int i = 3;
  for (int f = 0; f < 4; ++f) {
    SwingPlan& sw = s_.swing[f];
    sw.phi0 = m[i++];
    sw.a0 = m[i++];
    sw.r0 = m[i++];
    sw.rExt0 = m[i++];
    sw.tExtend = time - m[i++];
  }
  for (int f = 0; f < 4; ++f) s_.deltaEst[legs_[f].kneeSlot] = m[i++];
  for (int f = 0; f < 4; ++f) s_.groundZ[f] = m[i++];
  s_.psi = 0;              // the section's torso yaw
  s_.headingRef = m[i++];  // (overwritten at the next step in rate mode)
  s_.yawRateCmd = m[i++];
  s_.phase.setMemory(time, m.data() + i);
}

void TrotController::mirror() {
  auto negateSpline = [](CubicSpline& c) { c.p0 = -c.p0, c.v0 = -c.v0, c.p1 = -c.p1, c.v1 = -c.v1; };
  const TrotState was = s_;
  TrotState& s = s_;
  std::swap(s.prevRate[0], s.prevRate[1]);
  for (int f = 0; f < 4; ++f) {
    const int g = mirrorFoot_[f];
    s.prevSole[f] = was.prevSole[g], s.prevFn[f] = was.prevFn[g], s.prevFn2[f] = was.prevFn2[g];
    s.prevContact[f] = was.prevContact[g];
    s.swing[f] = was.swing[g];
    s.swing[f].a0 = -was.swing[g].a0;
    s.swing[f].aTd = -was.swing[g].aTd;
    s.deltaEst[legs_[f].kneeSlot] = was.deltaEst[legs_[g].kneeSlot];
    s.deltaCmd[legs_[f].kneeSlot] = was.deltaCmd[legs_[g].kneeSlot];
    s.deltaTd[f] = was.deltaTd[g];
    s.groundZ[f] = was.groundZ[g];
  }
  std::swap(s.thrustDelta[0], s.thrustDelta[1]);
  std::swap(s.compressing[0], s.compressing[1]);
  std::swap(s.thrustDone[0], s.thrustDone[1]);
  std::swap(s.splineOn[0], s.splineOn[1]);
  std::swap(s.rollSpline[0], s.rollSpline[1]);
  std::swap(s.pitchSpline[0], s.pitchSpline[1]);
  negateSpline(s.rollSpline[0]);
  negateSpline(s.rollSpline[1]);
  s.gammaD = -s.gammaD;
  s.rollDes = -s.rollDes;
  s.lateralCmd = -s.lateralCmd, s.yawRateFf = -s.yawRateFf, s.yawRateCmd = -s.yawRateCmd;
  s.headingRef = -s.headingRef, s.psi = -s.psi;
  s.rampFrom[1] = -s.rampFrom[1], s.rampFrom[2] = -s.rampFrom[2];
  s.phase.mirror();
  commands_ = commands_.mirrored();  // the mirrored robot is asked for the mirrored motion
}

bool TrotController::sameMode(const TrotController& o) const {
  for (int f = 0; f < 4; ++f)
    if (s_.swing[f].frozen != o.s_.swing[f].frozen) return false;
  return s_.phase.sameMode(o.s_.phase) && s_.compressing == o.s_.compressing && s_.thrustDone == o.s_.thrustDone &&
         s_.splineOn == o.s_.splineOn;
}

}  // namespace gaittune
