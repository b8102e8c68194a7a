#include "gaittune/model/robot.hpp"

#include <algorithm>
#include <array>

#include "gaittune/common/error.hpp"

namespace gaittune {

RobotConfig defaultRobotConfig(const Model& model) {
  RobotConfig c;
  c.sourceFile = "";
  c.feet = findFootFrames(model);
  c.standPose = Eigen::VectorXd::Zero(model.numJoints());
  return c;
}

RobotScale robotScale(const Robot& r) { return robotScale(r.model, r.config); }

RobotScale thresholdScale(const Model& model, const RobotConfig& config) {
  return config.legs.size() == 4 ? robotScale(model, config) : RobotScale{};
}

std::string quadrupedFootLabel(int corner) {
  static const std::array<const char*, 4> kRoles = {"lf_foot", "rf_foot", "lh_foot", "rh_foot"};
  return kRoles.at(corner);
}

std::string footLabel(const Model& model, const RobotConfig& config, int k) {
  if (config.legs.size() == 4 && k >= 0 && k < 4) return quadrupedFootLabel(k);
  return model.frames[config.feet[k]].name;
}

RobotScale robotScale(const Model& model, const RobotConfig& c) {
  if (c.legs.size() != 4) throw InputError(c.sourceFile, "feet", "a quadruped to scale to (" + c.legsError + ")");
  RobotScale s;
  s.reach = 1e300;
  for (const auto& L : c.legs) s.reach = std::min(s.reach, L.reach);
  const double h =
      c.standHeight > 0 ? c.standHeight : -c.legs[0].root.z() + kReferenceStandReach * s.reach + c.footRadius;
  s.mass = model.totalMass() / kReferenceMass;
  s.length = s.reach / kReferenceReach;
  s.height = h / kReferenceStandHeight;
  return s;
}

}  // namespace gaittune
