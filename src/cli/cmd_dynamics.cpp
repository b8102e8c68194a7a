// gaittune dynamics: the torso's (or any body's) operational-space quantities for one state, from the recursive
// algorithms (Tables 1-2) and from the closed-form formulas (Eqs. 10-27), side by side.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "gaittune/dynamics/osc_closed_form.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/dynamics/reroot_state.hpp"
#include "gaittune/dynamics/stance_state.hpp"
#include "gaittune/io/state_file.hpp"
#include "gaittune/model/reroot.hpp"
#include "gaittune/model/urdf.hpp"
#include "model_args.hpp"

namespace gaittune::cli {
namespace {

struct Options {
  std::string model, state, contacts, taskBody;
  double groundMass = 0;
  bool json = false;
};

nlohmann::json oscJson(const OperationalSpace& os, const char* jName) {
  return {{"Lambda", matrixJson(os.Lambda)}, {jName, matrixJson(os.JbarT)}, {"b", vectorJson(os.b)}};
}

int run(const Options& o) {
  requireInputFile(o.model, "--model", "a URDF file");
  requireInputFile(o.state, "--state", "a state JSON file (include/gaittune/io/state_file.hpp)");
  Model original = loadUrdf(o.model);
  io::StateFile sf = io::readStateFile(o.state, original);
  const std::vector<std::string> contactNames = splitList(o.contacts);
  frameIndices(original, contactNames, "--contacts");  // validate against the URDF tree first
  std::vector<Vec3> forces;
  for (const auto& n : contactNames) {
    auto it = sf.contactForcesWorld.find(n);
    forces.push_back(it == sf.contactForcesWorld.end() ? Vec3::Zero() : it->second);
  }
  for (const auto& [name, f] : sf.contactForcesWorld)
    if (std::find(contactNames.begin(), contactNames.end(), name) == contactNames.end())
      throw InputError(o.state, "contact_forces_world." + name, "a force on a frame not listed in --contacts");

  Model model = original;
  RobotState state = sf.state;
  if (!o.taskBody.empty()) {
    const RerootedModel rr = reroot(original, o.taskBody);  // throws InputError for an unknown link
    state = rerootState(original, rr, sf.state);
    model = rr.model;
  }
  const std::vector<int> contacts = frameIndices(model, contactNames, "--contacts");
  if (o.groundMass < 0) throw InputError("", "--ground-mass", "a positive mass in kg");
  const double M = o.groundMass > 0 ? o.groundMass : groundMassHeuristic(model);

  DynamicsWorkspace ws(model);
  ClosedFormWorkspace cf(model, static_cast<int>(contacts.size()));
  OperationalSpace recOpen(model.nv), recClosed(model.nv), cfOpen(model.nv), cfClosed(model.nv);
  const ContactSet cs{contacts, forces};
  oscOpenRecursive(model, ws, state.q, state.nu, cs, recOpen);
  oscOpenClosedForm(model, cf, state.q, state.nu, cs, cfOpen);
  nlohmann::json out;
  out["model"] = o.model;
  out["task_body"] = model.bodies[0].name;
  out["contacts"] = contactNames;
  out["dofs"] = model.dofNames();
  out["ground_mass"] = M;
  out["recursive"]["open"] = oscJson(recOpen, "JbarT");
  out["closed_form"]["open"] = oscJson(cfOpen, "JbarT");
  if (!contacts.empty()) {
    const double speed = maxContactSpeed(model, ws, state, contacts);
    if (speed > 1e-6)
      throw InputError(o.state, "joint_velocities",
                       "the closed chain pins the contacts, but a contact point moves at " + std::to_string(speed) +
                           " m/s (expected |J_c nu| <= 1e-6)");
  }
  oscClosedRecursive(model, ws, state.q, state.nu, contacts, M, recClosed);
  oscClosedClosedForm(model, cf, state.q, state.nu, contacts, cfClosed);
  out["recursive"]["closed"] = oscJson(recClosed, "JtildeT");
  out["closed_form"]["closed"] = oscJson(cfClosed, "JtildeT");
  auto rel = [](const auto& a, const auto& b) { return (a - b).norm() / std::max(b.norm(), 1e-300); };
  out["relative_error"] = {{"open",
                            {{"Lambda", rel(recOpen.Lambda, cfOpen.Lambda)},
                             {"JbarT", rel(recOpen.JbarT, cfOpen.JbarT)},
                             {"b", rel(recOpen.b, cfOpen.b)}}},
                           {"closed",
                            {{"Lambda", rel(recClosed.Lambda, cfClosed.Lambda)},
                             {"JtildeT", rel(recClosed.JbarT, cfClosed.JbarT)},
                             {"b", rel(recClosed.b, cfClosed.b)}}}};
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "model " << o.model << ", task body " << model.bodies[0].name << ", n = " << model.nv
            << ", contacts: " << o.contacts << ", ground mass " << M << " kg\n";
  std::cout << "relative error recursive vs closed form:\n" << out["relative_error"].dump(2) << "\n";
  std::cout << "closed chain b~ (recursive): " << recClosed.b.transpose() << "\n";
  std::cout << "(use --json for the full matrices)\n";
  return 0;
}

const Registrar reg(
    "dynamics", "Operational-space quantities of one state: recursive vs closed form", [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      o->model = defaultModelPath();
      app.add_option("--model", o->model, "URDF model")->capture_default_str();
      app.add_option("--state", o->state, "state JSON file (see include/gaittune/io/state_file.hpp)")->required();
      app.add_option("--contacts", o->contacts, "comma-separated contact frames, e.g. lf_foot,rh_foot");
      app.add_option("--task-body", o->taskBody, "link to use as the task body (re-roots the tree, Sec. 4.3)");
      app.add_option("--ground-mass", o->groundMass, "big-ground mass in kg (default Eq. 58: m_min/sqrt(eps))");
      app.add_flag("--json", o->json, "print one JSON object");
      return [o, &app]() {
        checkNumbers(app, {{"--ground-mass", o->groundMass, o->groundMass > 0, "a mass > 0 kg"}});
        return run(*o);
      };
    });

}  // namespace
}  // namespace gaittune::cli
