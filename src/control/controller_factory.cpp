#include "gaittune/control/controller_factory.hpp"

#include <functional>
#include <utility>

#include "gaittune/common/error.hpp"
#include "gaittune/control/stand_controller.hpp"
#include "gaittune/control/trot_controller.hpp"

namespace gaittune {

namespace {
// The trot controllers take --params (defaults without it; or a set in memory) and --speed or --commands.
std::unique_ptr<Controller> makeTrot(const ControllerContext& c, const ControllerParams* given, StanceMode mode) {
  const CommandSchedule commands = c.commands ? *c.commands : CommandSchedule(c.speed);
  if (!given && !c.paramsFile.empty()) {
    // A gain schedule (a tuned schedule's best.yaml or its export): interpolated in the speed command.
    const GainSchedule gains = GainSchedule::load(c.paramsFile);
    if (gains.size() > 1)
      return std::make_unique<TrotController>(c.model, c.config, gains, mode, commands, c.controlRate);
    return std::make_unique<TrotController>(c.model, c.config, gains.stage(0), mode, commands, c.controlRate);
  }
  const ControllerParams p = given ? *given : ControllerParams{};
  return std::make_unique<TrotController>(c.model, c.config, p, mode, commands, c.controlRate);
}
using Maker = std::function<std::unique_ptr<Controller>(const ControllerContext&, const ControllerParams*)>;
struct Row {
  std::string name;
  Maker make;
  bool takesParams;
};
const std::vector<Row>& table() {
  static const std::vector<Row> t = {
      {"stand",
       [](const ControllerContext& c, const ControllerParams*) {
         return std::make_unique<StandController>(c.model, c.config, StandParams{c.config.standKp, c.config.standKd});
       },
       false},
      {"osc-closed",
       [](const ControllerContext& c, const ControllerParams* p) { return makeTrot(c, p, StanceMode::OscClosed); },
       true},
      {"osc-open",
       [](const ControllerContext& c, const ControllerParams* p) { return makeTrot(c, p, StanceMode::OscOpen); }, true},
      {"hip-torque",
       [](const ControllerContext& c, const ControllerParams* p) { return makeTrot(c, p, StanceMode::HipTorque); },
       true},
  };
  return t;
}
const Row& row(const std::string& name) {
  for (const Row& r : table())
    if (r.name == name) return r;
  std::string list;
  for (const auto& n : controllerNames()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("", "--controller", "one of " + list + " (got '" + name + "')");
}
}  // namespace

std::vector<std::string> controllerNames() {
  std::vector<std::string> n;
  for (const Row& r : table()) n.push_back(r.name);
  return n;
}

std::unique_ptr<Controller> makeController(const std::string& name, const ControllerContext& context) {
  return row(name).make(context, nullptr);
}

std::unique_ptr<Controller> makeController(const std::string& name, const ControllerContext& context,
                                           const ControllerParams& params) {
  return row(name).make(context, &params);
}

bool controllerTakesParams(const std::string& name) { return row(name).takesParams; }

}  // namespace gaittune
