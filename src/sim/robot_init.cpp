#include "gaittune/sim/robot_init.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/model/foot_contact.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "gaittune/sim/simulation.hpp"
#include "gaittune/sim/srdf.hpp"
#include "gaittune/sim/stand_pose.hpp"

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

std::string relativePath(const std::string& target, const std::string& fromFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(fs::path(fromFile)).parent_path();
  return fs::absolute(fs::path(target)).lexically_normal().lexically_relative(dir.lexically_normal()).generic_string();
}

const char* kCorners[] = {"lf", "rf", "lh", "rh"};

// A foot: the frame that ends its leg, the contact sphere's centre in it, and the contact frame at that centre.
struct Foot {
  int end = -1, contact = -1;
  Vec3 centre = Vec3::Zero();
};

std::vector<int> legEnds(const Model& model, const std::string& urdfPath, const RobotInitOptions& o) {
  std::vector<int> ends;
  if (o.feet.empty()) {
    ends = findLegEnds(model);
  } else {
    for (const auto& n : o.feet) {
      int idx = -1;
      for (int f = 0; f < static_cast<int>(model.frames.size()); ++f)
        if (model.frames[f].name == n) idx = f;
      if (idx < 0) throw InputError(urdfPath, "--feet '" + n + "'", "a link (frame) of the URDF");
      ends.push_back(idx);
    }
  }
  if (ends.empty())
    throw InputError(urdfPath, "feet",
                     "four foot links (none found: no link name ends in 'foot' and no link ends a leg three joints "
                     "below the torso; name them with --feet A,B,C,D)");
  return ends;
}

// Each leg end's contact sphere from its geometry (--foot-radius where none), as a contact frame of the model.
std::vector<Foot> footContacts(Model& model, const std::vector<int>& ends, const std::string& urdfPath,
                               const RobotInitOptions& o, RobotInitSummary& s) {
  std::vector<Foot> feet;
  double radius = 0;
  bool differ = false, ignored = false;
  std::string fromGeometry;
  for (int e : ends) {
    const FootSphere sphere = footSphere(model, e);
    double r = sphere.radius;
    if (r <= 0) {
      if (model.frames[e].position().norm() < 1e-9)  // a last link's frame sits at its knee: no foot to put r at
        throw InputError(urdfPath, "feet",
                         "four foot links (none found: no link name ends in 'foot', and the legs' last link " +
                             model.frames[e].name +
                             " carries no sphere, capsule, cylinder or mesh at its end; name them with --feet "
                             "A,B,C,D)");
      if (o.footRadius <= 0)
        throw InputError(urdfPath, model.frames[e].name,
                         "a foot's contact geometry: a <collision> sphere at the foot (or at the end of its link), a "
                         "capsule or cylinder ending there, or a mesh on disk (none: give --foot-radius R)");
      r = o.footRadius;
    } else {
      ignored |= o.footRadius > 0;
      if (fromGeometry.find(sphere.from) == std::string::npos)
        fromGeometry += (fromGeometry.empty() ? "" : ", ") + sphere.from;
    }
    differ |= radius > 0 && std::abs(r - radius) > 1e-9;
    radius = std::max(radius, r);
    feet.push_back({e, addContactFrame(model, e, sphere.centre), sphere.centre});
  }
  s.footRadius = radius;
  if (differ) s.warnings.push_back("the feet's spheres differ in radius; every foot gets the largest");
  if (ignored) s.notes.push_back("--foot-radius applies only to feet whose geometry gives no sphere");
  if (!fromGeometry.empty())
    s.notes.push_back("foot radius " + num(radius) + " m and contact points from the feet's geometry (" + fromGeometry +
                      ")");
  return feet;
}

std::string kneeSideText(const LegDescription& L, const std::string& srdfPose) {
  std::string side = L.kneeBackward() ? "backward" : "forward";
  switch (L.kneeSideFrom) {
    case KneeSideFrom::Pose:
      return side + " (the SRDF pose " + srdfPose + ")";
    case KneeSideFrom::Given:
      return side + " (--knees)";
    case KneeSideFrom::Limits:
      return side + " (its limits)";
    case KneeSideFrom::Guess:
      break;
  }
  return side + " (A GUESS: its limits leave room both ways; set it with --knees or an SRDF pose)";
}

// The SRDF's pose as joint angles of the model (joints it leaves out at 0).
Eigen::VectorXd srdfStandPose(const Model& model, const SrdfPose& p, const std::string& srdfPath) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.numJoints());
  for (const auto& [joint, value] : p.joints) {
    int b = -1;
    for (int i = 1; i < model.numBodies(); ++i)
      if (model.bodies[i].jointName == joint) b = i;
    if (b < 0) throw InputError(srdfPath, "group_state " + p.name + ", joint " + joint, "a moving joint of the URDF");
    q[b - 1] = value;
  }
  return q;
}

// Torso height of a pose: each leg's foot sphere on the ground with the torso level; the lowest foot decides.
double heightOfPose(const std::vector<LegDescription>& legs, const Eigen::VectorXd& q, double radius, double* spread) {
  double hi = -1e300, lo = 1e300;
  for (const auto& L : legs) {
    const Vec3 p = L.chain.abadOrigin + legFootPosition(L.chain, Vec3(q[L.joint[0]], q[L.joint[1]], q[L.joint[2]]));
    hi = std::max(hi, -p.z() + radius);
    lo = std::min(lo, -p.z() + radius);
  }
  *spread = hi - lo;
  return hi;
}

// Stand height and pose: the SRDF's pose, a given height, or the height chosen from the limits.
double chooseStand(const Model& model, const std::vector<LegDescription>& legs, const std::string& urdfPath,
                   const RobotInitOptions& o, const Eigen::VectorXd* srdfPose, RobotInitSummary& s,
                   Eigen::VectorXd& pose) {
  const double radius = s.footRadius;
  if (srdfPose) {
    pose = *srdfPose;
    double spread = 0;
    const double h = heightOfPose(legs, pose, radius, &spread);
    s.notes.push_back("stand pose '" + o.pose + "' from " + o.srdf + ": stand height " + num(h, 4) + " m");
    if (spread > 2e-3)
      s.warnings.push_back("in the SRDF pose the feet differ in height by " + num(spread * 1000, 3) +
                           " mm: the lowest stands on the ground, the others hang");
    return h;
  }
  double h = o.standHeight;
  if (h <= 0) {
    const StandChoice c = chooseStandHeight(model, legs, radius, urdfPath);
    h = c.height;
    std::string flex;
    for (int k = 0; k < 4; ++k) flex += (k ? ", " : "") + num(c.eval.flexion[k], 3);
    s.notes.push_back("stand height " + num(h) + " m: knee flexion " + flex + " rad (aiming at the middle of each " +
                      "knee's range), " +
                      (c.found ? "every joint " + num(kStandMargin) + " rad or more from its limits and below " +
                                     num(kStandTorqueFraction) + " of its effort limit"
                               : "the most any height leaves of the limits"));
  }
  double miss = 0;
  if (!standPoseAt(model, legs, h, radius, pose, nullptr, &miss))
    throw InputError(urdfPath, "--height",
                     "a stand height the legs reach (" + num(h) + " m leaves a foot " + num(miss, 3) + " m short)");
  for (const auto& L : legs)
    for (int i = 0; i < 3; ++i) {
      const int j = L.joint[i];
      const JointLimits& lim = model.bodies[j + 1].limits;
      if (pose[j] < lim.lower - 1e-9 || pose[j] > lim.upper + 1e-9)
        throw InputError(urdfPath, model.bodies[j + 1].jointName,
                         "a stand pose inside the joint limits (" + num(pose[j]) + " rad is outside [" +
                             num(lim.lower) + ", " + num(lim.upper) + "]; give another --height)");
    }
  return h;
}

// Warnings about a stand pose: joints near their limits, torques near their effort limits, straight knees.
void standWarnings(const Model& model, const std::vector<LegDescription>& legs, const StandEvaluation& e,
                   RobotInitSummary& s) {
  for (int j = 0; j < model.numJoints(); ++j) {
    const Body& b = model.bodies[j + 1];
    if (e.margin[j] < kStandMargin)
      s.warnings.push_back(b.jointName + " stands " + num(e.margin[j], 3) + " rad from its limit (less than " +
                           num(kStandMargin) + ")");
    if (b.limits.effort < 1e299 && std::abs(e.torque[j]) > kStandTorqueFraction * b.limits.effort)
      s.warnings.push_back(b.jointName + " needs " + num(std::abs(e.torque[j]), 3) + " N*m standing, " +
                           num(std::abs(e.torque[j]) / b.limits.effort, 3) + " of its " + num(b.limits.effort, 4) +
                           " N*m limit");
  }
  for (int k = 0; k < 4; ++k)
    if (e.flexion[k] < 0.05)
      throw InputError(model.sourceFile, model.bodies[legs[k].joint[2] + 1].jointName,
                       "a bent knee at the stand height (flexion " + num(e.flexion[k]) + " rad)");
}

// Trot ranges: around the stand pose (the built-in robot's margins, in canonical angles), inside the limits.
std::string trotRangesYaml(const Model& model, const std::vector<LegDescription>& legs, const Eigen::VectorXd& pose) {
  std::ostringstream y;
  y << "\n# [lo, hi] each joint covers in a trot (test states, verify): the stand pose +- a trot's excursion,\n"
    << "# inside the joint limits.\ntrot_ranges:\n";
  for (int j = 0; j < model.numJoints(); ++j) {
    double lo = model.bodies[j + 1].limits.lower, hi = model.bodies[j + 1].limits.upper;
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
  return y.str();
}

// Stand gains and the knee spring: the built-in robot's, scaled (series spring or the leg spring direct-drive knees
// emulate).
std::string kneeYaml(const Model& model, const std::vector<LegDescription>& legs, const Eigen::VectorXd& pose,
                     const RobotInitOptions& o, const RobotInitSummary& s) {
  const double reach = s.reach;
  const double ts = torqueScale(s.mass, reach);
  const double stiffness = 280 * ts;
  const double damping = 6 * ts * std::sqrt(reach / kReferenceReach);
  const double rate = 10 * std::sqrt(kReferenceReach / reach);
  double rest = 0;
  for (const auto& L : legs) rest += L.flexion(pose[L.joint[2]]) / 4;
  rest = std::round(rest * 100) / 100;
  const bool direct = o.knee != "spring";
  std::ostringstream y;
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
  return y.str();
}

// The robot YAML's text.
std::string robotYaml(const Model& model, const std::vector<LegDescription>& legs, const std::vector<Foot>& feet,
                      const std::string& urdfPath, const std::string& yamlPath, const RobotInitOptions& o,
                      const std::string& srdfPose, const StandEvaluation& e, const RobotInitSummary& s) {
  const int nj = model.numJoints();
  const Eigen::VectorXd& pose = e.pose;
  const double reach = s.reach, radius = s.footRadius;
  auto footOf = [&](const LegDescription& L) {
    return *std::find_if(feet.begin(), feet.end(), [&](const Foot& f) { return f.contact == L.chain.foot; });
  };
  std::ostringstream y;
  const std::string name = std::filesystem::path(urdfPath).filename().string();
  y << "# Robot description of " << name << ", written by `gaittune robot init` from the URDF alone; edit freely.\n"
    << "# `gaittune robot check` on this file stands it for 5 s in simulation. Radians, metres, kilograms.\n"
    << "urdf: " << relativePath(urdfPath, yamlPath) << "  # relative to this file\n"
    << "mass_kg: " << num(s.mass) << "  # from the URDF (for reading: the URDF is what is simulated)\n"
    << "leg_length_m: " << num(reach) << "  # thigh + shank reach of the shortest leg (problem init scales by it)\n\n"
    << "# Feet in leg order lf, rf, lh, rh: the link each contact sphere is fixed to (the legs from the geometry).\n";
  y << "feet: [";
  for (int k = 0; k < 4; ++k) y << (k ? ", " : "") << model.frames[footOf(legs[k]).end].name;
  y << "]\n";
  bool offset = false;
  for (const Foot& f : feet) offset |= f.centre.norm() > 0;
  if (offset) {
    y << "# The contact sphere's centre in each foot link's frame (from its collision geometry): the controller's\n"
      << "# foot point, with the sole foot_radius_m below it.\nfoot_centres_m:\n";
    for (const auto& L : legs) {
      const Foot f = footOf(L);
      if (f.centre.norm() > 0)
        y << "  " << model.frames[f.end].name << ": [" << num(f.centre.x()) << ", " << num(f.centre.y()) << ", "
          << num(f.centre.z()) << "]\n";
    }
  }
  y << "foot_radius_m: " << num(radius) << "\n";
  for (const auto& L : legs) {
    const auto role = [&](int i) { return model.bodies[L.joint[i] + 1].jointName + (L.sign[i] > 0 ? " (+)" : " (-)"); };
    y << "#   " << L.corner << ": ab/ad " << role(0) << ", hip " << role(1) << ", knee " << role(2) << ", reach "
      << num(L.reach, 4) << " m, knee bends " << kneeSideText(L, srdfPose) << "\n";
  }
  y << "#   (+)/(-): the joint turns with/against the project's convention (ab/ad +x, hip +y, knee flexion)\n\n";
  y << "# Torso frame above flat ground standing in stand_pose (each foot under its leg). Standing there, the joint\n"
    << "# closest to a limit is " << model.bodies[e.minMarginJoint + 1].jointName << " (" << num(e.minMargin, 3)
    << " rad) and the largest torque " << num(std::abs(e.torque[e.maxTorqueJoint < 0 ? 0 : e.maxTorqueJoint]), 3)
    << " N*m (" << num(e.maxTorqueFraction, 3) << " of its limit";
  if (e.maxTorqueJoint >= 0) y << ", " << model.bodies[e.maxTorqueJoint + 1].jointName;
  y << ").\nstand_height: " << num(s.standHeight) << "\nstand_pose:\n";
  for (int j = 0; j < nj; ++j) y << "  " << model.bodies[j + 1].jointName << ": " << num(pose[j]) << "\n";
  y << trotRangesYaml(model, legs, pose);
  y << kneeYaml(model, legs, pose, o, s);
  return y.str();
}

}  // namespace

std::array<int, 4> parseKneeSides(const std::string& text) {
  std::array<int, 4> out{};
  const std::string expected = "corner:side pairs separated by commas, corners lf rf lh rh, sides back or forward";
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t comma = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, comma - pos);
    pos = comma + 1;
    const size_t colon = item.find(':');
    const std::string corner = item.substr(0, colon), side = colon == std::string::npos ? "" : item.substr(colon + 1);
    int k = -1;
    for (int i = 0; i < 4; ++i)
      if (corner == kCorners[i]) k = i;
    if (k < 0 || (side != "back" && side != "forward") || out[k] != 0)
      throw InputError("", "--knees", expected + ", each corner once (got '" + item + "')");
    out[k] = side == "back" ? 1 : -1;
  }
  return out;
}

RobotInitSummary robotInit(const std::string& urdfPath, const std::string& yamlPath, const RobotInitOptions& o) {
  Model model = loadUrdf(urdfPath);
  attachUrdfCollisions(model, urdfPath);
  RobotInitSummary s;
  s.mass = model.totalMass();
  const std::vector<Foot> feet = footContacts(model, legEnds(model, urdfPath, o), urdfPath, o, s);

  std::optional<SrdfPose> srdf;
  Eigen::VectorXd srdfQ;
  LegDetectOptions lo;
  lo.sourceFile = urdfPath;
  lo.kneeBackward = o.knees;
  if (!o.srdf.empty()) {
    srdf = readSrdfPose(o.srdf, o.pose);
    srdfQ = srdfStandPose(model, *srdf, o.srdf);
    lo.standPose = &srdfQ;
  }
  std::vector<int> contacts;
  for (const Foot& f : feet) contacts.push_back(f.contact);
  const auto legArray = describeLegs(model, contacts, lo);
  const std::vector<LegDescription> legs(legArray.begin(), legArray.end());
  for (int k = 0; k < 4 && srdf; ++k)
    if (o.knees[k] != 0 && o.knees[k] != (legs[k].kneeBackward() ? 1 : -1))
      throw InputError(o.srdf, "--knees " + legs[k].corner,
                       "a knee side the SRDF pose agrees with (the pose bends it the other way)");
  for (const auto& line : trimCollidersAtFeet(model, contacts, s.footRadius)) s.notes.push_back(line);
  for (const auto& L : legs)
    if (L.kneeSideFrom == KneeSideFrom::Guess)
      s.warnings.push_back("knee " + model.bodies[L.chain.body[2]].jointName + " (" + L.corner +
                           "): its limits do not tell which way it bends; guessed " +
                           (L.kneeBackward() ? "backward" : "forward") + " (set it with --knees or --srdf)");
  for (const auto& line : placeholderLimits(model, legs)) s.warnings.push_back(line);

  double reach = 1e300;
  for (const auto& L : legs) reach = std::min(reach, L.reach);
  s.reach = reach;
  Eigen::VectorXd pose;
  RobotInitOptions named = o;
  if (srdf) named.pose = srdf->name;
  const double height = chooseStand(model, legs, urdfPath, named, srdf ? &srdfQ : nullptr, s, pose);
  s.standHeight = height;
  const StandEvaluation eval = evaluateStand(model, legs, pose);
  standWarnings(model, legs, eval, s);
  s.yaml = robotYaml(model, legs, feet, urdfPath, yamlPath, o, srdf ? srdf->name : "", eval, s);
  s.notes.push_back("mass " + num(s.mass, 4) + " kg, leg reach " + num(reach, 4) + " m, knees " +
                    (o.knee != "spring" ? "direct drive (emulated spring)" : "series spring"));
  return s;
}

namespace {

// What the run left of the limits: margins and torques per joint, and the warnings they call for.
void limitWarnings(const Model& model, const RobotConfig& config, RobotCheckSummary& s) {
  for (const JointCheck& j : s.joints) {
    const double m = std::min(j.marginLower, j.marginUpper);
    if (m < kStandMargin)
      s.warnings.push_back(j.name + " came " + num(m, 3) + " rad from its " +
                           (j.marginLower < j.marginUpper ? "lower" : "upper") + " limit (less than " +
                           num(kStandMargin) + ": little room to extend or fold from the stand)");
    if (j.effort < 1e299 && std::abs(j.torque) > kStandTorqueFraction * j.effort)
      s.warnings.push_back(j.name + " holds " + num(std::abs(j.torque), 3) + " N*m standing, " +
                           num(std::abs(j.torque) / j.effort, 3) + " of its " + num(j.effort, 4) + " N*m limit");
  }
  if (config.legs.size() == 4)
    for (const auto& line : placeholderLimits(model, config.legs)) s.warnings.push_back(line);
}

}  // namespace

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
  const int lastSecond = std::min(steps, static_cast<int>(std::lround(1.0 / sim.dt())));
  const double mg = model.totalMass() * model.gravity.norm();
  const Vec3 p0 = sim.state().basePosition();
  double grf = 0;
  int grfSteps = 0;
  s.minLimitMargin = 1e300;
  s.joints.resize(nj);
  for (int j = 0; j < nj; ++j) {
    const JointLimits& L = model.bodies[j + 1].limits;
    s.joints[j] = {model.bodies[j + 1].jointName, L.lower, L.upper, L.effort, 1e300, 1e300, 0};
  }
  bool bodyContact = false;
  for (int k = 0; k < steps; ++k) {
    stand.compute(sim.time(), sim.state(), sim.contacts(), cmd);
    sim.step(cmd);
    const RobotState& x = sim.state();
    if (!x.allFinite()) break;
    if (sim.contacts().bodyContact && !bodyContact && sim.contacts().touchBody >= 0)
      s.touchedBody = model.bodies[sim.contacts().touchBody].name;
    bodyContact |= sim.contacts().bodyContact;
    s.velocityLimitSteps += sim.velocityLimited();
    const Vec3 rpy = rollPitchYaw(x.baseOrientation());
    s.maxTiltDeg = std::max(s.maxTiltDeg, std::max(std::abs(rpy[0]), std::abs(rpy[1])) * 180 / M_PI);
    const bool last = k >= steps - lastSecond;
    for (int j = 0; j < nj; ++j) {
      JointCheck& J = s.joints[j];
      const double q = x.q[7 + j];
      J.marginLower = std::min(J.marginLower, q - J.lower);
      J.marginUpper = std::min(J.marginUpper, J.upper - q);
      const double m = std::min(J.marginLower, J.marginUpper);
      if (m < s.minLimitMargin) s.minLimitMargin = m, s.minMarginJoint = J.name;
      const double t = std::abs(sim.appliedTorques()[j]) / J.effort;
      if (t > s.maxTorqueRatio) s.maxTorqueRatio = t, s.maxTorqueJoint = J.name;
      if (last) J.torque += sim.appliedTorques()[j] / lastSecond;
    }
    if (last) {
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
    why = s.touchedBody.empty() ? "a body other than a foot touched the ground"
                                : "a body other than a foot touched the ground: " + s.touchedBody;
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
  limitWarnings(model, config, s);
  return s;
}

}  // namespace gaittune::sim
