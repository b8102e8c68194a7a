#include "gaittune/control/trot_controller.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"

namespace gaittune {

namespace {
double smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}
Mat3 rotX(double a) {
  Mat3 R;
  const double c = std::cos(a), s = std::sin(a);
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}
Mat3 rotY(double a) {
  Mat3 R;
  const double c = std::cos(a), s = std::sin(a);
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}
// Z-Y-X Euler angles (roll gamma, pitch beta, yaw psi) of world <- base.
Vec3 eulerZYX(const Mat3& R) {
  return Vec3(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0)));
}
constexpr const char* kTelemetry[] = {"phase",
                                      "pair0_phase",
                                      "pair1_phase",
                                      "torso_control",
                                      "roll_des_rad",
                                      "pitch_des_rad",
                                      "tof",
                                      "steps",
                                      "no_flight_steps",
                                      "thrust_energy_j",
                                      "apex_height_m",
                                      "speed_cmd_m_s",
                                      "stance_time_est_s",
                                      "svd_rank",
                                      "foot_target_x_m",
                                      "speed_integral_m",
                                      "roll_des_deg",
                                      "pitch_des_deg"};
}  // namespace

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
                               StanceMode mode, double speed, double controlRate)
    : TrotBinding(model, config),
      p_(params),
      mode_(mode),
      speed_(speed),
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
  {
    double front = 0, hind = 0;
    for (const Leg& L : legs_) (L.front ? front : hind) += L.hipPos.x() / 2;
    hipSpanX_ = front - hind;
  }
  groundMass_ = p_.groundMass > 0 ? p_.groundMass : groundMassHeuristic(model);
  tauKnown_ = Eigen::VectorXd::Zero(model.numJoints());
  tauPassive_ = Eigen::VectorXd::Zero(model.numJoints());
  for (const char* n : kTelemetry) telemetryNames_.emplace_back(n);
  telemetry_.assign(telemetryNames_.size(), 0.0);
  phase_.setTimings({p_.debounce, p_.firmSlipSpeed, p_.firmTime, p_.firmMaxTime, p_.minStance, p_.extendLead,
                     p_.extendAtTof > 0.5, p_.continuousEvents > 0.5});
  if (p_.continuousEvents > 0.5) {
    scratch_.c = std::make_unique<TrotController>(*this);  // its own scratch stays empty (Scratch's copy)
    scratch_.out.resize(model, config);
  }
}

double TrotController::expectedStance() const {
  double last = 0;
  int n = 0;
  for (int p = 0; p < 2; ++p)
    if (phase_.lastStanceDuration(p) > 0) last += phase_.lastStanceDuration(p), ++n;
  if (n == 0) return p_.stanceTime;
  return (1 - p_.stanceTimeAdapt) * p_.stanceTime + p_.stanceTimeAdapt * (last / n);
}

double TrotController::kneeSpringTorque(int leg, const RobotState& x) const {
  const Leg& L = legs_[leg];
  return config_.kneeSpringTorque(L.kneeSlot, x.q[7 + L.knee], x.nu[6 + L.knee], deltaEst_[L.kneeSlot]);
}

double TrotController::kneeFlexion(int leg, double qKnee) const {
  return config_.kneeFlexion(legs_[leg].kneeSlot, qKnee);
}

// Heading-frame leg angle, lateral angle and length of the foot from the leg's root (model/robot_description.hpp),
// from the joint angles through the leg's own kinematics.
void TrotController::legKinematics(int leg, const RobotState& x, const Mat3& Rrp, double& phi, double& a,
                                   double& r) const {
  const Leg& L = legs_[leg];
  const Vec3 q(x.q[7 + L.abad], x.q[7 + L.hip], x.q[7 + L.knee]);
  const Vec3 d = Rrp * (legFootPosition(L.desc->chain, q) - L.rootOffset);
  r = d.norm();
  phi = std::asin(std::clamp(d.x() / r, -1.0, 1.0));
  a = std::atan2(d.y(), -d.z());
}

// Joint angles that put the foot at leg angle phi, lateral angle a and length r from the root (heading frame): the
// closed form on an in-line leg, else Newton steps from the current joint angles (the stand pose when the knee is
// near straight, so the knee stays on its branch).
void TrotController::legInverse(int leg, const Mat3& Rrp, double phi, double a, double r, double& qa, double& qh,
                                double& qk, const RobotState* x) const {
  const Leg& L = legs_[leg];
  const Vec3 dH(r * std::sin(phi), r * std::cos(phi) * std::sin(a), -r * std::cos(phi) * std::cos(a));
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

void TrotController::reset(const RobotState& x, double time) {
  t0_ = time;
  phase_.setTimings({p_.debounce, p_.firmSlipSpeed, p_.firmTime, p_.firmMaxTime, p_.minStance, p_.extendLead,
                     p_.extendAtTof > 0.5, p_.continuousEvents > 0.5});
  phase_.reset(time, 0);
  prevSole_.fill(0);
  prevFn_.fill(0);
  prevFn2_.fill(0);
  prevContact_.fill(true);
  prevRate_.fill(0);
  iVx_ = 0;
  stepDistance_ = 0;
  energy_ = p_.thrustEnergy;
  hMax_ = lastApex_ = x.q[2];
  betaD_ = p_.pitchNominal;
  if (groundEstimate()) {
    // The start stands on its feet: their soles are the first ground contacts.
    const Mat3 R0 = x.baseOrientation().normalized().toRotationMatrix();
    const Vec3 e0 = eulerZYX(R0);
    for (int f = 0; f < 4; ++f) groundZ_[f] = soleHeight(f, x, R0, rotY(e0[1]) * rotX(e0[0]));
    hMax_ = lastApex_ = x.q[2] - groundUnder();
    betaD_ = p_.pitchNominal - std::atan(groundSlope());
  }
  gammaD_ = 0;
  rollDes_ = pitchDes_ = std::nan("");
  speedCmd_ = 0;
  compressing_ = {false, false};
  thrustDone_ = {false, false};
  splineOn_ = {false, false};
  thrustDelta_ = {0, 0};
  const Mat3 R = x.baseOrientation().normalized().toRotationMatrix();
  const Vec3 e = eulerZYX(R);
  const Mat3 Rrp = rotY(e[1]) * rotX(e[0]);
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
    deltaEst_[L.kneeSlot] = deltaCmd_[L.kneeSlot] =
        kneeFlexion(f, th) - config_.kneeRest[L.kneeSlot] - load * lever / config_.spring.stiffness;
    SwingPlan& s = swing_[f];
    legKinematics(f, x, Rrp, s.phi0, s.a0, s.r0);
    s.rCmd = s.r0;
    s.phiTd = s.phi0;
    s.aTd = s.a0;
    s.frozen = false;
  }
  for (int f = 0; f < 4; ++f) deltaTd_[f] = deltaEst_[legs_[f].kneeSlot];
  // Pair 0 starts in stance: torso control holds the start attitude, level at the end of the first stance.
  rollSpline_[0] = {time, p_.stanceTime, e[0], 0, 0, 0};
  pitchSpline_[0] = {time, p_.stanceTime, e[1], 0, betaD_, 0};
  splineOn_[0] = true;
  diag_ = {};
}

// Raibert placement for the pair about to land: neutral point v T_st / 2 plus proportional and integral terms
// on the forward speed error, lateral speed and fore/hind lateral scissoring on yaw rate.
void TrotController::planTouchdown(int pair, const Vec3& vH, double omegaZ) {
  const double T = expectedStance();
  const double x = p_.neutralGain * vH.x() * T / 2 + p_.kVx * (vH.x() - speedCmd_) + iVx_;
  const double yBase = p_.neutralGain * vH.y() * T / 2 + p_.kVy * vH.y();
  for (int f : GaitPhaseMachine::kPairFeet[pair]) {
    SwingPlan& s = swing_[f];
    const double y = yBase + (legs_[f].front ? 1 : -1) * p_.kYaw * omegaZ;
    touchdownAngles(x, y, touchdownLength(f), p_.maxTdAngle, s.phiTd, s.aTd);
  }
  telemetry_[14] = x;
}

// The leg vector (r sin phi, r cos phi sin a, -r cos phi cos a) of legInverse puts the foot x = r sin phi ahead of
// and y = r cos phi sin a beside the root: phi from x, then a from y on the leg's projection r cos phi (asin(y / r)
// landed short by 1 - cos phi, 17 % at phi = 0.6 rad).
void TrotController::touchdownAngles(double x, double y, double r, double maxAngle, double& phi, double& a) {
  phi = std::clamp(std::asin(std::clamp(x / r, -1.0, 1.0)), -maxAngle, maxAngle);
  a = std::clamp(std::asin(std::clamp(y / (r * std::cos(phi)), -1.0, 1.0)), -maxAngle, maxAngle);
}

// Thrust energy for the coming stance from the apex (TOF) height, rate-limited; pitch/roll setpoints.
void TrotController::planStep(double apex) {
  lastApex_ = apex;
  const double want = std::clamp(p_.thrustEnergy + p_.kHeight * (p_.heightTof - apex), 0.0, p_.thrustMax);
  energy_ += std::clamp(want - energy_, -p_.thrustRate, p_.thrustRate);
  betaD_ = p_.pitchNominal;
  // On a slope the torso keeps the ground's pitch (nose up uphill): the legs, placed and extended in the torso's
  // heading frame, then meet the ground as on flat ground (measured, hand.yaml at 1.5 m/s for 12 s: a level torso
  // falls at 0.06 rad uphill and -0.03 downhill, half the slope at 0.1 and -0.1; the whole slope trots from -0.06
  // to 0.1).
  if (groundEstimate()) betaD_ -= std::atan(groundSlope());
  gammaD_ = 0;
}

// Height of the foot sphere's lowest point above z = 0 (flat ground): base height, the hip's height, and the
// leg vector's vertical component (yaw does not change it, so the heading-frame leg angles serve).
double TrotController::soleHeight(int leg, const RobotState& x, const Mat3& R, const Mat3& Rrp) const {
  double phi, a, r;
  legKinematics(leg, x, Rrp, phi, a, r);
  return x.q[2] + (R * legs_[leg].hipPos).z() - r * std::cos(phi) * std::cos(a) - config_.footRadius;  // root
}

// step.ground_estimate: the ground as the plane through the feet's latest contacts, level across the heading and
// sloping along it by the fore-hind difference of those heights over the hips' fore-aft distance. Why the latest
// contacts: in flight, where the apex is measured, no foot touches, and a trot's four latest contacts surround the
// torso.
double TrotController::groundUnder() const { return (groundZ_[0] + groundZ_[1] + groundZ_[2] + groundZ_[3]) / 4; }

double TrotController::groundSlope() const {
  return ((groundZ_[0] + groundZ_[1]) - (groundZ_[2] + groundZ_[3])) / (2 * hipSpanX_);
}

double TrotController::groundAt(int leg) const { return groundUnder() + groundSlope() * legs_[leg].hipPos.x(); }

PhaseInput TrotController::phaseInput(double time, const RobotState& x, const ContactReadings& c, const Mat3& Rrp,
                                      double vz) const {
  PhaseInput in;
  in.time = time;
  in.dt = dt_;
  for (int f = 0; f < 4; ++f) {
    in.contact[f] = c.feet[f].inContact;
    in.slip[f] = c.feet[f].slipSpeed;
  }
  in.vz = vz;
  in.expectedStance = expectedStance();
  if (p_.continuousEvents > 0.5)
    for (int f = 0; f < 4; ++f) {
      if (in.contact[f] == prevContact_[f]) continue;
      double a = 1;  // fraction of the step before the change
      if (in.contact[f]) {
        // Touchdown: the sole's height crossing zero between the two steps (flat ground, or the estimated plane).
        double sole = soleHeight(f, x, x.baseOrientation().normalized().toRotationMatrix(), Rrp);
        if (groundEstimate()) sole -= groundAt(f);
        a = prevSole_[f] > sole ? prevSole_[f] / (prevSole_[f] - sole) : 1;
      } else {
        // Liftoff: the normal force extrapolated to zero from the last two steps with contact.
        a = prevFn2_[f] > prevFn_[f] ? prevFn_[f] / (prevFn2_[f] - prevFn_[f]) : 1;
      }
      in.contactLag[f] = (1 - std::clamp(a, 0.0, 1.0)) * dt_;
    }
  return in;
}

void TrotController::compute(double time, const RobotState& x, const ContactReadings& c, Commands& out) {
  if (p_.continuousEvents > 0.5) {
    // The step's events, on a copy of the phase machine: with one, the previous phase's law holds for the part of
    // the step before it (TOF is only planning, a continuous function of the state).
    const Mat3 R = x.baseOrientation().normalized().toRotationMatrix();
    const Vec3 e = eulerZYX(R);
    GaitPhaseMachine probe = phase_;
    const double a =
        probe.update(phaseInput(time, x, c, rotY(e[1]) * rotX(e[0]), (R * x.nu.segment<3>(3)).z())).oldShare;
    if (a > 0) {
      if (!scratch_.c) {  // a copied controller: its first event step makes the scratch
        scratch_.c = std::make_unique<TrotController>(*this);
        scratch_.out.resize(model_, config_);
      }
      TrotController& old = *scratch_.c;
      old = *this;  // copy-assigned in place: no allocation
      Commands& oldOut = scratch_.out;
      oldOut.tau = out.tau;
      oldOut.kneeDelta = out.kneeDelta;
      old.computeLaw(time, x, c, oldOut, true);
      const std::array<double, 4> estBefore = deltaEst_;
      computeLaw(time, x, c, out, false);
      out.tau = a * oldOut.tau + (1 - a) * out.tau;
      const auto& sp = config_.spring;
      for (int k = 0; k < out.kneeDelta.size(); ++k) {  // (direct-drive knees: the blend is in tau)
        out.kneeDelta[k] = a * oldOut.kneeDelta[k] + (1 - a) * out.kneeDelta[k];
        const double step = std::clamp(out.kneeDelta[k] - estBefore[k], -sp.deltaRateMax * dt_, sp.deltaRateMax * dt_);
        deltaEst_[k] = std::clamp(estBefore[k] + step, sp.deltaMin, sp.deltaMax);
      }
      return;
    }
  }
  computeLaw(time, x, c, out, false);
}

void TrotController::computeLaw(double time, const RobotState& x, const ContactReadings& c, Commands& out,
                                bool freeze) {
  const Mat3 R = x.baseOrientation().normalized().toRotationMatrix();
  const Vec3 eul = eulerZYX(R);
  const double gamma = eul[0], beta = eul[1], psi = eul[2];
  const Mat3 Rrp = rotY(beta) * rotX(gamma);
  const Vec3 w = x.nu.head<3>();
  const Vec3 vW = R * x.nu.segment<3>(3);
  const double cpsi = std::cos(psi), spsi = std::sin(psi);
  const Vec3 vH(cpsi * vW.x() + spsi * vW.y(), -spsi * vW.x() + cpsi * vW.y(), vW.z());
  const double omegaZ = (R * w).z();
  const double tb = std::tan(beta), cg = std::cos(gamma), sg = std::sin(gamma);
  const double gammaDot = w.x() + sg * tb * w.y() + cg * tb * w.z();
  const double betaDot = cg * w.y() - sg * w.z();
  speedCmd_ = speed_ >= 0 ? std::min(speed_, p_.accel * (time - t0_)) : std::max(speed_, -p_.accel * (time - t0_));

  // Phases (frozen: the previous phase's law for the blend of a step with an event).
  const PhaseInput in = phaseInput(time, x, c, Rrp, vW.z());
  static const PhaseEvents kNone{};
  const PhaseEvents& ev = freeze ? kNone : phase_.update(in);
  if (!freeze) {
    // Each sole's height once, for the next step's event interpolation and the ground estimate.
    const bool events = p_.continuousEvents > 0.5;
    std::array<double, 4> sole{};
    if (events || groundEstimate())
      for (int f = 0; f < 4; ++f) sole[f] = soleHeight(f, x, R, Rrp);
    if (events)
      for (int f = 0; f < 4; ++f) {
        prevSole_[f] = groundEstimate() ? sole[f] - groundAt(f) : sole[f];  // (the plane before this step's update)
        prevFn2_[f] = prevFn_[f];
        prevFn_[f] = c.feet[f].force_W.z();
        prevContact_[f] = c.feet[f].inContact;
      }
    // Heights for the thrust law: above z = 0 (flat ground), or above the feet's latest contacts. Tracked through
    // the stance, not sampled at touchdown: a sample depends on which 1 ms step the touchdown falls in, which made
    // the stride map rough (Ceres stalled at 3e-3 on hand.yaml at 1.5 m/s, against a 2.9e-9 fixed point tracked).
    if (groundEstimate())
      for (int f = 0; f < 4; ++f)
        if (c.feet[f].inContact) groundZ_[f] = sole[f];
  }
  if (!freeze && speedMean()) stepDistance_ += vH.x() * dt_;  // the integral of the forward speed, per step
  const double height = groundEstimate() ? x.q[2] - groundUnder() : x.q[2];
  hMax_ = std::max(hMax_, height);
  telemetry_[6] = ev.tof ? 1 : 0;

  if (ev.tof) {
    planStep(height);
    // Freeze the landing pair's targets: the pair that has swung longer.
    const int landing = phase_.liftoffTime(0) <= phase_.liftoffTime(1) ? 0 : 1;
    planTouchdown(landing, vH, omegaZ);
    for (int f : GaitPhaseMachine::kPairFeet[landing]) swing_[f].frozen = true;
  }
  for (int p = 0; p < 2; ++p) {
    const auto& feet = GaitPhaseMachine::kPairFeet[p];
    if (ev.touchdown[p]) {
      if (ev.noFlight) planStep(hMax_);  // a step without flight: plan now, apex = highest point since last touchdown
      hMax_ = height;
      double v = vH.x();
      if (speedMean()) {
        // The distance since the previous touchdown (of either pair) up to this one's time inside the step.
        const double tTd = phase_.touchdownTime(p), tPrev = std::max(phase_.touchdownTime(1 - p), t0_);
        const double afterTouchdown = vH.x() * (time - tTd);  // this step's part after the event: the next step's
        if (tTd - tPrev > 1e-3) v = (stepDistance_ - afterTouchdown) / (tTd - tPrev);
        stepDistance_ = afterTouchdown;
      }
      iVx_ = std::clamp(iVx_ + p_.kiVx * (v - speedCmd_), -p_.iVxMax, p_.iVxMax);
      // Spring at rest at the planned touchdown length (a knee still flexed from swing is then preloaded).
      for (int f : feet) {
        double qa, qh, qk;
        legInverse(f, Mat3::Identity(), 0, 0, touchdownLength(f), qa, qh, qk);
        deltaTd_[f] = kneeFlexion(f, qk) - config_.kneeRest[legs_[f].kneeSlot] - p_.tdPreload;
      }
      thrustDelta_[p] = 0;
      thrustDone_[p] = compressing_[p] = splineOn_[p] = false;
      for (int f : feet) swing_[f].frozen = false;
    }
    if (ev.liftoff[p])
      for (int f : feet) {
        SwingPlan& s = swing_[f];
        legKinematics(f, x, Rrp, s.phi0, s.a0, s.r0);
        s.rCmd = s.r0;
        s.frozen = false;
        splineOn_[p] = false;
      }
    if (ev.extend[p])
      for (int f : feet) {
        swing_[f].rExt0 = swing_[f].rCmd;
        swing_[f].tExtend = phase_.phaseStart(p);
      }
    if (ev.firm[p]) {
      const double tFirm = phase_.phaseStart(p);
      const double Trem = std::max(in.expectedStance - (tFirm - phase_.touchdownTime(p)), p_.splineMin);
      rollSpline_[p] = {tFirm, Trem, gamma, gammaDot, gammaD_, 0};
      pitchSpline_[p] = {tFirm, Trem, beta, betaDot, betaD_ - p_.pitchCentre * (beta - betaD_), 0};
      splineOn_[p] = true;
    }
  }

  // Swing legs: PD servos on the joint angles of the planned leg angle / length; knees through their springs.
  out.tau.setZero();
  for (int p = 0; p < 2; ++p) {
    if (phase_.onGround(p)) continue;
    if (!swing_[GaitPhaseMachine::kPairFeet[p][0]].frozen) planTouchdown(p, vH, omegaZ);
    const double tLo = phase_.liftoffTime(p);
    const double s = smooth((time - tLo) / std::max(1e-3, p_.swingFraction * in.expectedStance));
    for (int f : GaitPhaseMachine::kPairFeet[p]) {
      SwingPlan& sp = swing_[f];
      const Leg& L = legs_[f];
      double phi = sp.phi0 + (sp.phiTd - sp.phi0) * s;
      const double a = sp.a0 + (sp.aTd - sp.a0) * s;
      const double rTd = touchdownLength(f);
      const double rRet = rTd - p_.retract;
      const bool extending = phase_.pair(p) != PairPhase::Swing;
      if (!extending)
        sp.rCmd = sp.r0 + (rRet - sp.r0) * smooth((time - tLo) / p_.retractTime);
      else
        sp.rCmd = sp.rExt0 + (rTd - sp.rExt0) * smooth((time - sp.tExtend) / p_.extendTime);
      // Swing-leg retraction: phi ahead by the sweep still to come, phiRate the sweep (foot speed -k v_x).
      // The offset comes in with the swing (s), so that the target does not jump when the extension begins.
      double phiRate = 0;
      if (p_.retraction > 0) {
        double tau = p_.retractionTime;  // before the extension: the whole sweep still to come
        if (extending) {
          // Time to touchdown: the sole, at the touchdown length, falling with the torso's vertical speed.
          double h = soleHeight(f, x, R, Rrp) - (rTd - sp.rCmd) * std::cos(sp.phiTd) * std::cos(sp.aTd);
          if (groundEstimate()) h -= groundAt(f);
          const double g = -model_.gravity.z(), vz = vW.z();
          tau = (vz + std::sqrt(std::max(0.0, vz * vz + 2 * g * std::max(h, 0.0)))) / g;
        }
        const double rate = p_.retraction * vH.x() / (rTd * std::cos(sp.phiTd));
        phi += s * rate * std::min(tau, p_.retractionTime);
        if (tau < p_.retractionTime) phiRate = -s * rate;
      }
      double qa, qh, qk;
      legInverse(f, Rrp, phi, a, sp.rCmd, qa, qh, qk, &x);
      out.tau[L.abad] = p_.kpAbad * (qa - x.q[7 + L.abad]) - p_.kdAbad * x.nu[6 + L.abad];
      out.tau[L.hip] = p_.kpHip * (qh - x.q[7 + L.hip]) - p_.kdHip * x.nu[6 + L.hip];
      if (phiRate != 0) {
        // The hip rate that sweeps phi at phiRate (the joint's sign and scale from the leg inverse).
        constexpr double kEps = 1e-4;
        double qa2, qh2, qk2;
        legInverse(f, Rrp, phi + kEps, a, sp.rCmd, qa2, qh2, qk2, &x);
        out.tau[L.hip] += p_.kdHip * phiRate * (qh2 - qh) / kEps;
      }
      out.tau[L.knee] = p_.kpKnee * (qk - x.q[7 + L.knee]) - p_.kdKnee * x.nu[6 + L.knee];
      deltaCmd_[L.kneeSlot] = kneeFlexion(f, qk) - config_.kneeRest[L.kneeSlot];
    }
  }

  // Stance knees: spring at rest at touchdown; at maximum compression the thrust drop of delta (E/2 per knee).
  for (int p = 0; p < 2; ++p) {
    if (!phase_.onGround(p)) continue;
    const auto& feet = GaitPhaseMachine::kPairFeet[p];
    const double rate = 0.5 * (config_.kneeSign[legs_[feet[0]].kneeSlot] * x.nu[6 + legs_[feet[0]].knee] +
                               config_.kneeSign[legs_[feet[1]].kneeSlot] * x.nu[6 + legs_[feet[1]].knee]);
    const bool early = time - phase_.touchdownTime(p) < p_.minStance;
    if (rate > 0) compressing_[p] = true;
    double before = 0;  // share of this step before the thrust began (continuous events)
    if (!freeze && !thrustDone_[p] && compressing_[p] && !early && rate <= 0) {
      thrustDone_[p] = true;
      double d = 0;
      for (int f : feet) {
        const double comp =
            std::max(0.0, kneeFlexion(f, x.q[7 + legs_[f].knee]) - config_.kneeRest[legs_[f].kneeSlot] - deltaTd_[f]);
        d += -comp + std::sqrt(comp * comp + energy_ / config_.spring.stiffness);
      }
      thrustDelta_[p] = d / 2;
      if (p_.continuousEvents > 0.5) {
        // The knee rate's zero crossing, and not before min_stance.
        const double aRate = prevRate_[p] > 0 ? prevRate_[p] / (prevRate_[p] - rate) : 0;
        const double aEarly = (phase_.touchdownTime(p) + p_.minStance - (time - dt_)) / dt_;
        before = std::clamp(std::max(aRate, aEarly), 0.0, 1.0);
      }
    }
    for (int f : feet) deltaCmd_[legs_[f].kneeSlot] = deltaTd_[f] - (1 - before) * thrustDelta_[p];
    if (!freeze) prevRate_[p] = rate;
  }
  // The controller's model of the delta actuators (the same rate limit and travel as the simulated ones).
  const auto& sp = config_.spring;
  for (int k = 0; k < 4; ++k) {
    deltaCmd_[k] = std::clamp(deltaCmd_[k], sp.deltaMin, sp.deltaMax);
    const double step = std::clamp(deltaCmd_[k] - deltaEst_[k], -sp.deltaRateMax * dt_, sp.deltaRateMax * dt_);
    deltaEst_[k] = std::clamp(deltaEst_[k] + step, sp.deltaMin, sp.deltaMax);
    if (!direct_) out.kneeDelta[k] = deltaCmd_[k];
  }

  // Stance legs: damping until the foothold is firm, then torso control.
  oscSolvedPair_ = -1;
  diag_.active = false;
  diag_.pair = -1;
  rollDes_ = pitchDes_ = std::nan("");
  int controlled = -1;
  for (int p = 0; p < 2; ++p) {
    if (!phase_.onGround(p)) continue;
    const bool on = phase_.pair(p) == PairPhase::Stance && splineOn_[p];
    if (on && (controlled < 0 || phase_.touchdownTime(p) > phase_.touchdownTime(controlled))) controlled = p;
    for (int f : GaitPhaseMachine::kPairFeet[p]) {
      const Leg& L = legs_[f];
      out.tau[L.abad] = -p_.tdDamping * x.nu[6 + L.abad];
      out.tau[L.hip] = -p_.tdDamping * x.nu[6 + L.hip];
    }
  }
  if (controlled >= 0) {
    double gd, gdd, bd, bdd;
    rollSpline_[controlled].eval(time, gd, gdd);
    pitchSpline_[controlled].eval(time, bd, bdd);
    rollDes_ = gd;
    pitchDes_ = bd;
    // The spline's desired rates ride along in the diagnostics' xdd computation below.
    diag_.active = true;
    diag_.pair = controlled;
    if (mode_ == StanceMode::HipTorque) {
      for (int f : GaitPhaseMachine::kPairFeet[controlled]) {
        const Leg& L = legs_[f];
        // Eqs. 56-57, signed so that a positive error torques the torso back (the joint's reaction on the torso
        // is -tau about x / y); plus fore/hind ab/ad yaw-rate damping.
        // (canonical torques: a joint whose axis points the other way gets the opposite sign)
        out.tau[L.abad] = L.desc->sign[0] * (p_.hipKRoll * (gamma - gd) + p_.hipKdRoll * (gammaDot - gdd) +
                                             (L.front ? 1 : -1) * p_.hipKYaw * omegaZ);
        out.tau[L.hip] = L.desc->sign[1] * (p_.hipKPitch * (beta - bd) + p_.hipKdPitch * (betaDot - bdd));
      }
    } else {
      diag_.xddDesired[0] = p_.kRoll * (gd - gamma) + p_.kdRoll * (gdd - gammaDot);  // Eq. 51
      diag_.xddDesired[1] = p_.kPitch * (bd - beta) + p_.kdPitch * (bdd - betaDot);  // Eq. 52
      stanceOsc(controlled, x, c, out);
    }
  }

  // Direct-drive knees: the motors emulate the spring at the modelled set-point, except where the OSC solved them.
  if (direct_)
    for (int f = 0; f < 4; ++f)
      if (legs_[f].pair != oscSolvedPair_) out.tau[legs_[f].knee] += kneeSpringTorque(f, x);

  // Telemetry.
  telemetry_[0] = static_cast<double>(phase_.phase());
  telemetry_[1] = static_cast<double>(phase_.pair(0));
  telemetry_[2] = static_cast<double>(phase_.pair(1));
  telemetry_[3] = diag_.active ? 1 : 0;
  telemetry_[4] = rollDes_;
  telemetry_[5] = pitchDes_;
  telemetry_[7] = phase_.steps();
  telemetry_[8] = phase_.noFlightSteps();
  telemetry_[9] = energy_;
  telemetry_[10] = lastApex_;
  telemetry_[11] = speedCmd_;
  telemetry_[12] = in.expectedStance;
  telemetry_[13] = diag_.active && mode_ != StanceMode::HipTorque ? diag_.svd.rank : 0;
  telemetry_[15] = iVx_;
  telemetry_[16] = rollDes_ * 180 / M_PI;
  telemetry_[17] = pitchDes_ * 180 / M_PI;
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
      if (phase_.footContact(f)) frames[n] = config_.feet[f], offsets[n++] = contactOffset(f);
    if (n == 0)
      for (int f : GaitPhaseMachine::kPairFeet[p]) frames[n] = config_.feet[f], offsets[n++] = contactOffset(f);
    const ContactSet cs{std::span<const int>(frames.data(), n), {}, std::span<const Vec3>(offsets.data(), n)};
    oscClosedRecursive(model_, ws_, x.q, x.nu, cs, groundMass_, os_);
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
    oscOpenRecursive(model_, ws_, x.q, x.nu, cs, os_);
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
  diag_.xddPassive = os_.Lambda.ldlt().solve(rhsP);
  Vec6& xdd = diag_.xddDesired;
  xdd.tail<4>() = diag_.xddPassive.tail<4>();
  // Yaw: passive (the paper) plus optional rate damping; or, with stance.yaw_passive 0, only the damping: on a
  // leg plane offset from the ab/ad axis the springs' passive yaw is not small (a second robot: tens of deg/s).
  if (p_.yawPassive < 0.5) xdd[2] = 0;
  xdd[2] += -p_.kYawRate * x.nu[2];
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

namespace {
constexpr const char* kFootNames[] = {"lf", "rf", "lh", "rh"};
constexpr int kSwingMemory = 5;  // phi0, a0, r0, rExt0, extension age
// memory()'s length: speed integral, thrust energy, the swing plans, the knee models, the phase machine, and the
// ground plane's four heights with step.ground_estimate.
int memorySize(bool ground, bool mean) {
  return 2 + 4 * kSwingMemory + 4 + GaitPhaseMachine::kMemorySize + (ground ? 4 : 0) + (mean ? 1 : 0);
}
}  // namespace

std::vector<std::string> TrotController::memoryNames() const {
  std::vector<std::string> n{"ctrl.speed_integral_m", "ctrl.thrust_energy_j"};
  for (const char* f : kFootNames)
    for (const char* k : {".phi0_rad", ".a0_rad", ".r0_m", ".r_extend0_m", ".extend_age_s"})
      n.push_back(std::string("ctrl.") + f + k);
  for (const char* f : kFootNames) n.push_back(std::string("ctrl.") + f + ".delta_model_rad");
  for (const char* p : {"pair0", "pair1"})
    for (const char* k : {".phase_age_s", ".touchdown_age_s", ".liftoff_age_s", ".last_stance_s"})
      n.push_back(std::string("phase.") + p + k);
  if (groundEstimate())  // only then: the stride maps of the flat-ground controller keep their coordinates
    for (const char* f : kFootNames) n.push_back(std::string("ctrl.") + f + ".ground_m");
  if (speedMean()) n.push_back("ctrl.step_distance_m");
  return n;
}

Eigen::VectorXd TrotController::memory(double time) const {
  Eigen::VectorXd m(memorySize(groundEstimate(), speedMean()));
  m[0] = iVx_;
  m[1] = energy_;
  int i = 2;
  for (int f = 0; f < 4; ++f) {
    const SwingPlan& s = swing_[f];
    for (double v : {s.phi0, s.a0, s.r0, s.rExt0, time - s.tExtend}) m[i++] = v;
  }
  for (int f = 0; f < 4; ++f) m[i++] = deltaEst_[legs_[f].kneeSlot];
  phase_.memory(time, m.data() + i);
  if (groundEstimate())
    for (int f = 0; f < 4; ++f) m[i + GaitPhaseMachine::kMemorySize + f] = groundZ_[f];
  if (speedMean()) m[m.size() - 1] = stepDistance_;
  return m;
}

void TrotController::setMemory(double time, const Eigen::Ref<const Eigen::VectorXd>& m) {
  if (m.size() != memorySize(groundEstimate(), speedMean()) || !m.allFinite())
    throw InputError("", "controller memory", "a finite vector of memoryNames().size() values");
  iVx_ = m[0];
  energy_ = m[1];
  int i = 2;
  for (int f = 0; f < 4; ++f) {
    SwingPlan& s = swing_[f];
    s.phi0 = m[i++];
    s.a0 = m[i++];
    s.r0 = m[i++];
    s.rExt0 = m[i++];
    s.tExtend = time - m[i++];
  }
  for (int f = 0; f < 4; ++f) deltaEst_[legs_[f].kneeSlot] = m[i++];
  phase_.setMemory(time, m.data() + i);
  if (groundEstimate())
    for (int f = 0; f < 4; ++f) groundZ_[f] = m[i + GaitPhaseMachine::kMemorySize + f];
  if (speedMean()) stepDistance_ = m[m.size() - 1];
}

void TrotController::mirror() {
  auto negateSpline = [](CubicSpline& c) { c.p0 = -c.p0, c.v0 = -c.v0, c.p1 = -c.p1, c.v1 = -c.v1; };
  std::array<SwingPlan, 4> sw = swing_;
  std::array<double, 4> est = deltaEst_, cmd = deltaCmd_, sole = prevSole_, fn = prevFn_, fn2 = prevFn2_;
  std::array<bool, 4> pc = prevContact_;
  std::swap(prevRate_[0], prevRate_[1]);
  for (int f = 0; f < 4; ++f) {
    const int g = mirrorFoot_[f];
    prevSole_[f] = sole[g], prevFn_[f] = fn[g], prevFn2_[f] = fn2[g], prevContact_[f] = pc[g];
    swing_[f] = sw[g];
    swing_[f].a0 = -sw[g].a0;
    swing_[f].aTd = -sw[g].aTd;
    deltaEst_[legs_[f].kneeSlot] = est[legs_[g].kneeSlot];
    deltaCmd_[legs_[f].kneeSlot] = cmd[legs_[g].kneeSlot];
  }
  const std::array<double, 4> td = deltaTd_, gz = groundZ_;
  for (int f = 0; f < 4; ++f) deltaTd_[f] = td[mirrorFoot_[f]], groundZ_[f] = gz[mirrorFoot_[f]];
  std::swap(thrustDelta_[0], thrustDelta_[1]);
  std::swap(compressing_[0], compressing_[1]);
  std::swap(thrustDone_[0], thrustDone_[1]);
  std::swap(splineOn_[0], splineOn_[1]);
  std::swap(rollSpline_[0], rollSpline_[1]);
  std::swap(pitchSpline_[0], pitchSpline_[1]);
  negateSpline(rollSpline_[0]);
  negateSpline(rollSpline_[1]);
  gammaD_ = -gammaD_;
  rollDes_ = -rollDes_;
  phase_.mirror();
}

bool TrotController::sameMode(const TrotController& o) const {
  for (int f = 0; f < 4; ++f)
    if (swing_[f].frozen != o.swing_[f].frozen) return false;
  return phase_.sameMode(o.phase_) && compressing_ == o.compressing_ && thrustDone_ == o.thrustDone_ &&
         splineOn_ == o.splineOn_;
}

}  // namespace gaittune
