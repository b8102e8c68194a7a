// gaittune robot init / robot check / problem init through the binary: the built-in robot's YAML regenerated from
// its URDF against the committed, hand-derived one (models/README.md); refusals of trees that are not 3-joint
// quadrupeds; bad robot YAMLs exit 2 naming the file and the field; a robot that cannot stand exits 3.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/state.hpp"
#include "gaittune/sim/stand_pose.hpp"
#include "support/cli.hpp"

namespace gaittune {
namespace {

using testing::runCli;
const std::string kSrc = GAITTUNE_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(CliRobot, InitOnTheBuiltInUrdfReproducesTheCommittedYaml) {
  const std::string d = testing::freshTempDir("robot_init_builtin");
  const auto r =
      runCli("robot init " + kSrc + "/models/quadruped.urdf --knee spring --height 0.60 -o " + d + "/q.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  const Robot gen = io::loadRobotYaml(d + "/q.yaml");
  const Robot ref = io::loadRobot(kSrc + "/models/quadruped.urdf");
  EXPECT_EQ(gen.config.feet, ref.config.feet);
  EXPECT_EQ(gen.config.knees, ref.config.knees);
  EXPECT_EQ(gen.config.kneeActuation, KneeActuation::Spring);
  EXPECT_DOUBLE_EQ(gen.config.footRadius, 0.025);
  EXPECT_DOUBLE_EQ(gen.config.standHeight, 0.60);
  // models/README.md derives the stand pose by hand (knee = 2 acos(0.575 / 0.64), hip = knee / 2), to 6 decimals.
  for (int j = 0; j < ref.model.numJoints(); ++j)
    EXPECT_NEAR(gen.config.standPose[j], ref.config.standPose[j], 1e-6) << ref.model.bodies[j + 1].jointName;
  // The spring is the built-in robot's (the scaling is 1 for the reference robot itself).
  EXPECT_NEAR(gen.config.spring.stiffness, ref.config.spring.stiffness, 1e-9);
  EXPECT_NEAR(gen.config.spring.damping, ref.config.spring.damping, 1e-9);
  EXPECT_NEAR(gen.config.spring.deltaRateMax, ref.config.spring.deltaRateMax, 1e-9);
  EXPECT_NEAR(gen.config.kneeRest[0], ref.config.kneeRest[0], 0.02);
  const auto check = runCli("robot check " + d + "/q.yaml --json");
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_NE(check.out.find("\"stands\": true"), std::string::npos) << check.out;
}

TEST(CliRobot, InitAndCheckTheSecondQuadruped) {
  const std::string d = testing::freshTempDir("robot_init_b");
  const auto r = runCli("robot init " + kSrc + "/models/quadruped_b.urdf -o " + d + "/b.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("TRUNK"), std::string::npos) << "the missing trunk mesh is warned about: " << r.out;
  const Robot b = io::loadRobotYaml(d + "/b.yaml");
  ASSERT_EQ(b.config.legs.size(), 4u);
  EXPECT_EQ(b.config.kneeActuation, KneeActuation::Direct);
  // Front knees bend backward, hind knees forward (models/README.md), whatever their joint signs.
  EXPECT_TRUE(b.config.legs[0].kneeBackward());
  EXPECT_FALSE(b.config.legs[2].kneeBackward());
  const auto check = runCli("robot check " + d + "/b.yaml", false);  // the verdict is stdout's first line
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_EQ(check.out.rfind("stands", 0), 0u) << check.out;
}

// The test robots of models/test/ (models/README.md, "Test robots"): each through robot init and robot check. What
// the design of each says: where its foot spheres are (lf's centre at q = 0 in torso coordinates, the others
// mirrored), its foot radius, which way each knee bends and what decides it.
struct TestRobot {
  std::string urdf, args;
  Vec3 lfFoot;
  double footRadius;
  std::array<bool, 4> kneeBackward;
  std::string kneeSaid;  // in the YAML's leg lines
};

const TestRobot kTestRobots[] = {
    {"offset_foot.urdf", "", {0.34, 0.24, -0.6}, 0.03, {true, true, false, false}, "(its limits)"},
    {"calf_end.urdf", "", {0.19, 0.13, -0.42}, 0.02, {true, true, true, true}, "(its limits)"},
    {"hydraulic.urdf", "", {0.45, 0.21, -0.7}, 0.025, {true, true, false, false}, "(its limits)"},
    {"symmetric_knees.urdf",
     "--srdf {T}/symmetric_knees.srdf",
     {0.2, 0.13, -0.4},
     0.018,
     {true, true, false, false},
     "(the SRDF pose stand)"},
    {"symmetric_knees.urdf", "", {0.2, 0.13, -0.4}, 0.018, {true, true, true, true}, "A GUESS"},
    {"tiny_mesh.urdf",
     "--knees lf:back,rf:back,lh:forward,rh:forward",
     {0.1, 0.07, -0.2},
     0.01,
     {true, true, false, false},
     "(--knees)"},
};

std::string replaceAll(std::string s, const std::string& a, const std::string& b) {
  for (size_t p = s.find(a); p != std::string::npos; p = s.find(a, p + b.size())) s.replace(p, a.size(), b);
  return s;
}

TEST(CliRobot, TestRobotsStandInsideTheirLimitsWithTheirFeetAndKneesWhereTheirGeometrySays) {
  const std::string d = testing::freshTempDir("robot_test_robots");
  int n = 0;
  for (const TestRobot& t : kTestRobots) {
    const std::string yaml = d + "/" + std::to_string(n++) + ".yaml";
    const std::string args = replaceAll(t.args, "{T}", kSrc + "/models/test");
    const auto init = runCli("robot init " + kSrc + "/models/test/" + t.urdf + " " + args + " -o " + yaml);
    ASSERT_EQ(init.code, 0) << t.urdf << ": " << init.out;
    const std::string text = slurp(yaml);
    size_t said = 0;
    for (size_t p = text.find("knee bends"); p != std::string::npos; p = text.find("knee bends", p + 1))
      said += text.substr(p, text.find('\n', p) - p).find(t.kneeSaid) != std::string::npos;
    EXPECT_EQ(said, 4u) << t.urdf << ": every leg's line says what decided its knee: " << text;
    if (t.kneeSaid == "A GUESS") EXPECT_NE(init.out.find("guessed backward"), std::string::npos) << init.out;
    Robot r = io::loadRobotYaml(yaml);
    ASSERT_EQ(r.config.legs.size(), 4u) << t.urdf << ": " << r.config.legsError;
    EXPECT_NEAR(r.config.footRadius, t.footRadius, 1e-12) << t.urdf;
    // the feet where the spheres are: at q = 0, lf's centre as designed and the others its mirror images
    DynamicsWorkspace ws(r.model);
    forwardKinematics(r.model, ws, RobotState::neutral(r.model).q);
    for (int k = 0; k < 4; ++k) {
      const Vec3 mirror(k < 2 ? 1 : -1, k % 2 == 0 ? 1 : -1, 1);
      const Vec3 p = framePositionWorld(r.model, ws, r.config.feet[k]);
      EXPECT_TRUE(p.isApprox(t.lfFoot.cwiseProduct(mirror), 1e-9)) << t.urdf << " foot " << k << ": " << p.transpose();
      EXPECT_EQ(r.config.legs[k].kneeBackward(), t.kneeBackward[k]) << t.urdf << " leg " << r.config.legs[k].corner;
    }
    // every joint of the stand pose a margin from its URDF limits; the knees bent as makers bend them (1.2-1.5 rad)
    for (int j = 0; j < r.model.numJoints(); ++j) {
      const JointLimits& L = r.model.bodies[j + 1].limits;
      const double q = r.config.standPose[j];
      EXPECT_GE(std::min(q - L.lower, L.upper - q), sim::kStandMargin)
          << t.urdf << " " << r.model.bodies[j + 1].jointName;
    }
    for (const auto& L : r.config.legs) {
      const double f = L.flexion(r.config.standPose[L.joint[2]]);
      // (the stand height is a whole millimetre: a few mrad of flexion either way)
      EXPECT_GE(f, 1.2 - 0.01) << t.urdf << " " << L.corner;
      EXPECT_LE(f, 1.5 + 0.01) << t.urdf << " " << L.corner;
    }
    const auto check = runCli("robot check " + yaml + " --json", false);
    EXPECT_EQ(check.code, 0) << t.urdf << ": " << check.out;
    const auto j = nlohmann::json::parse(check.out);
    EXPECT_TRUE(j["stands"].get<bool>()) << t.urdf;
    EXPECT_TRUE(j["touched_body"].is_null()) << t.urdf;
    for (const auto& joint : j["joints"]) {
      EXPECT_LE(std::abs(joint["torque_nm"].get<double>()),
                sim::kStandTorqueFraction * joint["effort_limit_nm"].get<double>())
          << t.urdf << " " << joint["joint"];
    }
  }
}

// The SRDF's stand pose is the stand pose, and its height puts the feet on the ground: thigh = shank = 0.2 m,
// flexion 1.5 rad, each foot under its hip, sphere radius 0.018 m.
TEST(CliRobot, TheSrdfPoseIsTheStandPose) {
  const std::string d = testing::freshTempDir("robot_srdf");
  const std::string srdf = kSrc + "/models/test/symmetric_knees.srdf";
  const auto r =
      runCli("robot init " + kSrc + "/models/test/symmetric_knees.urdf --srdf " + srdf + " -o " + d + "/s.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  const Robot s = io::loadRobotYaml(d + "/s.yaml");
  EXPECT_NEAR(s.config.standHeight, 2 * 0.2 * std::cos(0.75) + 0.018, 1e-9);
  for (const auto& L : s.config.legs) EXPECT_NEAR(L.flexion(s.config.standPose[L.joint[2]]), 1.5, 1e-9) << L.corner;
  const auto lie = runCli("robot init " + kSrc + "/models/test/symmetric_knees.urdf --srdf " + srdf +
                          " --pose lie -o " + d + "/lie.yaml");
  ASSERT_EQ(lie.code, 0) << lie.out;
  for (const auto& L : io::loadRobotYaml(d + "/lie.yaml").config.legs)
    EXPECT_NEAR(L.flexion(io::loadRobotYaml(d + "/lie.yaml").config.standPose[L.joint[2]]), 2.6, 1e-9);
  struct Bad {
    std::string args, field;
  };
  const Bad bad[] = {{"--srdf " + srdf + " --pose sit", "--pose"},
                     {"--pose stand", "--pose"},
                     {"--srdf " + srdf + " --knees lh:back", "--knees lh"},
                     {"--knees lf:sideways", "--knees"},
                     {"--knees lf:back,lf:back", "--knees"}};
  for (const Bad& b : bad) {
    const std::string out = d + "/bad.yaml";
    const auto e = runCli("robot init " + kSrc + "/models/test/symmetric_knees.urdf " + b.args + " -o " + out);
    EXPECT_EQ(e.code, 2) << b.args << ": " << e.out;
    EXPECT_NE(e.out.find(b.field), std::string::npos) << b.args << ": " << e.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << b.args;
  }
}

// An offset foot sphere stands exactly as the same robot with its foot links moved to the spheres' centres.
TEST(CliRobot, AnOffsetFootStandsLikeItsCentredTwin) {
  const std::string d = testing::freshTempDir("robot_offset_twin");
  std::string json[2];
  RobotConfig config[2];
  const char* names[] = {"offset_foot", "offset_foot_centred"};
  for (int i = 0; i < 2; ++i) {
    const std::string yaml = d + "/" + names[i] + ".yaml";
    const auto r = runCli("robot init " + kSrc + "/models/test/" + names[i] + ".urdf -o " + yaml);
    ASSERT_EQ(r.code, 0) << r.out;
    config[i] = io::loadRobotYaml(yaml).config;
    const auto c = runCli("robot check " + yaml + " --json", false);
    ASSERT_EQ(c.code, 0) << c.out;
    json[i] = c.out;
  }
  EXPECT_NE(slurp(d + "/offset_foot.yaml").find("LF_FOOT: [0, 0, 0.025]"), std::string::npos);
  EXPECT_DOUBLE_EQ(config[0].standHeight, config[1].standHeight);
  EXPECT_LT((config[0].standPose - config[1].standPose).cwiseAbs().maxCoeff(), 1e-9);
  const auto a = nlohmann::json::parse(json[0]), b = nlohmann::json::parse(json[1]);
  for (const char* k : {"drift_m", "height_change_m", "grf_over_mg", "max_tilt_deg", "min_limit_margin_rad"})
    EXPECT_NEAR(a[k].get<double>(), b[k].get<double>(), 1e-6) << k;
}

// A robot whose collisions are all meshes: with the meshes on disk the feet are the foot meshes' ends; without
// them the boxes guessed from the inertias are no feet (init asks for --foot-radius) and, given it, reach no lower
// than the foot spheres: the robot stands on its feet alone.
TEST(CliRobot, AMeshOnlyRobotWithAndWithoutItsMeshes) {
  const std::string d = testing::freshTempDir("robot_mesh_only");
  std::filesystem::copy_file(kSrc + "/models/test/tiny_mesh.urdf", d + "/tiny_mesh.urdf");
  const auto refused = runCli("robot init " + d + "/tiny_mesh.urdf -o " + d + "/t.yaml");
  EXPECT_EQ(refused.code, 2) << refused.out;
  EXPECT_NE(refused.out.find("front_left_foot"), std::string::npos) << refused.out;
  EXPECT_NE(refused.out.find("--foot-radius"), std::string::npos) << refused.out;
  EXPECT_FALSE(std::filesystem::exists(d + "/t.yaml"));
  const auto init = runCli("robot init " + d + "/tiny_mesh.urdf --foot-radius 0.01 -o " + d + "/t.yaml");
  ASSERT_EQ(init.code, 0) << init.out;
  const auto check = runCli("robot check " + d + "/t.yaml --json", false);
  EXPECT_EQ(check.code, 0) << check.out;
  const auto j = nlohmann::json::parse(check.out);
  EXPECT_TRUE(j["touched_body"].is_null()) << check.out;
  // 2.5 kg with 1000 N*m and 1000 rad/s joints: placeholders, said by init and by check
  EXPECT_NE(init.out.find("placeholders"), std::string::npos) << init.out;
  bool said = false;
  for (const auto& w : j["warnings"]) said |= w.get<std::string>().find("placeholders") != std::string::npos;
  EXPECT_TRUE(said) << check.out;
  const auto onDisk = runCli("robot init " + kSrc + "/models/test/tiny_mesh.urdf -o " + d + "/disk.yaml");
  ASSERT_EQ(onDisk.code, 0) << onDisk.out;
  EXPECT_NE(onDisk.out.find("mesh box end"), std::string::npos) << onDisk.out;
}

TEST(CliRobot, InitRefusesTreesThatAreNotThreeJointQuadrupeds) {
  const std::string d = testing::freshTempDir("robot_init_refuse");
  struct Case {
    std::string urdf, needle;
  };
  const Case cases[] = {
      {"no_feet.urdf", "none found"},
      {"five_legs.urdf", "four foot frames (found 5"},
      {"two_joint_leg.urdf", "three revolute joints"},
      {"missing_foot_mesh.urdf", "sphere"},
  };
  for (const Case& c : cases) {
    const std::string out = d + "/" + c.urdf + ".yaml";
    const auto r = runCli("robot init " + kSrc + "/models/test/" + c.urdf + " -o " + out);
    EXPECT_EQ(r.code, 2) << c.urdf << ": " << r.out;
    EXPECT_NE(r.out.find(c.urdf), std::string::npos) << "names the file: " << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << c.urdf << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written for " << c.urdf;
  }
}

TEST(CliRobot, InitNeverReplacesAFileUnasked) {
  const std::string d = testing::freshTempDir("robot_init_exists");
  const std::string out = d + "/q.yaml";
  std::ofstream(out) << "mine\n";
  const auto r = runCli("robot init " + kSrc + "/models/quadruped.urdf -o " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(out), "mine\n");
}

TEST(CliRobot, BadRobotYamlsNameTheFileAndTheField) {
  const std::string d = testing::freshTempDir("robot_bad_yaml");
  const std::string base = slurp(kSrc + "/models/quadruped.yaml");
  auto withUrdf = [&](std::string text) {
    // the committed file names its URDF relatively; these copies live elsewhere
    const std::string key = "urdf: quadruped.urdf";
    text.replace(text.find(key), key.size(), "urdf: " + kSrc + "/models/quadruped.urdf");
    return text;
  };
  struct Case {
    std::string name, text, field;
  };
  auto replace = [](std::string s, const std::string& a, const std::string& b) {
    const auto p = s.find(a);
    if (p != std::string::npos) s.replace(p, a.size(), b);
    return s;
  };
  const std::string good = withUrdf(base);
  const Case cases[] = {
      {"unknown_key", good + "\nknee_sping: {}\n", "knee_sping"},
      {"bad_actuation", replace(good, "knee_actuation: spring", "knee_actuation: hydraulic"), "knee_actuation"},
      {"rest_out_of_range", replace(good, "rest_angle_rad: 0.90", "rest_angle_rad: -0.9"), "rest_angle_rad"},
      {"rest_nan", replace(good, "rest_angle_rad: 0.90", "rest_angle_rad: .nan"), "rest_angle_rad"},
      {"unknown_joint", replace(good, "  lf_abad: 0.0\n", "  lf_abduct: 0.0\n"), "stand_pose.lf_abduct"},
      {"no_urdf", replace(good, "urdf: " + kSrc + "/models/quadruped.urdf", "urdf: nowhere.urdf"), "urdf"},
      {"bad_feet", replace(good, "feet: [lf_foot,", "feet: [lf_toe,"), "feet"},
      {"not_yaml", "feet: [lf_foot\n  : : ]]\n", ""},
      {"negative_stiffness", replace(good, "stiffness_nm_per_rad: 280", "stiffness_nm_per_rad: -280"),
       "stiffness_nm_per_rad"},
  };
  for (const Case& c : cases) {
    const std::string path = d + "/" + c.name + ".yaml";
    std::ofstream(path) << c.text;
    const auto r = runCli("robot check " + path);
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.out;
    EXPECT_NE(r.out.find(path), std::string::npos) << c.name << " names the file: " << r.out;
    EXPECT_NE(r.out.find(c.field), std::string::npos) << c.name << " names the field " << c.field << ": " << r.out;
  }
}

TEST(CliRobot, CheckSaysWhenTheRobotCannotStand) {
  const std::string d = testing::freshTempDir("robot_cannot_stand");
  std::string text = slurp(kSrc + "/models/quadruped_b.yaml");
  const std::string key = "urdf: quadruped_b.urdf";
  text.replace(text.find(key), key.size(), "urdf: " + kSrc + "/models/quadruped_b.urdf");
  // joint PD far too weak to hold 30 kg: the robot sinks onto its trunk
  const std::string kp = text.substr(text.find("kp_nm_per_rad:"));
  text.replace(text.find("kp_nm_per_rad:"), kp.find('\n'), "kp_nm_per_rad: 0.5");
  std::ofstream(d + "/weak.yaml") << text;
  const auto r = runCli("robot check " + d + "/weak.yaml", false);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_EQ(r.out.rfind("cannot stand", 0), 0u) << r.out;
  // it names the body that touched: one of the robot's bodies, not a foot
  const std::string said = "touched the ground: ";
  const size_t at = r.out.find(said);
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string body = r.out.substr(at + said.size(), r.out.find('\n', at) - at - said.size());
  const Robot b = io::loadRobotYaml(d + "/weak.yaml");
  EXPECT_NO_THROW(b.model.bodyIndex(body)) << body;
  EXPECT_EQ(body.find("SHANK"), std::string::npos) << body;
}

// A tune loads its robot once per evaluator; each mesh warning still prints once.
TEST(CliRobot, MeshWarningsPrintOncePerRun) {
  const std::string d = testing::freshTempDir("robot_warn_once");
  std::string problem = slurp(kSrc + "/problems/tiny.yaml");
  problem = replaceAll(problem, "model: ../models/quadruped.urdf", "model: " + kSrc + "/models/quadruped_b.urdf");
  problem = replaceAll(problem, "base_params: params/hand.yaml", "base_params: " + kSrc + "/problems/params/hand.yaml");
  problem = replaceAll(problem, "max_evaluations: 6", "max_evaluations: 3");
  std::ofstream(d + "/p.yaml") << problem;
  const auto r = runCli("tune " + d + "/p.yaml --threads 2 --out " + d + "/out --quiet");
  EXPECT_TRUE(r.code == 0 || r.code == 3) << r.out;
  size_t lines = 0;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines += line.find("trunk.dae") != std::string::npos;
  EXPECT_EQ(lines, 1u) << r.out;
}

// README: `simulate --robot R.yaml --scale` reads the parameter file as the reference robot's and scales it. On the
// reference robot itself the scaling is the identity (the same trajectory bit for bit); on the second quadruped
// (another mass, leg length and stand height) it changes the run.
TEST(CliRobot, SimulateScaleIsTheIdentityOnTheReferenceRobotAndScalesOnAnother) {
  const std::string d = testing::freshTempDir("simulate_scale");
  auto sim = [&](const std::string& robot, bool scale, const std::string& out) {
    const auto r = runCli("simulate --robot " + kSrc + "/models/" + robot + " --params " + kSrc +
                          "/problems/params/hand.yaml --controller osc-closed --speed 1 --duration 1 --no-plots" +
                          (scale ? " --scale" : "") + " --out " + d + "/" + out);
    EXPECT_EQ(r.code, 0) << r.out;
    return slurp(d + "/" + out + "/trajectory.csv");
  };
  const std::string a = sim("quadruped.yaml", false, "a"), aScaled = sim("quadruped.yaml", true, "a_scaled");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == aScaled) << "scaling the reference robot's parameters to itself changes nothing";
  const std::string b = sim("quadruped_b.yaml", false, "b"), bScaled = sim("quadruped_b.yaml", true, "b_scaled");
  EXPECT_GT(b.size(), 1000u);
  EXPECT_FALSE(b == bScaled) << "another robot's run uses the scaled parameters";
}

}  // namespace
}  // namespace gaittune
