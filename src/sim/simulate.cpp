#include "gaittune/sim/simulate.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/io/number_format.hpp"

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

SimulateSummary simulate(Simulation& sim, Controller& controller, const SimulateOptions& opt, Trajectory* record) {
  const Model& model = sim.model();
  const RobotConfig& cfg = sim.config();
  if (!(opt.duration >= 0) || !std::isfinite(opt.duration)) throw InputError("", "--duration", "a duration >= 0 s");
  if (!(opt.controlRate > 0)) throw InputError("", "control rate", "a positive rate (Hz)");
  const double ratio = 1.0 / (opt.controlRate * sim.dt());
  const int substeps = static_cast<int>(std::lround(ratio));
  if (substeps < 1 || std::abs(ratio - substeps) > 1e-9)
    throw InputError("", "control rate",
                     "a whole number of simulation steps (dt = " + std::to_string(sim.dt()) + " s) per control period");
  const int nj = model.numJoints();
  const int nf = static_cast<int>(cfg.feet.size());
  const double mg = model.totalMass() * model.gravity.norm();

  // Record layout.
  if (record) {
    record->columns.clear();
    record->data.clear();
    auto& c = record->columns;
    c = {"time_s",      "base_x_m",    "base_y_m",    "base_z_m",     "quat_w",        "quat_x",        "quat_y",
         "quat_z",      "roll_deg",    "pitch_deg",   "yaw_deg",      "base_wx_rad_s", "base_wy_rad_s", "base_wz_rad_s",
         "base_vx_m_s", "base_vy_m_s", "base_vz_m_s", "world_vx_m_s", "world_vy_m_s",  "world_vz_m_s"};
    for (int k = 0; k < nf; ++k) {
      const std::string n = model.frames[cfg.feet[k]].name;
      for (const char* s : {"_contact", "_grf_x_n", "_grf_y_n", "_grf_z_n", "_slip_m_s"}) c.push_back(n + s);
    }
    c.push_back("body_contact");
    for (int j = 0; j < nj; ++j) c.push_back("q_" + model.bodies[j + 1].jointName + "_rad");
    for (int j = 0; j < nj; ++j) c.push_back("qd_" + model.bodies[j + 1].jointName + "_rad_s");
    for (int j = 0; j < nj; ++j) c.push_back("tau_" + model.bodies[j + 1].jointName + "_nm");
    for (int k = 0; k < cfg.numKneeActuators(); ++k)
      c.push_back("delta_" + model.bodies[cfg.knees[k]].jointName + "_rad");
    for (const auto& n : controller.telemetryNames()) c.push_back(n);
    const size_t steps = static_cast<size_t>(opt.duration * opt.controlRate / std::max(1, opt.recordEvery)) + 2;
    record->data.reserve(steps * c.size());
  }
  auto writeRow = [&](const Simulation& s) {
    if (!record) return;
    auto& d = record->data;
    const RobotState& x = s.state();
    const Quat qt = x.baseOrientation();
    const Vec3 rpy = rollPitchYaw(qt) * (180.0 / M_PI);
    const Vec3 vW = qt.normalized().toRotationMatrix() * x.nu.segment<3>(3);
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
    const auto tel = controller.telemetry();
    for (size_t i = 0; i < controller.telemetryNames().size(); ++i) d.push_back(i < tel.size() ? tel[i] : NAN);
  };

  SimulateSummary sum;
  Commands cmd;
  cmd.resize(model, cfg);
  cmd.kneeDelta = sim.kneeDelta();
  controller.reset(sim.state(), sim.time());
  const double h0 = sim.state().q[2] - sim.groundHeight(sim.state().q[0], sim.state().q[1]);
  sum.minBodyHeight = sum.maxBodyHeight = h0;
  const int steps = static_cast<int>(std::llround(opt.duration * opt.controlRate));

  // Foot drift: anchor at touchdown, largest horizontal excursion while the contact lasts.
  std::vector<Vec3> anchor(nf, Vec3::Zero());
  std::vector<bool> wasInContact(nf, false);
  // Touchdown groups, closed as the next group opens (no storage that grows: the loop makes no heap call).
  struct TouchdownGroup {
    int n = 0;
    double tA = 0, xA = 0, tB = 0, xB = 0;  // the first two touchdowns: time, torso-frame x of the foot
    double last = 0;                        // the latest touchdown's time
  } group;
  double spreadSum = 0, spreadMax = 0, leadSum = 0;
  int groups = 0, pairs = 0;
  auto closeGroup = [&] {
    if (group.n >= 2) {
      const double spread = group.last - group.tA;
      ++groups;
      spreadSum += spread;
      spreadMax = std::max(spreadMax, spread);
      if (group.n == 2) {
        ++pairs;
        leadSum += group.xA >= group.xB ? group.tB - group.tA : group.tA - group.tB;
      }
    }
    group.n = 0;
  };
  double grfSum = 0;
  const double t0 = sim.time();
  writeRow(sim);

  // Gait scoring state.
  auto tcol = [&](const char* n) {
    const auto names = controller.telemetryNames();
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    return -1;
  };
  const int cTorso = tcol("torso_control"), cRollD = tcol("roll_des_rad"), cPitchD = tcol("pitch_des_rad"),
            cTof = tcol("tof"), cSteps = tcol("steps"), cNoFlight = tcol("no_flight_steps");
  sum.scoreFrom = opt.duration > opt.scoreAfter ? opt.scoreAfter : 0.0;
  struct Acc {
    double s = 0, s2 = 0, mx = 0;
    long n = 0;
    void add(double v) { s += v, s2 += v * v, mx = std::max(mx, std::abs(v)), ++n; }
    double mean() const { return n ? s / n : NAN; }
    double rms() const { return n ? std::sqrt(s2 / n) : NAN; }
  };
  Acc vx, vxErr, vy, yawRate, tofH, rollErr, pitchErr, rollSt, pitchSt;
  long contactSteps = 0, satSteps = 0, velSteps = 0, scoredSteps = 0;
  double work = 0, xStart = NAN, xEnd = NAN, tofMin = 1e300, tofMax = -1e300;
  const double muS = sim.options().frictionStatic;
  Eigen::VectorXd deltaPrev = sim.kneeDelta();
  std::vector<bool> isKnee(nj, false);
  if (cfg.hasSpring())
    for (int b : cfg.knees) isKnee[b - 1] = true;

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
    ++sum.controlSteps;

    const RobotState& x = sim.state();
    const ContactReadings& cr = sim.contacts();
    const bool scored = sim.time() - t0 >= sum.scoreFrom - 1e-12;
    for (int f = 0; f < nf; ++f) {
      const Vec3 p = sim.footPositionWorld(f);
      if (cr.feet[f].inContact) {
        if (!wasInContact[f]) anchor[f] = p;
        if (!wasInContact[f] && scored) {
          const double t = sim.time();
          if (group.n > 0 && t - group.tA > opt.touchdownGroupWindow + 1e-9) closeGroup();
          const double xb = (x.baseOrientation().normalized().conjugate() * (p - x.q.head<3>())).x();
          if (group.n == 0) {
            group.tA = t;
            group.xA = xb;
          } else if (group.n == 1) {
            group.tB = t;
            group.xB = xb;
          }
          group.last = t;
          ++group.n;
        }
        sum.footDriftMax = std::max(sum.footDriftMax, (p - anchor[f]).head<2>().norm());
      }
      wasInContact[f] = cr.feet[f].inContact;
    }
    grfSum += cr.totalForce_W().z();
    sum.maxPenetration = std::max(sum.maxPenetration, sim.maxFootPenetration());
    const double h = x.q[2] - sim.groundHeight(x.q[0], x.q[1]);
    sum.minBodyHeight = std::min(sum.minBodyHeight, h);
    sum.maxBodyHeight = std::max(sum.maxBodyHeight, h);
    if (record && (k + 1) % std::max(1, opt.recordEvery) == 0) writeRow(sim);

    // Gait scores.
    {
      const auto tel = controller.telemetry();
      auto telv = [&](int i) { return i >= 0 && i < static_cast<int>(tel.size()) ? tel[i] : NAN; };
      if (cSteps >= 0) sum.steps = static_cast<int>(telv(cSteps));
      if (cNoFlight >= 0) sum.noFlightSteps = static_cast<int>(telv(cNoFlight));
      for (const auto& f : cr.feet) {
        sum.peakGrf = std::max(sum.peakGrf, f.force_W.norm());
        sum.peakGrfZ = std::max(sum.peakGrfZ, f.force_W.z());
      }
      if (scored) {
        ++scoredSteps;
        const Quat qt = x.baseOrientation().normalized();
        const Mat3 R = qt.toRotationMatrix();
        const Vec3 vW = R * x.nu.segment<3>(3);
        const Vec3 rpy = rollPitchYaw(qt);
        if (std::isnan(xStart)) xStart = x.q[0];
        xEnd = x.q[0];
        vx.add(vW.x());
        vxErr.add(vW.x() - opt.commandedSpeed);
        vy.add(vW.y());
        yawRate.add((R * x.nu.head<3>()).z());
        if (telv(cTof) > 0.5) {
          tofH.add(h);
          tofMin = std::min(tofMin, h);
          tofMax = std::max(tofMax, h);
        }
        if (telv(cTorso) > 0.5) {
          const double rd = telv(cRollD), pd = telv(cPitchD);
          if (std::isfinite(rd)) rollErr.add((rpy[0] - rd) * 180 / M_PI);
          if (std::isfinite(pd)) pitchErr.add((rpy[1] - pd) * 180 / M_PI);
          rollSt.add(rpy[0] * 180 / M_PI);
          pitchSt.add(rpy[1] * 180 / M_PI);
        }
        for (const auto& f : cr.feet) {
          if (!f.inContact) continue;
          ++contactSteps;
          if (f.slipSpeed > opt.slipSpeed) ++sum.frictionSlipSteps;
          if (f.force_W.z() > 0 && f.force_W.head<2>().norm() > 1.01 * muS * f.force_W.z())
            ++sum.frictionConeViolations;
        }
        bool sat = false;
        const double dtc = 1.0 / opt.controlRate;
        for (int j = 0; j < nj; ++j) {
          const double tau = sim.appliedTorques()[j];
          sat |= std::abs(tau) >= model.bodies[j + 1].limits.effort * (1 - 1e-9);
          if (!isKnee[j]) work += std::max(0.0, tau * x.nu[6 + j]) * dtc;
        }
        // Knee actuators work on the spring through delta: tau_spring * d delta.
        for (int kk = 0; kk < cfg.numKneeActuators(); ++kk) {
          const int j = cfg.knees[kk] - 1;
          const double dd = sim.kneeDelta()[kk] - deltaPrev[kk];
          work += std::max(0.0, -cfg.kneeSign[kk] * sim.appliedTorques()[j] * dd);
        }
        satSteps += sat;
        velSteps += sim.velocityLimited();
      }
      deltaPrev = sim.kneeDelta();
    }

    if (sim.options().ground) {
      const Vec3 rpy = rollPitchYaw(x.baseOrientation());
      std::string reason;
      if (cr.bodyContact)
        reason = "body contact";
      else if (std::abs(rpy[0]) > opt.fallAngle || std::abs(rpy[1]) > opt.fallAngle)
        reason = "roll/pitch";
      else if (h < opt.fallHeightFraction * h0)
        reason = "height";
      if (!reason.empty() && !sum.fell) {
        sum.fell = true;
        sum.fallReason = reason;
        sum.survivedSeconds = sim.time() - t0;
        if (opt.stopOnFall) break;
      }
    }
    if (opt.onStep && !opt.onStep(sim)) break;
  }
  const auto wall1 = Clock::now();
  sum.wallSeconds = seconds(wall1 - wall0);
  sum.bulletSeconds = seconds(tBullet);
  sum.controllerSeconds = seconds(tCtrl);
  const double simulated = sim.time() - t0;
  if (!sum.fell) sum.survivedSeconds = simulated;
  sum.realTimeFactor = sum.wallSeconds > 0 ? simulated / sum.wallSeconds : 0;
  sum.grfZOverMg = sum.controlSteps > 0 ? grfSum / sum.controlSteps / mg : 0;
  sum.meanSpeedX = vx.mean();
  sum.speedErrMean = vxErr.mean();
  sum.speedErrRms = vxErr.rms();
  sum.meanSpeedY = vy.mean();
  sum.rmsSpeedY = vy.rms();
  sum.meanYawRate = yawRate.mean();
  sum.rmsYawRate = yawRate.rms();
  sum.tofCount = static_cast<int>(tofH.n);
  if (tofH.n) {
    sum.tofHeightMean = tofH.mean();
    sum.tofHeightMax = tofMax;
    sum.tofHeightMin = tofMin;
  }
  sum.stanceRollErrRmsDeg = rollErr.rms();
  sum.stanceRollErrMaxDeg = rollErr.n ? rollErr.mx : NAN;
  sum.stancePitchErrRmsDeg = pitchErr.rms();
  sum.stancePitchErrMaxDeg = pitchErr.n ? pitchErr.mx : NAN;
  sum.stanceRollRmsDeg = rollSt.rms();
  sum.stanceRollMaxDeg = rollSt.n ? rollSt.mx : NAN;
  sum.stancePitchRmsDeg = pitchSt.rms();
  sum.stancePitchMaxDeg = pitchSt.n ? pitchSt.mx : NAN;
  sum.frictionSlipFraction = contactSteps ? static_cast<double>(sum.frictionSlipSteps) / contactSteps : NAN;
  sum.torqueSaturationFraction = scoredSteps ? static_cast<double>(satSteps) / scoredSteps : NAN;
  sum.velocityLimitFraction = scoredSteps ? static_cast<double>(velSteps) / scoredSteps : NAN;
  sum.distanceX = std::isnan(xStart) ? NAN : xEnd - xStart;
  sum.costOfTransport = sum.distanceX > 0.01 ? work / (mg * sum.distanceX) : NAN;
  closeGroup();
  sum.touchdownGroups = groups;
  if (groups) {
    sum.touchdownSpreadMeanMs = 1e3 * spreadSum / groups;
    sum.touchdownSpreadMaxMs = 1e3 * spreadMax;
  }
  if (pairs) sum.touchdownForeLeadMeanMs = 1e3 * leadSum / pairs;
  return sum;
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
