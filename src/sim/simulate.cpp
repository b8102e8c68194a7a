#include "gaittune/sim/simulate.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/model/robot.hpp"

namespace gaittune::sim {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

int Trajectory::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

Vec3 rollPitchYaw(const Quat& q) {
  const Mat3 R = q.normalized().toRotationMatrix();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Vec3(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

namespace {

// The trajectory's columns and rows (SimulateOptions::record).
class Recorder {
 public:
  Recorder(Trajectory* t, const Simulation& sim, const Controller& controller, const SimulateOptions& opt)
      : t_(t), controller_(controller) {
    if (!t_) return;
    const Model& model = sim.model();
    const RobotConfig& cfg = sim.config();
    auto& c = t_->columns;
    t_->data.clear();
    c = {"time_s",      "base_x_m",    "base_y_m",    "base_z_m",     "quat_w",        "quat_x",        "quat_y",
         "quat_z",      "roll_deg",    "pitch_deg",   "yaw_deg",      "base_wx_rad_s", "base_wy_rad_s", "base_wz_rad_s",
         "base_vx_m_s", "base_vy_m_s", "base_vz_m_s", "world_vx_m_s", "world_vy_m_s",  "world_vz_m_s"};
    for (int k = 0; k < static_cast<int>(cfg.feet.size()); ++k) {
      const std::string n = footLabel(model, cfg, k);
      for (const char* s : {"_contact", "_grf_x_n", "_grf_y_n", "_grf_z_n", "_slip_m_s"}) c.push_back(n + s);
    }
    c.push_back("body_contact");
    const int nj = model.numJoints();
    for (int j = 0; j < nj; ++j) c.push_back("q_" + model.bodies[j + 1].jointName + "_rad");
    for (int j = 0; j < nj; ++j) c.push_back("qd_" + model.bodies[j + 1].jointName + "_rad_s");
    for (int j = 0; j < nj; ++j) c.push_back("tau_" + model.bodies[j + 1].jointName + "_nm");
    for (int k = 0; k < cfg.numKneeActuators(); ++k)
      c.push_back("delta_" + model.bodies[cfg.knees[k]].jointName + "_rad");
    for (const auto& n : controller.telemetryNames()) c.push_back(n);
    const size_t rows = static_cast<size_t>(opt.duration * opt.controlRate / std::max(1, opt.recordEvery)) + 2;
    t_->data.reserve(rows * c.size());
  }

  void row(const Simulation& s) {
    if (!t_) return;
    auto& d = t_->data;
    const RobotState& x = s.state();
    const Quat qt = x.baseOrientation();
    const Vec3 rpy = rollPitchYaw(qt) * (180.0 / M_PI);
    const Vec3 vW = qt.normalized().toRotationMatrix() * x.nu.segment<3>(3);
    const int nj = s.model().numJoints();
    d.push_back(s.time());
    for (int i = 0; i < 7; ++i) d.push_back(x.q[i]);
    for (int i = 0; i < 3; ++i) d.push_back(rpy[i]);
    for (int i = 0; i < 6; ++i) d.push_back(x.nu[i]);
    for (int i = 0; i < 3; ++i) d.push_back(vW[i]);
    for (const auto& c : s.contacts().feet) {
      d.push_back(c.inContact ? 1 : 0);
      for (int i = 0; i < 3; ++i) d.push_back(c.force_W[i]);
      d.push_back(c.slipSpeed);
    }
    d.push_back(s.contacts().bodyContact ? 1 : 0);
    for (int j = 0; j < nj; ++j) d.push_back(x.q[7 + j]);
    for (int j = 0; j < nj; ++j) d.push_back(x.nu[6 + j]);
    for (int j = 0; j < nj; ++j) d.push_back(s.appliedTorques()[j]);
    for (int k = 0; k < s.kneeDelta().size(); ++k) d.push_back(s.kneeDelta()[k]);
    const auto tel = controller_.telemetry();
    for (size_t i = 0; i < controller_.telemetryNames().size(); ++i) d.push_back(i < tel.size() ? tel[i] : NAN);
  }

 private:
  Trajectory* t_;
  const Controller& controller_;
};

// Touchdown groups in the scored window: touchdowns of different feet within `window` of a group's first form one
// group (a trot's diagonal pair); each is closed as the next opens, so nothing grows (no heap call in the loop).
class TouchdownGroups {
 public:
  explicit TouchdownGroups(double window) : window_(window) {}
  // Foot touchdown at t, at torso-frame x.
  void add(double t, double x) {
    if (n_ > 0 && t - tA_ > window_ + 1e-9) close();
    if (n_ == 0) tA_ = t, xA_ = x;
    if (n_ == 1) tB_ = t, xB_ = x;
    last_ = t;
    ++n_;
  }
  void finish(SimulateSummary& sum) {
    close();
    sum.touchdownGroups = groups_;
    if (groups_) {
      sum.touchdownSpreadMeanMs = 1e3 * spreadSum_ / groups_;
      sum.touchdownSpreadMaxMs = 1e3 * spreadMax_;
    }
    if (pairs_) sum.touchdownForeLeadMeanMs = 1e3 * leadSum_ / pairs_;
  }

 private:
  void close() {
    if (n_ >= 2) {
      const double spread = last_ - tA_;
      ++groups_;
      spreadSum_ += spread;
      spreadMax_ = std::max(spreadMax_, spread);
      if (n_ == 2) {
        ++pairs_;
        leadSum_ += xA_ >= xB_ ? tB_ - tA_ : tA_ - tB_;
      }
    }
    n_ = 0;
  }
  double window_;
  int n_ = 0, groups_ = 0, pairs_ = 0;
  double tA_ = 0, xA_ = 0, tB_ = 0, xB_ = 0, last_ = 0;
  double spreadSum_ = 0, spreadMax_ = 0, leadSum_ = 0;
};

struct Acc {
  double s = 0, s2 = 0, mx = 0;
  long n = 0;
  void add(double v) { s += v, s2 += v * v, mx = std::max(mx, std::abs(v)), ++n; }
  double mean() const { return n ? s / n : NAN; }
  double rms() const { return n ? std::sqrt(s2 / n) : NAN; }
  double max() const { return n ? mx : NAN; }
};

// The controller's telemetry the scores read, by name (absent: NaN).
struct TelemetryColumns {
  int torso, rollDes, pitchDes, tof, steps, noFlight;
  int vxCmd, vyCmd, wzCmd, headingCmd;  // the commands as ramped (control/command.hpp)
  explicit TelemetryColumns(const Controller& c) {
    auto col = [&](const char* n) {
      const auto names = c.telemetryNames();
      for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == n) return static_cast<int>(i);
      return -1;
    };
    torso = col("torso_control"), rollDes = col("roll_des_rad"), pitchDes = col("pitch_des_rad");
    tof = col("tof"), steps = col("steps"), noFlight = col("no_flight_steps");
    vxCmd = col("speed_cmd_m_s"), vyCmd = col("lateral_cmd_m_s"), wzCmd = col("yaw_rate_cmd_rad_s");
    headingCmd = col("heading_cmd_rad");
  }
};

// What the summary measures, step by step: foot drift, GRF, heights (the whole run); gait scores, saturation and
// work (the scored window); falls.
class Meter {
 public:
  Meter(const Simulation& sim, const Controller& controller, const SimulateOptions& opt, double h0)
      : sim_(sim),
        controller_(controller),
        opt_(opt),
        tel_(controller),
        groups_(opt.touchdownGroupWindow * std::sqrt(thresholdScale(sim.model(), sim.config()).length)),
        slipSpeed_(opt.slipSpeed * std::sqrt(thresholdScale(sim.model(), sim.config()).length)),
        h0_(h0),
        t0_(sim.time()),
        anchor_(sim.config().feet.size(), Vec3::Zero()),
        wasInContact_(sim.config().feet.size(), false),
        isKnee_(sim.model().numJoints(), false),
        deltaPrev_(sim.kneeDelta()),
        lastEffort_(sim.model().numJoints(), -1e300),
        lastPosition_(sim.model().numJoints(), -1e300) {
    sum_.minBodyHeight = sum_.maxBodyHeight = h0;
    sum_.scoreFrom = opt.duration > opt.scoreAfter ? opt.scoreAfter : 0.0;
    const RobotConfig& cfg = sim.config();
    if (cfg.hasSpring())
      for (int b : cfg.knees) isKnee_[b - 1] = true;
  }

  // After each control step; true when the robot fell this step (the first fall is kept).
  bool step() {
    ++sum_.controlSteps;
    const RobotState& x = sim_.state();
    const bool scored = sim_.time() - t0_ >= sum_.scoreFrom - 1e-12;
    const double h = x.q[2] - sim_.groundHeight(x.q[0], x.q[1]);
    feet(x, scored);
    grfSum_ += sim_.contacts().totalForce_W().z();
    sum_.maxPenetration = std::max(sum_.maxPenetration, sim_.maxFootPenetration());
    sum_.minBodyHeight = std::min(sum_.minBodyHeight, h);
    sum_.maxBodyHeight = std::max(sum_.maxBodyHeight, h);
    gait(x, h, scored);
    track(x, scored);
    limits(x);
    return fall(x, h);
  }

  SimulateSummary finish(double wallSeconds, double bulletSeconds, double controllerSeconds);

 private:
  void feet(const RobotState& x, bool scored);
  void gait(const RobotState& x, double h, bool scored);
  void track(const RobotState& x, bool scored);
  void actuators(const RobotState& x);
  void limits(const RobotState& x);
  bool fall(const RobotState& x, double h);
  std::string cause(const RobotState& x, double h) const;
  double tel(int i) const {
    const auto t = controller_.telemetry();
    return i >= 0 && i < static_cast<int>(t.size()) ? t[i] : NAN;
  }

  const Simulation& sim_;
  const Controller& controller_;
  const SimulateOptions& opt_;
  TelemetryColumns tel_;
  TouchdownGroups groups_;
  double slipSpeed_, h0_, t0_;
  SimulateSummary sum_;
  std::vector<Vec3> anchor_;  // foot drift: anchored at touchdown, largest horizontal excursion in the contact
  std::vector<bool> wasInContact_, isKnee_;
  Eigen::VectorXd deltaPrev_;
  // Per joint, the latest time at its effort limit and at a position limit; the latest velocity-limited step.
  std::vector<double> lastEffort_, lastPosition_;
  double lastVelocity_ = -1e300;
  long satRun_ = 0, velRun_ = 0;
  double grfSum_ = 0, work_ = 0, xStart_ = NAN, xEnd_ = NAN, tofMin_ = 1e300, tofMax_ = -1e300;
  Acc vx_, vxErr_, vy_, yawRate_, tofH_, rollErr_, pitchErr_, rollSt_, pitchSt_;
  // Command tracking: the commanded path (position and heading) integrated from the commands since the start.
  Acc trackVx_, trackVy_, trackWz_, headingErr_, pathDev_;
  CommandedPath path_;
  long contactSteps_ = 0, satSteps_ = 0, velSteps_ = 0, scoredSteps_ = 0;
};

void Meter::feet(const RobotState& x, bool scored) {
  const ContactReadings& cr = sim_.contacts();
  for (size_t f = 0; f < anchor_.size(); ++f) {
    const Vec3 p = sim_.footPositionWorld(static_cast<int>(f));
    if (cr.feet[f].inContact) {
      if (!wasInContact_[f]) anchor_[f] = p;
      if (!wasInContact_[f] && scored)
        groups_.add(sim_.time(), (x.baseOrientation().normalized().conjugate() * (p - x.q.head<3>())).x());
      sum_.footDriftMax = std::max(sum_.footDriftMax, (p - anchor_[f]).head<2>().norm());
    }
    wasInContact_[f] = cr.feet[f].inContact;
    sum_.peakGrf = std::max(sum_.peakGrf, cr.feet[f].force_W.norm());
    sum_.peakGrfZ = std::max(sum_.peakGrfZ, cr.feet[f].force_W.z());
  }
}

void Meter::gait(const RobotState& x, double h, bool scored) {
  if (tel_.steps >= 0) sum_.steps = static_cast<int>(tel(tel_.steps));
  if (tel_.noFlight >= 0) sum_.noFlightSteps = static_cast<int>(tel(tel_.noFlight));
  if (scored) {
    ++scoredSteps_;
    const Quat qt = x.baseOrientation().normalized();
    const Mat3 R = qt.toRotationMatrix();
    const Vec3 vW = R * x.nu.segment<3>(3);
    const Vec3 rpy = rollPitchYaw(qt);
    if (std::isnan(xStart_)) xStart_ = x.q[0];
    xEnd_ = x.q[0];
    vx_.add(vW.x());
    vxErr_.add(vW.x() - opt_.commandedSpeed);
    vy_.add(vW.y());
    yawRate_.add((R * x.nu.head<3>()).z());
    if (tel(tel_.tof) > 0.5) {
      tofH_.add(h);
      tofMin_ = std::min(tofMin_, h);
      tofMax_ = std::max(tofMax_, h);
    }
    if (tel(tel_.torso) > 0.5) {
      const double rd = tel(tel_.rollDes), pd = tel(tel_.pitchDes);
      if (std::isfinite(rd)) rollErr_.add((rpy[0] - rd) * 180 / M_PI);
      if (std::isfinite(pd)) pitchErr_.add((rpy[1] - pd) * 180 / M_PI);
      rollSt_.add(rpy[0] * 180 / M_PI);
      pitchSt_.add(rpy[1] * 180 / M_PI);
    }
    const double muS = sim_.options().frictionStatic;
    for (const auto& f : sim_.contacts().feet) {
      if (!f.inContact) continue;
      ++contactSteps_;
      if (f.slipSpeed > slipSpeed_) ++sum_.frictionSlipSteps;
      if (f.force_W.z() > 0 && f.force_W.head<2>().norm() > 1.01 * muS * f.force_W.z()) ++sum_.frictionConeViolations;
    }
    actuators(x);
  }
  deltaPrev_ = sim_.kneeDelta();
}

// Command tracking, when the controller reports its commands: velocities in the heading frame against the ramped
// commands, and the pose against the commanded path. The commanded heading is the heading mode's target, else the
// integral of the commanded yaw rate; the commanded position integrates the commanded velocities along it. Both
// start from the run's start pose, so an early error stays in the path (as it would on a course).
void Meter::track(const RobotState& x, bool scored) {
  if (tel_.vxCmd < 0 || tel_.vyCmd < 0 || tel_.wzCmd < 0) return;
  const Quat qt = x.baseOrientation().normalized();
  const Mat3 R = qt.toRotationMatrix();
  const double psi = rollPitchYaw(qt)[2];
  const double vxc = tel(tel_.vxCmd), vyc = tel(tel_.vyCmd), wzc = tel(tel_.wzCmd), hc = tel(tel_.headingCmd);
  path_.step(vxc, vyc, wzc, hc, 1.0 / opt_.controlRate, psi, x.q.head<3>());
  if (!scored) return;
  const Vec3 vW = R * x.nu.segment<3>(3);
  const double c = std::cos(psi), sn = std::sin(psi);
  trackVx_.add(c * vW.x() + sn * vW.y() - vxc);
  trackVy_.add(-sn * vW.x() + c * vW.y() - vyc);
  trackWz_.add((R * x.nu.head<3>()).z() - wzc);
  sum_.headingErrEndDeg = wrapAngle(psi - path_.heading) * 180 / M_PI;
  sum_.pathDeviationEnd = (x.q.head<2>() - path_.position.head<2>()).norm();
  headingErr_.add(sum_.headingErrEndDeg);
  pathDev_.add(sum_.pathDeviationEnd);
}

// Saturation and positive actuator work; knee actuators work on the spring through delta: tau_spring * d delta.
void Meter::actuators(const RobotState& x) {
  const Model& model = sim_.model();
  const RobotConfig& cfg = sim_.config();
  bool sat = false;
  const double dtc = 1.0 / opt_.controlRate;
  for (int j = 0; j < model.numJoints(); ++j) {
    const double tau = sim_.appliedTorques()[j];
    sat |= std::abs(tau) >= model.bodies[j + 1].limits.effort * (1 - 1e-9);
    if (!isKnee_[j]) work_ += std::max(0.0, tau * x.nu[6 + j]) * dtc;
  }
  for (int k = 0; k < cfg.numKneeActuators(); ++k) {
    const int j = cfg.knees[k] - 1;
    const double dd = sim_.kneeDelta()[k] - deltaPrev_[k];
    work_ += std::max(0.0, -cfg.kneeSign[k] * sim_.appliedTorques()[j] * dd);
  }
  satSteps_ += sat;
  velSteps_ += sim_.velocityLimited();
}

void Meter::limits(const RobotState& x) {
  const Model& model = sim_.model();
  const double t = sim_.time();
  bool saturated = false;
  for (int j = 0; j < model.numJoints(); ++j) {
    const JointLimits& L = model.bodies[j + 1].limits;
    if (std::abs(sim_.appliedTorques()[j]) >= L.effort * (1 - 1e-9)) lastEffort_[j] = t, saturated = true;
    if (x.q[7 + j] <= L.lower + 1e-3 || x.q[7 + j] >= L.upper - 1e-3) lastPosition_[j] = t;
  }
  if (sim_.velocityLimited()) lastVelocity_ = t;
  satRun_ += saturated;
  velRun_ += sim_.velocityLimited();
}

std::string Meter::cause(const RobotState& x, double h) const {
  const Model& model = sim_.model();
  const Vec3 rpy = rollPitchYaw(x.baseOrientation()) * (180 / M_PI);
  std::string c;
  const int body = sim_.contacts().touchBody;
  if (sim_.contacts().bodyContact && body >= 0 && body < static_cast<int>(model.bodies.size()))
    c = model.bodies[body].name + " touched the ground; ";
  c += "roll " + io::significant(rpy[0], 3) + " deg, pitch " + io::significant(rpy[1], 3) + " deg, base " +
       io::significant(h, 3) + " m above the ground (" + io::significant(h0_, 3) + " m at the start)";
  const double t = sim_.time();
  std::string at;
  for (int j = 0; j < model.numJoints(); ++j) {
    std::string why;
    if (t - lastEffort_[j] <= 1) why = "effort";
    if (t - lastPosition_[j] <= 1) why += std::string(why.empty() ? "" : ", ") + "position";
    if (!why.empty()) at += (at.empty() ? "" : ", ") + model.bodies[j + 1].jointName + " (" + why + ")";
  }
  if (!at.empty()) c += "; at their limits in the last second: " + at;
  if (t - lastVelocity_ <= 1) c += "; motors cut by their velocity limits in the last second";
  return c;
}

bool Meter::fall(const RobotState& x, double h) {
  if (!sim_.options().ground || sum_.fell) return false;
  const Vec3 rpy = rollPitchYaw(x.baseOrientation());
  const char* reason = nullptr;
  if (sim_.contacts().bodyContact)
    reason = "body contact";
  else if (std::abs(rpy[0]) > opt_.fallAngle || std::abs(rpy[1]) > opt_.fallAngle)
    reason = "roll/pitch";
  else if (h < opt_.fallHeightFraction * h0_)
    reason = "height";
  if (!reason) return false;
  sum_.fell = true;
  sum_.fallReason = reason;
  sum_.fallCause = cause(x, h);
  sum_.survivedSeconds = sim_.time() - t0_;
  return true;
}

SimulateSummary Meter::finish(double wall, double bullet, double ctrl) {
  SimulateSummary& s = sum_;
  const double mg = sim_.model().totalMass() * sim_.model().gravity.norm();
  s.wallSeconds = wall;
  s.bulletSeconds = bullet;
  s.controllerSeconds = ctrl;
  const double simulated = sim_.time() - t0_;
  if (!s.fell) s.survivedSeconds = simulated;
  s.realTimeFactor = wall > 0 ? simulated / wall : 0;
  s.grfZOverMg = s.controlSteps > 0 ? grfSum_ / s.controlSteps / mg : 0;
  s.meanSpeedX = vx_.mean();
  s.speedErrMean = vxErr_.mean();
  s.speedErrRms = vxErr_.rms();
  s.meanSpeedY = vy_.mean();
  s.rmsSpeedY = vy_.rms();
  s.meanYawRate = yawRate_.mean();
  s.rmsYawRate = yawRate_.rms();
  s.tofCount = static_cast<int>(tofH_.n);
  if (tofH_.n) {
    s.tofHeightMean = tofH_.mean();
    s.tofHeightMax = tofMax_;
    s.tofHeightMin = tofMin_;
  }
  s.stanceRollErrRmsDeg = rollErr_.rms();
  s.stanceRollErrMaxDeg = rollErr_.max();
  s.stancePitchErrRmsDeg = pitchErr_.rms();
  s.stancePitchErrMaxDeg = pitchErr_.max();
  s.stanceRollRmsDeg = rollSt_.rms();
  s.stanceRollMaxDeg = rollSt_.max();
  s.stancePitchRmsDeg = pitchSt_.rms();
  s.stancePitchMaxDeg = pitchSt_.max();
  s.frictionSlipFraction = contactSteps_ ? static_cast<double>(s.frictionSlipSteps) / contactSteps_ : NAN;
  s.torqueSaturationFraction = scoredSteps_ ? static_cast<double>(satSteps_) / scoredSteps_ : NAN;
  s.velocityLimitFraction = scoredSteps_ ? static_cast<double>(velSteps_) / scoredSteps_ : NAN;
  s.torqueSaturationFractionRun = s.controlSteps ? static_cast<double>(satRun_) / s.controlSteps : NAN;
  s.velocityLimitFractionRun = s.controlSteps ? static_cast<double>(velRun_) / s.controlSteps : NAN;
  s.distanceX = std::isnan(xStart_) ? NAN : xEnd_ - xStart_;
  s.trackVxMean = trackVx_.mean();
  s.trackVxRms = trackVx_.rms();
  s.trackVyRms = trackVy_.rms();
  s.trackWzRms = trackWz_.rms();
  s.headingErrMaxDeg = headingErr_.max();
  s.pathDeviationMax = pathDev_.max();
  s.costOfTransport = s.distanceX > 0.01 ? work_ / (mg * s.distanceX) : NAN;
  groups_.finish(s);
  return s;
}

// Simulation steps per control step (a whole number, else InputError).
int substepsOf(const Simulation& sim, const SimulateOptions& opt) {
  if (!(opt.duration >= 0) || !std::isfinite(opt.duration)) throw InputError("", "--duration", "a duration >= 0 s");
  if (!(opt.controlRate > 0)) throw InputError("", "control rate", "a positive rate (Hz)");
  const double ratio = 1.0 / (opt.controlRate * sim.dt());
  const int substeps = static_cast<int>(std::lround(ratio));
  if (substeps < 1 || std::abs(ratio - substeps) > 1e-9)
    throw InputError("", "control rate",
                     "a whole number of simulation steps (dt = " + std::to_string(sim.dt()) + " s) per control period");
  return substeps;
}

}  // namespace

SimulateSummary simulate(Simulation& sim, Controller& controller, const SimulateOptions& opt, Trajectory* record) {
  const int substeps = substepsOf(sim, opt);
  Recorder rec(record, sim, controller, opt);
  Commands cmd;
  cmd.resize(sim.model(), sim.config());
  cmd.kneeDelta = sim.kneeDelta();
  controller.reset(sim.state(), sim.time());
  Meter meter(sim, controller, opt, sim.state().q[2] - sim.groundHeight(sim.state().q[0], sim.state().q[1]));
  rec.row(sim);
  const int steps = static_cast<int>(std::llround(opt.duration * opt.controlRate));
  const auto wall0 = Clock::now();
  Clock::duration tCtrl{}, tBullet{};
  for (int k = 0; k < steps; ++k) {
    const auto a = Clock::now();
    controller.compute(sim.time(), sim.state(), sim.contacts(), cmd);
    const auto b = Clock::now();
    for (int s = 0; s < substeps; ++s) sim.step(cmd);
    const auto c = Clock::now();
    tCtrl += b - a;
    tBullet += c - b;
    const bool fell = meter.step();
    if (record && (k + 1) % std::max(1, opt.recordEvery) == 0) rec.row(sim);
    if (fell && opt.stopOnFall) break;
    if (opt.onStep && !opt.onStep(sim)) break;
  }
  return meter.finish(seconds(Clock::now() - wall0), seconds(tBullet), seconds(tCtrl));
}

void writeTrajectoryCsv(const std::string& path, const Trajectory& t) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const std::string tmp = path + ".tmp";
  {
    FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + tmp);
    for (size_t i = 0; i < t.columns.size(); ++i) std::fprintf(f, "%s%s", i ? "," : "", t.columns[i].c_str());
    std::fputc('\n', f);
    const size_t nc = t.columns.size();
    for (int r = 0; r < t.rows(); ++r) {
      for (size_t i = 0; i < nc; ++i) std::fprintf(f, "%s%s", i ? "," : "", io::shortest(t.data[r * nc + i]).c_str());
      std::fputc('\n', f);
    }
    if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace gaittune::sim
