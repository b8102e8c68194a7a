#include "gaittune/sim/robot_init.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "gaittune/sim/simulation.hpp"

namespace gaittune::sim {

namespace {

// Numbers for people: `digits` significant digits, or (digits 0) rounded to 1e-9 and printed in the shortest form
// that reads back to that value (std::to_chars).
std::string num(double v, int digits = 0) {
  if (std::abs(v) < 1e-12) v = 0;
  char buf[64];
  if (digits > 0) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
  }
  const double r = std::round(v * 1e9) / 1e9;
  const auto res = std::to_chars(buf, buf + sizeof buf, r);
  return std::string(buf, res.ptr);
}

// The radius of a sphere collision centred (within 5 mm) on the foot frame.
double footSphereRadius(const Model& model, int frame) {
  const Frame& f = model.frames[frame];
  for (const Collision& c : model.bodies[f.body].collisions)
    if (c.shape == Collision::Shape::Sphere && (c.X_body.r - f.position()).norm() < 5e-3) return c.radius;
  return 0;
}

std::string relativePath(const std::string& target, const std::string& fromFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(fs::path(fromFile)).parent_path();
  return fs::absolute(fs::path(target)).lexically_normal().lexically_relative(dir.lexically_normal()).generic_string();
}

}  // namespace

RobotInitSummary robotInit(const std::string& urdfPath, const std::string& yamlPath, const RobotInitOptions& o) {
  Model model = loadUrdf(urdfPath);
  attachUrdfCollisions(model, urdfPath);
  RobotInitSummary s;
  s.mass = model.totalMass();

  std::vector<int> feet;
  if (o.feet.empty()) {
    feet = findFootFrames(model);
  } else {
    for (const auto& n : o.feet) {
      int idx = -1;
      for (int f = 0; f < static_cast<int>(model.frames.size()); ++f)
        if (model.frames[f].name == n) idx = f;
      if (idx < 0) throw InputError(urdfPath, "--feet '" + n + "'", "a link (frame) of the URDF");
      feet.push_back(idx);
    }
  }
  if (feet.empty())
    throw InputError(urdfPath, "feet",
                     "four foot links (none found: no link name ends in 'foot'; name them with --feet A,B,C,D)");
  LegDetectOptions lo;
  lo.sourceFile = urdfPath;
  lo.defaultKneeBackward = o.kneeBackward;
  const auto legs = describeLegs(model, feet, lo);

  // Foot radius: the collision sphere at each foot.
  double radius = o.footRadius;
  if (radius <= 0) {
    for (const auto& L : legs) {
      const double r = footSphereRadius(model, L.chain.foot);
      if (r <= 0)
        throw InputError(urdfPath, model.frames[L.chain.foot].name,
                         "a <collision><sphere> centred on the foot link (none), or give --foot-radius R");
      if (radius > 0 && std::abs(r - radius) > 1e-9)
        s.notes.push_back("foot spheres differ in radius; using the largest");
      radius = std::max(radius, r);
    }
    s.notes.push_back("foot radius " + num(radius) + " m from the feet's collision spheres");
  }
  s.footRadius = radius;

  // Stand height: each foot under its root at kStandReach of the reach; the lowest such torso height over the legs.
  double reach = 1e300, height = 1e300;
  for (const auto& L : legs) {
    reach = std::min(reach, L.reach);
    height = std::min(height, -L.root.z() + kStandReach * L.reach + radius);
  }
  s.reach = reach;
  if (o.standHeight > 0) {
    height = o.standHeight;
  } else {
    height = std::round(height * 1000) / 1000;
    s.notes.push_back("stand height " + num(height) + " m: each leg at " + num(kStandReach) + " of its reach");
  }
  s.standHeight = height;

  // Stand pose by inverse kinematics.
  const int nj = model.numJoints();
  Eigen::VectorXd pose = Eigen::VectorXd::Zero(nj);
  Eigen::VectorXd lower(nj), upper(nj);
  for (int j = 0; j < nj; ++j) {
    lower[j] = model.bodies[j + 1].limits.lower;
    upper[j] = model.bodies[j + 1].limits.upper;
  }
  for (const auto& L : legs) {
    const Vec3 target(0, 0, -height + radius - L.root.z());
    const LegInverseResult r = legInverseFromRoot(L, target);
    if (!r.converged)
      throw InputError(urdfPath, model.frames[L.chain.foot].name,
                       "a stand height the leg reaches (" + num(height) + " m leaves the foot " + num(r.error) +
                           " m short; give --height)");
    for (int i = 0; i < 3; ++i) {
      const int j = L.joint[i];
      pose[j] = r.q[i];
      if (pose[j] < lower[j] - 1e-9 || pose[j] > upper[j] + 1e-9)
        throw InputError(urdfPath, model.bodies[j + 1].jointName,
                         "a stand pose inside the joint limits (" + num(pose[j]) + " rad is outside [" + num(lower[j]) +
                             ", " + num(upper[j]) + "]; give another --height)");
    }
    if (L.flexion(pose[L.joint[2]]) < 0.05)
      throw InputError(urdfPath, model.bodies[L.joint[2] + 1].jointName,
                       "a bent knee at the stand height (flexion " + num(L.flexion(pose[L.joint[2]])) + " rad)");
  }

  // Knee spring: the built-in robot's, scaled (series spring or the leg spring direct-drive knees emulate).
  const double ts = torqueScale(s.mass, reach);
  const double stiffness = 280 * ts;
  const double damping = 6 * ts * std::sqrt(reach / kReferenceReach);
  const double rate = 10 * std::sqrt(kReferenceReach / reach);
  double rest = 0;
  for (const auto& L : legs) rest += L.flexion(pose[L.joint[2]]) / 4;
  rest = std::round(rest * 100) / 100;

  std::ostringstream y;
  const std::string name = std::filesystem::path(urdfPath).filename().string();
  y << "# Robot description of " << name << ", written by `gaittune robot init` from the URDF alone; edit freely.\n"
    << "# `gaittune robot check` on this file stands it for 5 s in simulation. Radians, metres, kilograms.\n"
    << "urdf: " << relativePath(urdfPath, yamlPath) << "  # relative to this file\n"
    << "mass_kg: " << num(s.mass) << "  # from the URDF (for reading: the URDF is what is simulated)\n"
    << "leg_length_m: " << num(reach) << "  # thigh + shank reach of the shortest leg (problem init scales by it)\n\n"
    << "# Feet in leg order lf, rf, lh, rh (found by a name ending in 'foot'; the legs from the geometry):\n";
  y << "feet: [";
  for (int k = 0; k < 4; ++k) y << (k ? ", " : "") << model.frames[legs[k].chain.foot].name;
  y << "]\n";
  y << "foot_radius_m: " << num(radius) << "\n";
  for (const auto& L : legs) {
    const auto role = [&](int i) { return model.bodies[L.joint[i] + 1].jointName + (L.sign[i] > 0 ? " (+)" : " (-)"); };
    y << "#   " << L.corner << ": ab/ad " << role(0) << ", hip " << role(1) << ", knee " << role(2) << ", reach "
      << num(L.reach, 4) << " m, knee bends "
      << ((L.sign[2] * (L.chain.R0[0] * L.chain.R0[1] * L.chain.R0[2] * L.chain.axis[2]).y() < 0) ? "backward"
                                                                                                  : "forward")
      << "\n";
  }
  y << "#   (+)/(-): the joint turns with/against the project's convention (ab/ad +x, hip +y, knee flexion)\n\n";
  y << "# Torso frame above flat ground standing in stand_pose (each foot under its leg).\n"
    << "stand_height: " << num(height) << "\n"
    << "stand_pose:\n";
  for (int j = 0; j < nj; ++j) y << "  " << model.bodies[j + 1].jointName << ": " << num(pose[j]) << "\n";

  // Trot ranges: around the stand pose (the built-in robot's margins, in canonical angles), inside the limits.
  y << "\n# [lo, hi] each joint covers in a trot (test states, verify): the stand pose +- a trot's excursion,\n"
    << "# inside the joint limits.\ntrot_ranges:\n";
  for (int j = 0; j < nj; ++j) {
    double lo = lower[j], hi = upper[j];
    for (const auto& L : legs)
      for (int i = 0; i < 3; ++i)
        if (L.joint[i] == j) {
          static const double kBelow[3] = {0.15, 0.75, 0.2}, kAbove[3] = {0.15, 0.95, 0.9};
          // (the hip's excursion mirrors on a knee that bends forward: its thigh leans the other way)
          const bool mirror = i == 1 && !L.kneeBackward();
          const double below = mirror ? kAbove[i] : kBelow[i], above = mirror ? kBelow[i] : kAbove[i];
          const double a = pose[j] - L.sign[i] * below, b = pose[j] + L.sign[i] * above;
          lo = std::max(lo, std::min(a, b));
          hi = std::min(hi, std::max(a, b));
        }
    y << "  " << model.bodies[j + 1].jointName << ": [" << num(lo, 4) << ", " << num(hi, 4) << "]\n";
  }

  const bool direct = o.knee != "spring";
  y << "\n# Joint PD of the standing controller (robot check, simulate --controller stand): the built-in robot's 300 "
       "and\n"
    << "# 10 scaled like the spring.\nstand_gains:\n"
    << "  kp_nm_per_rad: " << num(300 * ts, 4) << "\n"
    << "  kd_nms_per_rad: " << num(10 * ts * std::sqrt(reach / kReferenceReach), 4) << "\n";
  y << "\n# Knees: "
    << (direct ? "rigid, driven by their motors; the controller emulates the leg spring below"
               : "series elastic: the simulation applies the spring below")
    << ".\nknee_actuation: " << (direct ? "direct" : "spring") << "\n"
    << "# The built-in robot's spring scaled by (m l) / (76 kg * 0.64 m) (stiffness), with damping ~ m l sqrt(g l) "
       "and\n"
    << "# the set-point actuator rate ~ sqrt(g / l). rest_angle_rad is knee FLEXION (> 0 bends the knee the way it\n"
    << "# bends, on every leg); one number or a map knee joint -> flexion.\n"
    << "knee_spring:\n"
    << "  joints: [";
  for (int k = 0; k < 4; ++k) y << (k ? ", " : "") << model.bodies[legs[k].joint[2] + 1].jointName;
  y << "]\n"
    << "  stiffness_nm_per_rad: " << num(stiffness, 4) << "\n"
    << "  damping_nms_per_rad: " << num(damping, 4) << "\n"
    << "  rest_angle_rad: " << num(rest) << "  # the stand pose's flexion\n"
    << "  delta_rate_max_rad_per_s: " << num(rate, 4) << "\n"
    << "  delta_min_rad: -0.6\n"
    << "  delta_max_rad: 0.8\n";
  s.yaml = y.str();
  s.notes.push_back("mass " + num(s.mass, 4) + " kg, leg reach " + num(reach, 4) + " m, knees " +
                    (direct ? "direct drive (emulated spring)" : "series spring"));
  return s;
}

RobotCheckSummary robotCheck(const Model& model, const RobotConfig& config, Controller& stand,
                             const RobotCheckOptions& o) {
  RobotCheckSummary s;
  Simulation sim(model, config);
  const RobotState x0 = startState(sim, {});
  startRun(sim, stand, x0);
  Commands cmd;
  cmd.resize(model, config);
  const int nj = model.numJoints();
  const int steps = static_cast<int>(std::lround(o.duration / sim.dt()));
  const double mg = model.totalMass() * model.gravity.norm();
  const Vec3 p0 = sim.state().basePosition();
  double grf = 0;
  int grfSteps = 0;
  s.minLimitMargin = 1e300;
  bool bodyContact = false;
  for (int k = 0; k < steps; ++k) {
    stand.compute(sim.time(), sim.state(), sim.contacts(), cmd);
    sim.step(cmd);
    const RobotState& x = sim.state();
    if (!x.allFinite()) break;
    bodyContact |= sim.contacts().bodyContact;
    s.velocityLimitSteps += sim.velocityLimited();
    const Vec3 rpy = rollPitchYaw(x.baseOrientation());
    s.maxTiltDeg = std::max(s.maxTiltDeg, std::max(std::abs(rpy[0]), std::abs(rpy[1])) * 180 / M_PI);
    for (int j = 0; j < nj; ++j) {
      const JointLimits& L = model.bodies[j + 1].limits;
      const double m = std::min(x.q[7 + j] - L.lower, L.upper - x.q[7 + j]);
      if (m < s.minLimitMargin) s.minLimitMargin = m, s.minMarginJoint = model.bodies[j + 1].jointName;
      const double t = std::abs(sim.appliedTorques()[j]) / L.effort;
      if (t > s.maxTorqueRatio) s.maxTorqueRatio = t, s.maxTorqueJoint = model.bodies[j + 1].jointName;
    }
    if (k >= steps - static_cast<int>(1.0 / sim.dt())) {
      grf += sim.contacts().totalForce_W().z() / mg;
      ++grfSteps;
    }
  }
  const RobotState& x = sim.state();
  const bool finite = x.allFinite();
  s.drift = finite ? (x.basePosition() - p0).head<2>().norm() : NAN;
  s.heightChange = finite ? x.q[2] - p0.z() : NAN;
  s.grfRatio = grfSteps ? grf / grfSteps : NAN;
  const double h = config.standHeight > 0 ? config.standHeight : p0.z();
  std::string why;
  if (!finite)
    why = "the simulation diverged (NaN)";
  else if (bodyContact)
    why = "a body other than a foot touched the ground";
  else if (s.heightChange < -0.25 * h)
    why = "the torso sank by " + num(-s.heightChange, 3) + " m";
  else if (s.maxTiltDeg > 10)
    why = "the torso tilted by " + num(s.maxTiltDeg, 3) + " deg";
  else if (!(std::abs(s.grfRatio - 1) < 0.05))
    why = "the feet carry " + num(s.grfRatio, 3) + " of the weight";
  else if (s.drift > 0.05)
    why = "the torso drifted " + num(s.drift, 3) + " m";
  s.stands = why.empty();
  s.verdict = s.stands
                  ? "stands: " + num(o.duration, 3) + " s, drift " + num(s.drift * 1000, 3) + " mm, height change " +
                        num(s.heightChange * 1000, 3) + " mm, feet carry " + num(s.grfRatio, 4) + " of m g"
                  : "cannot stand: " + why;
  return s;
}

}  // namespace gaittune::sim
