#include "gaittune/cycle/trot_stride_map.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune::cycle {

namespace {
constexpr const char* kFeet[] = {"lf", "rf", "lh", "rh"};
constexpr double kSectionVz = -1e-6;  // m/s: just past the crossing, so the controller's TOF test fires

double worldVz(const RobotState& s) {
  return (s.baseOrientation().normalized().toRotationMatrix() * s.nu.segment<3>(3)).z();
}

// The pair that lands next: the one in the air while the other stands, else (flight) the one that lifted first.
int landsNext(const GaitPhaseMachine& g) {
  if (g.onGround(0) != g.onGround(1)) return g.onGround(0) ? 1 : 0;
  return g.liftoffTime(0) <= g.liftoffTime(1) ? 0 : 1;
}
}  // namespace

TrotStrideMap::~TrotStrideMap() = default;

namespace {

// Feet order -> the slot of the foot's knee in RobotConfig::knees (whose spring set-points are robot state).
std::array<int, 4> kneeSlots(const Model& model, const RobotConfig& config) {
  std::array<int, 4> slot{};
  for (int f = 0; f < 4; ++f) {
    slot[f] = -1;
    const int shank = model.frames[config.feet[f]].body;
    for (size_t k = 0; k < config.knees.size(); ++k)
      if (config.knees[k] == shank) slot[f] = static_cast<int>(k);
    if (slot[f] < 0) throw InputError(config.sourceFile, "knee_spring.joints", "a spring-loaded knee per leg");
  }
  return slot;
}

// Left-right mirror of the joints: the body whose zero-pose origin is the mirror image, and the sign that maps a
// rotation about one axis to the mirrored rotation about the other (an axis is a pseudovector: a -> -M a).
void mirrorJoints(const Model& model, std::vector<int>& joint, std::vector<double>& sign) {
  DynamicsWorkspace ws(model);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nq);
  q0[3] = 1;
  forwardKinematics(model, ws, q0);
  const Vec3 M(1, -1, 1);
  joint.assign(model.numJoints(), -1);
  sign.assign(model.numJoints(), 0);
  for (int b = 1; b < model.numBodies(); ++b) {
    const Vec3 rb = ws.X0[b].r.cwiseProduct(M);
    const Vec3 ab = -(ws.X0[b].E.transpose() * model.bodies[b].axis).cwiseProduct(M);
    for (int c = 1; c < model.numBodies(); ++c) {
      if ((ws.X0[c].r - rb).norm() > 1e-9 || model.bodies[c].depth != model.bodies[b].depth) continue;
      const double sgn = ab.dot(ws.X0[c].E.transpose() * model.bodies[c].axis);
      if (std::abs(std::abs(sgn) - 1) > 1e-9) continue;
      joint[model.bodies[b].vIndex - 6] = model.bodies[c].vIndex - 6;
      sign[model.bodies[b].vIndex - 6] = sgn;
    }
    if (joint[model.bodies[b].vIndex - 6] < 0)
      throw InputError(model.sourceFile, model.bodies[b].jointName, "a left-right symmetric robot (mirror joint)");
  }
}

// The robot part's coordinate names: the section's base state, joint positions and rates, knee set-points.
std::vector<std::string> robotNames(const Model& model, int nDelta) {
  std::vector<std::string> names = {"z_m",      "roll_rad", "pitch_rad", "wx_rad_s",
                                    "wy_rad_s", "wz_rad_s", "vx_m_s",    "vy_m_s"};
  for (int j = 0; j < model.numJoints(); ++j) names.push_back("q." + model.bodies[j + 1].jointName);
  for (int j = 0; j < model.numJoints(); ++j) names.push_back("qd." + model.bodies[j + 1].jointName);
  if (nDelta)
    for (const char* f : kFeet) names.push_back(std::string("delta.") + f);
  return names;
}

// Each coordinate's scale s (what a unit of the scaled coordinates is), by its kind; the controller's memory by its
// name (energies, times, the rest).
Eigen::VectorXd coordinateScales(const std::vector<std::string>& names, int nj, int nDelta, int nRobot) {
  Eigen::VectorXd scale(static_cast<int>(names.size()));
  scale.head<8>() << 0.01, 0.01, 0.01, 0.1, 0.1, 0.1, 0.05, 0.05;
  scale.segment(8, nj).setConstant(0.01);
  scale.segment(8 + nj, nj).setConstant(0.2);
  scale.segment(8 + 2 * nj, nDelta).setConstant(0.01);
  for (int i = nRobot; i < scale.size(); ++i) {
    const std::string& n = names[i];
    scale[i] = n.find("energy") != std::string::npos ? 1.0
               : n.find("rad_s") + 5 == n.size()     ? 0.1  // a rate, as the torso's
               : n.find("_s") + 2 == n.size()        ? 0.02
                                                     : 0.01;
  }
  return scale;
}

}  // namespace

TrotStrideMap::TrotStrideMap(const Model& model, const RobotConfig& config, const ControllerParams& params,
                             StanceMode mode, double speed, const TrotCycleOptions& options)
    : model_(model), config_(config), options_(options) {
  if (options.sim.terrain.kind != sim::Terrain::Kind::Flat)
    throw InputError("", "terrain", "flat ground for the stride map (the section height is z)");
  nj_ = model.numJoints();
  nDelta_ = config.hasSpring() ? 4 : 0;  // series-spring set-points are robot state; direct-drive knees have none
  nRobot_ = 8 + 2 * nj_ + nDelta_;
  if (nDelta_) kneeSlot_ = kneeSlots(model, config);
  mirrorJoints(model, mirrorJoint_, mirrorSign_);
  names_ = robotNames(model, nDelta_);
  sim_ = std::make_unique<sim::Simulation>(model, config, options.sim);
  wholeStride_ = options.lateralSpeed != 0 || options.yawRate != 0;
  CommandStep command;
  command.vx = speed, command.vy = options.lateralSpeed, command.wz = options.yawRate;
  TrotController ctrl(model, config, params, mode, CommandSchedule({command}));
  for (auto& n : ctrl.memoryNames()) names_.push_back(n);
  nMemory_ = static_cast<int>(names_.size()) - nRobot_;
  scale_ = coordinateScales(names_, nj_, nDelta_, nRobot_);
  settle(ctrl);
}

void TrotStrideMap::settle(TrotController& ctrl) {
  const RobotState x0 = sim::startState(*sim_);
  sim::startRun(*sim_, ctrl, x0);
  ctrl.reset(sim_->state(), sim_->time());  // as sim::simulate() does: the run is the one simulate/tune/replay score
  const double h0 = x0.q[2];
  Commands cmd;
  cmd.resize(model_, config_);
  const double dt = sim_->dt();
  RobotState prev = sim_->state();
  Eigen::VectorXd deltaPrev = sim_->kneeDelta();
  Eigen::VectorXd memPrev = ctrl.memory(0);
  double vzPrev = 0, vxSum = 0;
  int vxN = 0;
  bool touched = false, lastStepFlew = true;
  const long maxSteps = std::lround((options_.settleTime + 3.0) / dt);
  for (long k = 0; k < maxSteps; ++k) {
    const RobotState& s = sim_->state();
    const double t = sim_->time(), vz = worldVz(s);
    // (A whole stride starts where pair 0 lands next: its reference is not mirrored.)
    const bool pair0Next = landsNext(ctrl.phases()) == 0;
    // A trot whose last step had no flight is cut at the torso's apex in stance (its height's maximum).
    if (t >= options_.settleTime && touched && (ctrl.phases().inFlight() || !lastStepFlew) && vzPrev > 0 && vz <= 0 &&
        (!wholeStride_ || pair0Next)) {
      stanceSection_ = !ctrl.phases().inFlight();
      keepReference(ctrl, t - dt, vzPrev / (vzPrev - vz), memPrev, prev, deltaPrev);
      settledSpeed_ = vxN ? vxSum / vxN : 0;
      return;
    }
    memPrev = ctrl.memory(t);
    ctrl.compute(t, s, sim_->contacts(), cmd);
    const PhaseEvents& ev = ctrl.phases().events();
    if (ev.tof) touched = false;
    if (ev.touchdown[0] || ev.touchdown[1]) {
      touched = true;
      lastStepFlew = !ev.noFlight;
    }
    prev = s;
    deltaPrev = sim_->kneeDelta();
    vzPrev = vz;
    sim_->step(cmd);
    if (const char* why = fallReason(*sim_, h0))
      throw NoCycle("the trot fell (" + std::string(why) + ") at t = " + std::to_string(sim_->time()) +
                    " s of the settling run: there is no stable cycle");
    if (sim_->time() > options_.settleTime - 1.0) {
      // The forward speed in the heading frame (a steady turn's world x velocity turns with it).
      const RobotState& n = sim_->state();
      const Mat3 R = n.baseOrientation().normalized().toRotationMatrix();
      const Vec3 vW = R * n.nu.segment<3>(3);
      const double psi = std::atan2(R(1, 0), R(0, 0));
      vxSum += std::cos(psi) * vW.x() + std::sin(psi) * vW.y();
      ++vxN;
    }
  }
  throw NoCycle("no section (a top of flight or the torso's apex after a touchdown) within 3 s after the settling run");
}

void TrotStrideMap::keepReference(const TrotController& ctrl, double tPrev, double a, const Eigen::VectorXd& memPrev,
                                  const RobotState& prev, const Eigen::VectorXd& deltaPrev) {
  const double t = sim_->time(), dt = sim_->dt();
  refCtrl_ = std::make_unique<TrotController>(ctrl);
  tRef_ = tPrev + a * dt;
  refCtrl_->setMemory(tRef_, (1 - a) * memPrev + a * ctrl.memory(t));
  Eigen::VectorXd r = (1 - a) * reduce(prev, deltaPrev) + a * reduce(sim_->state(), sim_->kneeDelta());
  // The reference point has pair 0 landing next: a crossing before pair 1's landing is mirrored.
  const int landing = landsNext(ctrl.phases());
  if (landing == 1) {
    refCtrl_->mirror();
    mirrorRobot(r);
  }
  reference_.resize(dimension());
  reference_ << r, refCtrl_->memory(tRef_);
  zRef_ = r[0];
}

Eigen::VectorXd TrotStrideMap::reduce(const RobotState& s, const Eigen::VectorXd& kneeDelta) const {
  Eigen::VectorXd r(nRobot_);
  const Mat3 R = s.baseOrientation().normalized().toRotationMatrix();
  const Vec3 e = sim::rollPitchYaw(s.baseOrientation());
  const Vec3 vW = R * s.nu.segment<3>(3);
  const double c = std::cos(e[2]), sn = std::sin(e[2]);
  r[0] = s.q[2];
  r[1] = e[0];
  r[2] = e[1];
  r.segment<3>(3) = s.nu.head<3>();
  r[6] = c * vW.x() + sn * vW.y();
  r[7] = -sn * vW.x() + c * vW.y();
  r.segment(8, nj_) = s.q.tail(nj_);
  r.segment(8 + nj_, nj_) = s.nu.tail(nj_);
  for (int f = 0; f < nDelta_; ++f) r[8 + 2 * nj_ + f] = kneeDelta[kneeSlot_[f]];
  return r;
}

RobotState TrotStrideMap::robotState(const Eigen::VectorXd& x) const {
  RobotState s;
  s.q = Eigen::VectorXd::Zero(model_.nq);
  s.nu = Eigen::VectorXd::Zero(model_.nv);
  const Mat3 R = (Eigen::AngleAxisd(x[2], Vec3::UnitY()) * Eigen::AngleAxisd(x[1], Vec3::UnitX())).toRotationMatrix();
  const Quat qt(R);
  s.q[2] = x[0];
  s.q[3] = qt.w();
  s.q[4] = qt.x();
  s.q[5] = qt.y();
  s.q[6] = qt.z();
  s.q.tail(nj_) = x.segment(8, nj_);
  s.nu.head<3>() = x.segment<3>(3);
  s.nu.segment<3>(3) = R.transpose() * Vec3(x[6], x[7], kSectionVz);
  s.nu.tail(nj_) = x.segment(8 + nj_, nj_);
  return s;
}

void TrotStrideMap::mirrorRobot(Eigen::Ref<Eigen::VectorXd> r) const {
  const Eigen::VectorXd o = r;
  r[1] = -o[1];
  r[3] = -o[3];
  r[5] = -o[5];
  r[7] = -o[7];
  for (int j = 0; j < nj_; ++j) {
    r[8 + mirrorJoint_[j]] = mirrorSign_[j] * o[8 + j];
    r[8 + nj_ + mirrorJoint_[j]] = mirrorSign_[j] * o[8 + nj_ + j];
  }
  for (int f = 0; f < nDelta_; ++f) r[8 + 2 * nj_ + (f ^ 1)] = o[8 + 2 * nj_ + f];  // lf <-> rf, lh <-> rh
}

Eigen::VectorXd TrotStrideMap::mirror(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y = x;
  mirrorRobot(y.head(nRobot_));
  TrotController c(*refCtrl_);
  c.setMemory(tRef_, x.tail(nMemory_));
  c.mirror();
  y.tail(nMemory_) = c.memory(tRef_);
  return y;
}

const char* TrotStrideMap::fallReason(const sim::Simulation& sim, double height) const {
  const Vec3 e = sim::rollPitchYaw(sim.state().baseOrientation());
  if (sim.contacts().bodyContact) return "body contact";
  if (std::abs(e[0]) > options_.fallAngle || std::abs(e[1]) > options_.fallAngle) return "roll/pitch";
  if (sim.state().q[2] < options_.fallHeightFraction * height) return "height";
  return nullptr;
}

TrotController TrotStrideMap::startAt(const Eigen::VectorXd& x, sim::Simulation& sim) const {
  Eigen::VectorXd delta(config_.numKneeActuators());
  for (int f = 0; f < nDelta_; ++f) delta[kneeSlot_[f]] = x[8 + 2 * nj_ + f];
  sim.setState(robotState(x));
  sim.setKneeDelta(delta);
  sim.setTime(tRef_);
  TrotController c(*refCtrl_);
  c.setMemory(tRef_, x.tail(nMemory_));
  return c;
}

bool TrotStrideMap::run(const Eigen::VectorXd& x, double duration, std::vector<StrideSample>& record) const {
  if (x.size() != dimension() || !x.allFinite()) return false;
  sim::Simulation& sim = *sim_;
  TrotController c = startAt(x, sim);
  Commands cmd;
  cmd.resize(model_, config_);
  const long steps = std::lround(duration / sim.dt());
  for (long k = 0; k < steps; ++k) {
    record.push_back({sim.time() - tRef_, sim.state(), {}, {}, {}});
    for (int f = 0; f < 4; ++f) record.back().contact[f] = sim.contacts().feet[f].inContact;
    c.compute(sim.time(), sim.state(), sim.contacts(), cmd);
    sim.step(cmd);
    if (fallReason(sim, zRef_)) return false;
  }
  return true;
}

StrideStep TrotStrideMap::apply(const Eigen::VectorXd& x, std::vector<StrideSample>* record) const {
  StrideStep out;
  if (x.size() != dimension() || !x.allFinite()) {
    out.message = "not a finite point of the stride map";
    return out;
  }
  // A simulation of its own: apply is safe to call from several threads at once (the Jacobian's columns), and
  // its result depends on x alone, not on what an earlier call left in a reused world (which joint-limit rows
  // Bullet holds, in which order). Building one costs little against a stride's simulation.
  sim::Simulation sim(model_, config_, options_.sim);
  TrotController c = startAt(x, sim);
  Commands cmd;
  cmd.resize(model_, config_);
  const double dt = sim.dt();
  RobotState prev = sim.state();
  Eigen::VectorXd deltaPrev = sim.kneeDelta();
  double vzPrev = 0;
  bool touched = false;
  int step = 0;  // of a whole stride: 0 while pair 0's step, 1 while pair 1's
  Eigen::VectorXd memPrev = x.tail(nMemory_);
  const long maxSteps = std::lround((wholeStride_ ? 2 : 1) * options_.maxStrideTime / dt);
  for (long k = 0; k < maxSteps; ++k) {
    const RobotState& s = sim.state();
    const double t = sim.time(), vz = worldVz(s);
    if (record) record->push_back({t - tRef_, s, {}, {}, {}});
    if (record)
      for (int f = 0; f < 4; ++f) {
        record->back().contact[f] = sim.contacts().feet[f].inContact;
        record->back().slip[f] = sim.contacts().feet[f].slipSpeed;
        record->back().kneeDelta = sim.kneeDelta();
      }
    const bool crossing = k > 0 && touched && (stanceSection_ || c.phases().inFlight()) && vzPrev > 0 && vz <= 0;
    if (crossing && wholeStride_ && step == 0) {
      step = 1;  // the middle section of a whole stride: on to pair 1's step
      touched = false;
    } else if (crossing) {
      const double a = vzPrev / (vzPrev - vz);
      const double tSec = t - dt + a * dt;
      Eigen::VectorXd r = (1 - a) * reduce(prev, deltaPrev) + a * reduce(s, sim.kneeDelta());
      // The controller's memory too is interpolated between the two control steps (the delta model, for one,
      // moves 10 mrad per step): without it P would jump whenever the crossing moves to the next step.
      c.setMemory(tSec, (1 - a) * memPrev + a * c.memory(t));
      if (!wholeStride_) c.mirror();
      if (!c.sameMode(*refCtrl_)) {
        out.message = "mode changed: the next TOF is not the reference's (mirrored) discrete state";
        return out;
      }
      if (!wholeStride_) mirrorRobot(r);
      out.x.resize(dimension());
      out.x << r, c.memory(tSec);
      out.duration = tSec - tRef_;
      out.ok = out.x.allFinite();
      if (!out.ok) out.message = "non-finite state";
      return out;
    }
    if (k > 0) memPrev = c.memory(t);
    c.compute(t, s, sim.contacts(), cmd);
    const PhaseEvents& ev = c.phases().events();
    if (k == 0 && !ev.tof && !stanceSection_) {
      out.message = "the start point is not a top of flight for the controller";
      return out;
    }
    if (ev.touchdown[1 - step] && !touched) {
      out.message = "the wrong pair landed first";
      return out;
    }
    if (ev.touchdown[step]) touched = true;
    prev = s;
    deltaPrev = sim.kneeDelta();
    vzPrev = vz;
    sim.step(cmd);
    if (const char* why = fallReason(sim, zRef_)) {
      out.message = "fell (" + std::string(why) + ") at " + std::to_string(sim.time() - tRef_) + " s into the stride";
      return out;
    }
  }
  out.message = std::string(stanceSection_ ? "no apex after a touchdown" : "no top of flight") + " within " +
                std::to_string(options_.maxStrideTime) + " s";
  return out;
}

}  // namespace gaittune::cycle
