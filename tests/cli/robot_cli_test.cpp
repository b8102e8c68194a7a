// gaittune robot init / robot check / problem init through the binary: the built-in robot's YAML regenerated from
// its URDF against the committed, hand-derived one (models/README.md); refusals of trees that are not 3-joint
// quadrupeds; bad robot YAMLs exit 2 naming the file and the field; a robot that cannot stand exits 3.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gaittune/io/robot_file.hpp"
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
