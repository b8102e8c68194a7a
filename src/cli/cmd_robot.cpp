// gaittune robot init URDF [-o robot.yaml]: a commented robot YAML from the URDF alone.
// gaittune robot check robot.yaml: 5 s standing in Bullet; exit 3 when the robot cannot stand.
#include <filesystem>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/robot_init.hpp"
#include "model_args.hpp"

namespace gaittune::cli {

namespace {

struct InitOptions {
  std::string urdf, out;
  double height = 0, footRadius = 0;
  std::string knee = "direct", feet, knees, srdf, pose;
  bool force = false;
};

int runInit(const InitOptions& o) {
  if (!(o.height == 0 || (o.height > 0 && o.height < 5)))
    throw InputError("", "--height", "a stand height in (0, 5) m (got " + std::to_string(o.height) + ")");
  if (!(o.footRadius == 0 || (o.footRadius > 0 && o.footRadius < 0.5)))
    throw InputError("", "--foot-radius", "a radius in (0, 0.5) m");
  if (o.knee != "direct" && o.knee != "spring")
    throw InputError("", "--knee", "direct or spring (got '" + o.knee + "')");
  requireInputFile(o.urdf, "urdf", "an existing URDF file");
  if (!o.srdf.empty()) requireInputFile(o.srdf, "--srdf", "an existing SRDF file");
  if (!o.pose.empty() && o.srdf.empty()) throw InputError("", "--pose", "an SRDF to take the pose from (--srdf)");
  const std::string out = o.out.empty() ? std::filesystem::path(o.urdf).replace_extension(".yaml").string() : o.out;
  if (out != "-") requireOutputFile(out, "-o");
  if (out != "-" && io::pathExists(out) && !o.force)
    throw InputError(out, "-o", "a new file (this one exists; pass --force to replace it)");
  sim::RobotInitOptions io;
  io.standHeight = o.height;
  io.footRadius = o.footRadius;
  io.knee = o.knee;
  io.feet = splitList(o.feet);
  io.knees = sim::parseKneeSides(o.knees);
  io.srdf = o.srdf;
  io.pose = o.pose;
  const sim::RobotInitSummary s = sim::robotInit(o.urdf, out == "-" ? "robot.yaml" : out, io);
  for (const auto& n : s.notes) std::cerr << "robot init: " << n << "\n";
  for (const auto& w : s.warnings) std::cerr << "robot init: warning: " << w << "\n";
  if (out == "-") {
    std::cout << s.yaml;
  } else {
    io::writeFileAtomic(out, s.yaml);
    std::cerr << "robot init: wrote " << out << " (check it with: gaittune robot check " << out << ")\n";
  }
  return 0;
}

struct CheckOptions {
  std::string yaml;
  double duration = 5;
  bool json = false;
};

std::string limitText(double v) { return std::abs(v) < 1e299 ? io::significant(v) : "none"; }

void printCheck(const sim::RobotCheckSummary& s, const Robot& robot) {
  std::cout << s.verdict << "\n";
  std::printf("  drift %.4g m, height change %.4g m, GRF/mg %.4g, max tilt %.4g deg, %ld steps at a velocity limit\n",
              s.drift, s.heightChange, s.grfRatio, s.maxTiltDeg, s.velocityLimitSteps);
  std::printf("  %-22s %25s %28s\n", "joint", "margin to limits (rad)", "torque standing (N*m)");
  for (const auto& j : s.joints) {
    const std::string margins = limitText(j.marginLower) + " below, " + limitText(j.marginUpper) + " above";
    const std::string torque =
        io::significant(j.torque) + " of " + limitText(j.effort) +
        (std::abs(j.effort) < 1e299 ? " (" + io::significant(std::abs(j.torque) / j.effort) + ")" : "");
    std::printf("  %-22s %25s %28s\n", j.name.c_str(), margins.c_str(), torque.c_str());
  }
  for (const auto& w : s.warnings) std::cout << "  warning: " << w << "\n";
  if (robot.config.legs.size() != 4) std::cout << "  no trot: " << robot.config.legsError << "\n";
}

int runCheck(const CheckOptions& o) {
  if (!(o.duration > 0 && o.duration <= 600)) throw InputError("", "--duration", "a duration in (0, 600] s");
  requireYamlFile(o.yaml, "robot", "a robot YAML (gaittune robot init writes one)");
  const Robot robot = io::loadRobotYaml(o.yaml);
  const ControllerContext ctx{robot.model, robot.config, 1000, "", 0};
  auto stand = makeController("stand", ctx);
  sim::RobotCheckOptions co;
  co.duration = o.duration;
  const sim::RobotCheckSummary s = sim::robotCheck(robot.model, robot.config, *stand, co);
  if (o.json) {
    nlohmann::json joints = nlohmann::json::array();
    auto limit = [](double v) { return std::abs(v) < 1e299 ? nlohmann::json(v) : nlohmann::json(nullptr); };
    for (const auto& j : s.joints) {
      const double frac = std::abs(j.effort) < 1e299 ? std::abs(j.torque) / j.effort : 0;
      joints.push_back({{"joint", j.name},
                        {"margin_lower_rad", limit(j.marginLower)},
                        {"margin_upper_rad", limit(j.marginUpper)},
                        {"torque_nm", j.torque},
                        {"effort_limit_nm", limit(j.effort)},
                        {"torque_over_limit", frac}});
    }
    nlohmann::json j{{"stands", s.stands},
                     {"verdict", s.verdict},
                     {"drift_m", s.drift},
                     {"height_change_m", s.heightChange},
                     {"grf_over_mg", s.grfRatio},
                     {"min_limit_margin_rad", s.minLimitMargin},
                     {"min_limit_margin_joint", s.minMarginJoint},
                     {"max_torque_over_limit", s.maxTorqueRatio},
                     {"max_torque_joint", s.maxTorqueJoint},
                     {"max_tilt_deg", s.maxTiltDeg},
                     {"velocity_limit_steps", s.velocityLimitSteps},
                     {"touched_body", s.touchedBody.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.touchedBody)},
                     {"joints", joints},
                     {"warnings", s.warnings},
                     {"mass_kg", robot.model.totalMass()},
                     {"legs_found", robot.config.legs.size() == 4}};
    std::cout << j.dump(2) << "\n";
  } else {
    printCheck(s, robot);
  }
  return s.stands ? 0 : 3;
}

const Registrar reg(
    "robot", "Describe a robot: init (URDF -> robot YAML), check (stand it in simulation)", [](CLI::App& app) {
      app.require_subcommand(1);
      auto io = std::make_shared<InitOptions>();
      CLI::App* init = app.add_subcommand("init", "Write a commented robot YAML from a URDF");
      init->add_option("urdf", io->urdf, "the robot's URDF")->required();
      init->add_option("-o,--output", io->out, "robot YAML to write (default: the URDF's name .yaml; - for stdout)");
      init->add_option("--height", io->height, "stand height of the torso frame (m; default from the leg reach)");
      init->add_option("--foot-radius", io->footRadius,
                       "foot sphere radius (m; default from the feet's collision spheres)");
      init->add_option("--knee", io->knee, "knee actuation: direct or spring")->capture_default_str();
      init->add_option("--feet", io->feet, "foot links lf,rf,lh,rh in any order (default: names ending in 'foot')");
      init->add_option("--knees", io->knees,
                       "knee sides where the limits do not tell, per leg: lf:back,rf:back,lh:forward,rh:forward");
      init->add_option("--srdf", io->srdf, "an SRDF whose named pose (group_state) is the stand pose");
      init->add_option("--pose", io->pose, "the SRDF pose to stand in (default: its only one, or the one named stand)");
      init->add_flag("--force", io->force, "replace an existing output file");
      auto co = std::make_shared<CheckOptions>();
      CLI::App* check = app.add_subcommand("check", "Stand the robot 5 s in simulation (exit 3: it cannot)");
      check->add_option("robot", co->yaml, "robot YAML (naming its URDF)")->required();
      check->add_option("--duration", co->duration, "seconds")->capture_default_str();
      check->add_flag("--json", co->json, "JSON output");
      return [init, check, io, co]() { return init->parsed() ? runInit(*io) : runCheck(*co); };
    });

}  // namespace

}  // namespace gaittune::cli
