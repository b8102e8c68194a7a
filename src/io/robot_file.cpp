#include "gaittune/io/robot_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/model/foot_contact.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"

namespace gaittune::io {

namespace {

double number(const YAML::Node& node, const std::string& file, const std::string& field, const std::string& unit) {
  if (!node) throw InputError(file, field, "a number (" + unit + "): the field is missing");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) throw YAML::Exception(YAML::Mark(), "not finite");
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(file, field, "a finite number (" + unit + ")");
  }
}

}  // namespace

std::string robotConfigPathFor(const std::string& urdfPath) {
  return std::filesystem::path(urdfPath).replace_extension(".yaml").string();
}

namespace {

// The legs (a quadruped) from the feet and the geometry; feet reordered lf, rf, lh, rh. Non-quadrupeds keep their
// feet and carry the reason in legsError.
void describe(RobotConfig& c, const Model& model, const std::string& path) {
  if (c.feet.size() != 4) {
    c.legsError = path + ": feet: four feet for a quadruped's trot (found " + std::to_string(c.feet.size()) + ")";
    return;
  }
  LegDetectOptions o;
  o.sourceFile = path;
  o.standPose = &c.standPose;
  try {
    const auto legs = describeLegs(model, c.feet, o);
    c.legs.assign(legs.begin(), legs.end());
    for (int k = 0; k < 4; ++k) c.feet[k] = c.legs[k].chain.foot;
  } catch (const InputError& e) {
    c.legsError = e.what();
  }
}

// foot_centres_m: foot frame -> the contact sphere's centre in it (m). Each such foot becomes the contact frame at
// that centre (model/foot_contact.hpp), which every user of config.feet then sees.
void readFootCentres(const YAML::Node& node, const std::string& path, Model& model, RobotConfig& c) {
  if (!node) return;
  if (!node.IsMap()) throw InputError(path, "foot_centres_m", "a mapping foot frame -> [x, y, z] (m)");
  for (const auto& kv : node) {
    std::string name;
    try {
      name = kv.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError(path, "foot_centres_m", "foot frame names as keys");
    }
    const std::string field = "foot_centres_m." + name;
    auto foot = std::find_if(c.feet.begin(), c.feet.end(), [&](int f) { return model.frames[f].name == name; });
    if (foot == c.feet.end()) throw InputError(path, field, "one of the feet (" + name + " is not a foot)");
    if (!kv.second.IsSequence() || kv.second.size() != 3) throw InputError(path, field, "[x, y, z] in metres");
    Vec3 centre;
    for (int i = 0; i < 3; ++i) centre[i] = number(kv.second[i], path, field, "m");
    if (!(centre.norm() < 1)) throw InputError(path, field, "a centre within 1 m of the foot frame");
    *foot = addContactFrame(model, *foot, centre);
  }
}

}  // namespace

namespace {

std::string text(const YAML::Node& n, const std::string& path, const std::string& field) {
  try {
    return n.as<std::string>();
  } catch (const YAML::Exception&) {
    throw InputError(path, field, "a name (text)");
  }
}

// The file as a YAML mapping whose every key is a field this loader knows (a misspelt field is not ignored).
YAML::Node readRoot(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "",
                     "cannot read the robot's YAML file (write one with: gaittune robot init URDF -o " + path + ")");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw InputError(path, "", "a mapping of robot fields (see models/README.md)");
  static const char* kKeys[] = {"urdf",           "mass_kg",       "leg_length_m",   "feet",
                                "foot_centres_m", "foot_radius_m", "stand_height",   "stand_pose",
                                "stand_gains",    "trot_ranges",   "knee_actuation", "knee_spring"};
  for (const auto& kv : root) {
    std::string key;
    try {
      key = kv.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError(path, "", "text keys");
    }
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      std::string list;
      for (const char* k : kKeys) list += (list.empty() ? "" : ", ") + std::string(k);
      throw InputError(path, key, "a known field (" + list + ")");
    }
  }
  return root;
}

// feet (default: the frames whose name ends in "foot"), foot_centres_m, foot_radius_m.
void readFeet(const YAML::Node& root, const std::string& path, Model& model, RobotConfig& c) {
  if (const YAML::Node feet = root["feet"]) {
    if (!feet.IsSequence()) throw InputError(path, "feet", "a list of foot frame (link) names");
    c.feet.clear();
    for (const auto& f : feet) {
      const std::string name = text(f, path, "feet");
      try {
        c.feet.push_back(model.frameIndex(name));
      } catch (const InputError&) {
        throw InputError(path, "feet", "frames of the model (no frame '" + name + "')");
      }
    }
  }
  if (c.feet.empty())
    throw InputError(path, "feet", "at least one foot frame (none in the YAML, and no frame name ends in 'foot')");
  readFootCentres(root["foot_centres_m"], path, model, c);
  if (root["foot_radius_m"]) {
    c.footRadius = number(root["foot_radius_m"], path, "foot_radius_m", "m");
    if (!(c.footRadius > 0 && c.footRadius < 0.5)) throw InputError(path, "foot_radius_m", "a radius in (0, 0.5) m");
  }
}

// stand_height, stand_pose and stand_gains.
void readStand(const YAML::Node& root, const std::string& path, const Model& model, RobotConfig& c) {
  if (root["stand_height"]) {
    c.standHeight = number(root["stand_height"], path, "stand_height", "m");
    if (!(c.standHeight > 0 && c.standHeight < 5)) throw InputError(path, "stand_height", "a height in (0, 5) m");
  }
  if (const YAML::Node pose = root["stand_pose"]) {
    if (!pose.IsMap()) throw InputError(path, "stand_pose", "a mapping joint name -> angle (rad)");
    for (const auto& kv : pose) {
      const std::string joint = text(kv.first, path, "stand_pose");
      int b = -1;
      try {
        b = model.jointBody(joint);
      } catch (const InputError&) {
        throw InputError(path, "stand_pose." + joint, "a moving joint of the model");
      }
      c.standPose[b - 1] = number(kv.second, path, "stand_pose." + joint, "rad");
    }
  }
  if (const YAML::Node sg = root["stand_gains"]) {
    if (!sg.IsMap()) throw InputError(path, "stand_gains", "a mapping with kp_nm_per_rad and kd_nms_per_rad");
    c.standKp = number(sg["kp_nm_per_rad"], path, "stand_gains.kp_nm_per_rad", "N*m/rad");
    c.standKd = number(sg["kd_nms_per_rad"], path, "stand_gains.kd_nms_per_rad", "N*m*s/rad");
    if (!(c.standKp > 0)) throw InputError(path, "stand_gains.kp_nm_per_rad", "a positive gain");
    if (!(c.standKd >= 0)) throw InputError(path, "stand_gains.kd_nms_per_rad", "a non-negative gain");
  }
}

void readKneeActuation(const YAML::Node& root, const std::string& path, RobotConfig& c) {
  if (const YAML::Node act = root["knee_actuation"]) {
    const std::string a = text(act, path, "knee_actuation");
    if (a == "spring")
      c.kneeActuation = KneeActuation::Spring;
    else if (a == "direct")
      c.kneeActuation = KneeActuation::Direct;
    else
      throw InputError(path, "knee_actuation", "spring or direct (got '" + a + "')");
  }
}

// knee_spring's numbers (everything but the joints and the rest flexion).
void readSpringNumbers(const YAML::Node& ks, const std::string& path, RobotConfig& c) {
  const std::string k = "knee_spring.";
  c.spring.stiffness = number(ks["stiffness_nm_per_rad"], path, k + "stiffness_nm_per_rad", "N*m/rad");
  c.spring.damping = number(ks["damping_nms_per_rad"], path, k + "damping_nms_per_rad", "N*m*s/rad");
  c.spring.deltaRateMax = number(ks["delta_rate_max_rad_per_s"], path, k + "delta_rate_max_rad_per_s", "rad/s");
  if (ks["delta_min_rad"]) c.spring.deltaMin = number(ks["delta_min_rad"], path, k + "delta_min_rad", "rad");
  if (ks["delta_max_rad"]) c.spring.deltaMax = number(ks["delta_max_rad"], path, k + "delta_max_rad", "rad");
  if (!(c.spring.stiffness > 0)) throw InputError(path, k + "stiffness_nm_per_rad", "a positive stiffness");
  if (!(c.spring.damping >= 0)) throw InputError(path, k + "damping_nms_per_rad", "a non-negative damping");
  if (!(c.spring.deltaRateMax > 0)) throw InputError(path, k + "delta_rate_max_rad_per_s", "a positive speed");
  if (!(c.spring.deltaMin < c.spring.deltaMax)) throw InputError(path, k + "delta_min_rad", "delta_min < delta_max");
}

// The spring-loaded knees: as listed, else the legs' knees; each with its flexion coordinate (from the leg
// description, else the joint itself: sign +1, straight at 0).
void readSpringKnees(const YAML::Node& ks, const std::string& path, const Model& model, RobotConfig& c) {
  const std::string k = "knee_spring.";
  if (const YAML::Node joints = ks["joints"]) {
    if (!joints.IsSequence()) throw InputError(path, k + "joints", "a list of knee joint names");
    for (const auto& j : joints) {
      const std::string name = text(j, path, k + "joints");
      try {
        c.knees.push_back(model.jointBody(name));
      } catch (const InputError&) {
        throw InputError(path, k + "joints", "moving joints of the model (no joint '" + name + "')");
      }
    }
  } else if (!c.legs.empty()) {
    for (const auto& leg : c.legs) c.knees.push_back(leg.chain.body[2]);
  } else {
    throw InputError(
        path, k + "joints",
        "the knee joints (list them: the robot is not a quadruped the legs can be found on: " + c.legsError + ")");
  }
  if (c.knees.empty()) throw InputError(path, k + "joints", "at least one knee joint");
  const int nk = static_cast<int>(c.knees.size());
  c.kneeSign.assign(nk, 1.0);
  c.kneeStraight.assign(nk, 0.0);
  for (int i = 0; i < nk; ++i)
    for (const auto& leg : c.legs)
      if (leg.chain.body[2] == c.knees[i]) {
        c.kneeSign[i] = leg.sign[2];
        c.kneeStraight[i] = leg.kneeStraight;
      }
}

// rest_angle_rad: one flexion for every knee or one per knee, each within its knee's range (a rest flexion outside
// it would drive the knee into its stop).
void readSpringRest(const YAML::Node& ks, const std::string& path, const Model& model, RobotConfig& c) {
  const std::string k = "knee_spring.";
  const int nk = static_cast<int>(c.knees.size());
  const YAML::Node rest = ks["rest_angle_rad"];
  c.kneeRest.assign(nk, 0.0);
  if (rest && rest.IsMap()) {
    for (int i = 0; i < nk; ++i) {
      const std::string& jn = model.bodies[c.knees[i]].jointName;
      c.kneeRest[i] = number(rest[jn], path, k + "rest_angle_rad." + jn, "rad of flexion");
    }
    c.spring.restAngle = c.kneeRest[0];
  } else {
    c.spring.restAngle = number(rest, path, k + "rest_angle_rad", "rad of knee flexion (or a map knee -> rad)");
    c.kneeRest.assign(nk, c.spring.restAngle);
  }
  for (int i = 0; i < nk; ++i) {
    const Body& b = model.bodies[c.knees[i]];
    if (!(b.limits.lower > -1e299 && b.limits.upper < 1e299)) continue;
    const double f1 = c.kneeFlexion(i, b.limits.lower), f2 = c.kneeFlexion(i, b.limits.upper);
    const double lo = std::min(f1, f2), hi = std::max(f1, f2);
    if (c.kneeRest[i] < lo || c.kneeRest[i] > hi)
      throw InputError(path, k + "rest_angle_rad",
                       "a knee flexion (rad, > 0 bends the knee the way it bends) within " + b.jointName +
                           "'s range [" + std::to_string(lo) + ", " + std::to_string(hi) + "] of flexion (got " +
                           std::to_string(c.kneeRest[i]) + ")");
  }
}

// knee_spring: required as a whole for direct-drive knees (the controller emulates it), optional otherwise.
void readKneeSpring(const YAML::Node& root, const std::string& path, const Model& model, RobotConfig& c) {
  if (const YAML::Node ks = root["knee_spring"]) {
    if (!ks.IsMap()) throw InputError(path, "knee_spring", "a mapping (see models/README.md)");
    readSpringNumbers(ks, path, c);
    readSpringKnees(ks, path, model, c);
    readSpringRest(ks, path, model, c);
  } else if (c.kneeActuation == KneeActuation::Direct && !c.legs.empty()) {
    throw InputError(path, "knee_spring",
                     "the leg spring the direct-drive knees emulate (stiffness_nm_per_rad, damping_nms_per_rad, "
                     "rest_angle_rad, delta_rate_max_rad_per_s)");
  }
}

}  // namespace

RobotConfig loadRobotConfig(const std::string& path, Model& model) {
  const YAML::Node root = readRoot(path);
  RobotConfig c = defaultRobotConfig(model);
  c.sourceFile = path;
  readFeet(root, path, model, c);
  readStand(root, path, model, c);
  describe(c, model, path);
  trimCollidersAtFeet(model, c.feet, c.footRadius);
  readKneeActuation(root, path, c);
  readKneeSpring(root, path, model, c);
  return c;
}

Robot loadRobot(const std::string& urdfPath, const std::string& yamlPath) {
  Robot r;
  r.model = loadUrdf(urdfPath);
  attachUrdfCollisions(r.model, urdfPath, &std::cerr);
  r.config = loadRobotConfig(yamlPath.empty() ? robotConfigPathFor(urdfPath) : yamlPath, r.model);
  r.config.urdfFile = urdfPath;
  return r;
}

std::string urdfOfRobotYaml(const std::string& yamlPath) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yamlPath);
  } catch (const YAML::BadFile&) {
    throw InputError(yamlPath, "", "cannot read the robot's YAML file (gaittune robot init URDF writes one)");
  } catch (const YAML::Exception& e) {
    throw InputError(yamlPath, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap() || !root["urdf"])
    throw InputError(yamlPath, "urdf", "the path of the robot's URDF, relative to this file");
  std::string rel;
  try {
    rel = root["urdf"].as<std::string>();
  } catch (const YAML::Exception&) {
    throw InputError(yamlPath, "urdf", "a path (text)");
  }
  const auto p = std::filesystem::path(rel).is_absolute() ? std::filesystem::path(rel)
                                                          : std::filesystem::path(yamlPath).parent_path() / rel;
  const std::string urdf = p.lexically_normal().string();
  if (!io::isFile(urdf))
    throw InputError(yamlPath, "urdf",
                     "an existing URDF file, relative to this file (" + urdf + ": " + io::whyNotAFile(urdf) + ")");
  return urdf;
}

Robot loadRobotYaml(const std::string& yamlPath) { return loadRobot(urdfOfRobotYaml(yamlPath), yamlPath); }

}  // namespace gaittune::io
