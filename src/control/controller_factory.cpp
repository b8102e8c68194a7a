#include "gaittune/control/controller_factory.hpp"

#include <functional>
#include <utility>

#include "gaittune/common/error.hpp"
#include "gaittune/control/stand_controller.hpp"
#include "gaittune/control/trot_controller.hpp"

namespace gaittune {

namespace {
// The trot controllers take --params (defaults without it) and --speed.
std::unique_ptr<Controller> makeTrot(const ControllerContext& c, StanceMode mode) {
  const ControllerParams p = c.paramsFile.empty() ? ControllerParams{} : ControllerParams::load(c.paramsFile);
  return std::make_unique<TrotController>(c.model, c.config, p, mode, c.speed, c.controlRate);
}
using Maker = std::function<std::unique_ptr<Controller>(const ControllerContext&)>;
const std::vector<std::pair<std::string, Maker>>& table() {
  static const std::vector<std::pair<std::string, Maker>> t = {
      {"stand", [](const ControllerContext& c) { return std::make_unique<StandController>(c.model, c.config); }},
      {"osc-closed", [](const ControllerContext& c) { return makeTrot(c, StanceMode::OscClosed); }},
      {"osc-open", [](const ControllerContext& c) { return makeTrot(c, StanceMode::OscOpen); }},
      {"hip-torque", [](const ControllerContext& c) { return makeTrot(c, StanceMode::HipTorque); }},
  };
  return t;
}
}  // namespace

std::vector<std::string> controllerNames() {
  std::vector<std::string> n;
  for (const auto& [name, make] : table()) n.push_back(name);
  return n;
}

std::unique_ptr<Controller> makeController(const std::string& name, const ControllerContext& context) {
  for (const auto& [n, make] : table())
    if (n == name) return make(context);
  std::string list;
  for (const auto& n : controllerNames()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("", "--controller", "one of " + list + " (got '" + name + "')");
}

}  // namespace gaittune
