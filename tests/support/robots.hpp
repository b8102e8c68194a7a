// The robots the tests run, each loaded once per test process: the built-in quadruped (models/quadruped.urdf with
// its robot YAML) and the second quadruped (models/quadruped_b.yaml, 30 kg on 0.5 m legs).
#pragma once

#include <string>

#include "gaittune/io/robot_file.hpp"

namespace gaittune::testing {

inline const Robot& builtinRobot() {
  static const Robot r = io::loadRobot(std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.urdf");
  return r;
}

inline const Robot& secondRobot() {
  static const Robot r = io::loadRobotYaml(std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped_b.yaml");
  return r;
}

}  // namespace gaittune::testing
