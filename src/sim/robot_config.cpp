#include "gaittune/sim/robot_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "gaittune/common/error.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"

namespace gaittune::sim {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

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

RobotConfig defaultRobotConfig(const Model& model) {
  RobotConfig c;
  c.sourceFile = "";
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f)
    if (endsWith(model.frames[f].name, "foot")) c.feet.push_back(f);
  c.standPose = Eigen::VectorXd::Zero(model.numJoints());
  return c;
}

RobotConfig loadRobotConfig(const std::string& path, const Model& model) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot read the robot's YAML file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("not valid YAML: ") + e.what());
  }
  RobotConfig c = defaultRobotConfig(model);
  c.sourceFile = path;
  if (const YAML::Node feet = root["feet"]) {
    if (!feet.IsSequence()) throw InputError(path, "feet", "a list of foot frame (link) names");
    c.feet.clear();
    for (const auto& f : feet) {
      const std::string name = f.as<std::string>();
      try {
        c.feet.push_back(model.frameIndex(name));
      } catch (const InputError&) {
        throw InputError(path, "feet", "frames of the model (no frame '" + name + "')");
      }
    }
  }
  if (c.feet.empty()) throw InputError(path, "feet", "at least one foot frame (none named *foot in the model)");
  if (root["foot_radius_m"]) {
    c.footRadius = number(root["foot_radius_m"], path, "foot_radius_m", "m");
    if (!(c.footRadius > 0 && c.footRadius < 0.5)) throw InputError(path, "foot_radius_m", "a radius in (0, 0.5) m");
  }
  if (const YAML::Node pose = root["stand_pose"]) {
    if (!pose.IsMap()) throw InputError(path, "stand_pose", "a mapping joint name -> angle (rad)");
    for (const auto& kv : pose) {
      const std::string joint = kv.first.as<std::string>();
      int b = -1;
      try {
        b = model.jointBody(joint);
      } catch (const InputError&) {
        throw InputError(path, "stand_pose." + joint, "a moving joint of the model");
      }
      c.standPose[b - 1] = number(kv.second, path, "stand_pose." + joint, "rad");
    }
  }
  if (const YAML::Node ks = root["knee_spring"]) {
    if (!ks.IsMap()) throw InputError(path, "knee_spring", "a mapping (see models/README.md)");
    const std::string k = "knee_spring.";
    c.spring.stiffness = number(ks["stiffness_nm_per_rad"], path, k + "stiffness_nm_per_rad", "N*m/rad");
    c.spring.damping = number(ks["damping_nms_per_rad"], path, k + "damping_nms_per_rad", "N*m*s/rad");
    c.spring.restAngle = number(ks["rest_angle_rad"], path, k + "rest_angle_rad", "rad");
    c.spring.deltaRateMax = number(ks["delta_rate_max_rad_per_s"], path, k + "delta_rate_max_rad_per_s", "rad/s");
    if (ks["delta_min_rad"]) c.spring.deltaMin = number(ks["delta_min_rad"], path, k + "delta_min_rad", "rad");
    if (ks["delta_max_rad"]) c.spring.deltaMax = number(ks["delta_max_rad"], path, k + "delta_max_rad", "rad");
    if (!(c.spring.stiffness > 0)) throw InputError(path, k + "stiffness_nm_per_rad", "a positive stiffness");
    if (!(c.spring.damping >= 0)) throw InputError(path, k + "damping_nms_per_rad", "a non-negative damping");
    if (!(c.spring.deltaRateMax > 0)) throw InputError(path, k + "delta_rate_max_rad_per_s", "a positive speed");
    if (!(c.spring.deltaMin < c.spring.deltaMax)) throw InputError(path, k + "delta_min_rad", "delta_min < delta_max");
    if (const YAML::Node joints = ks["joints"]) {
      if (!joints.IsSequence()) throw InputError(path, k + "joints", "a list of knee joint names");
      for (const auto& j : joints) {
        const std::string name = j.as<std::string>();
        try {
          c.knees.push_back(model.jointBody(name));
        } catch (const InputError&) {
          throw InputError(path, k + "joints", "moving joints of the model (no joint '" + name + "')");
        }
      }
    } else {
      for (int b = 1; b < model.numBodies(); ++b)
        if (model.bodies[b].jointName.find("knee") != std::string::npos) c.knees.push_back(b);
    }
    if (c.knees.empty()) throw InputError(path, k + "joints", "at least one knee joint (none named *knee*)");
  }
  return c;
}

LoadedRobot loadRobot(const std::string& urdfPath, const std::string& yamlPath) {
  LoadedRobot r;
  r.model = loadUrdf(urdfPath);
  attachUrdfCollisions(r.model, urdfPath, &std::cerr);
  r.config = loadRobotConfig(yamlPath.empty() ? robotConfigPathFor(urdfPath) : yamlPath, r.model);
  return r;
}

}  // namespace gaittune::sim
