// Controllers by name for the command line and the tuner. New controllers add a row to the table in
// src/control/controller_factory.cpp (an explicit table: static self-registration is dropped by the linker
// from a static library).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gaittune/control/command.hpp"
#include "gaittune/control/controller_params.hpp"
#include "gaittune/model/robot_io.hpp"

namespace gaittune {

// Everything a controller may be built from. The referenced objects must outlive the controller.
struct ControllerContext {
  const Model& model;
  const RobotConfig& config;
  double controlRate = 1000;  // Hz
  std::string paramsFile;     // --params (controllers that take a parameter set)
  double speed = 0;           // --speed, commanded forward speed (m/s)
  // --commands: the run's command schedule (control/command.hpp); null: the forward speed alone.
  const CommandSchedule* commands = nullptr;
};

std::vector<std::string> controllerNames();
// Throws InputError("", "--controller", "one of ...") for an unknown name.
std::unique_ptr<Controller> makeController(const std::string& name, const ControllerContext& context);
// The same with a parameter set in memory instead of context.paramsFile (the tuner); controllers that take no
// parameters ignore it.
std::unique_ptr<Controller> makeController(const std::string& name, const ControllerContext& context,
                                           const ControllerParams& params);
// Whether the named controller reads a ControllerParams set (the trot controllers do, stand does not).
bool controllerTakesParams(const std::string& name);

}  // namespace gaittune
