// The dynamics and verify verbs end to end: their JSON against the library, and bad input as exit code 2 with a
// message naming the file, the field and what was expected.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "gaittune/io/files.hpp"
#include "support/cli.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kBin = GAITTUNE_BINARY;
const std::string kSrc = GAITTUNE_SOURCE_DIR;

using Result = gaittune::testing::CliResult;
Result run(const std::string& args) { return gaittune::testing::runCli(args); }
std::string tempDir(const std::string& name) { return gaittune::testing::freshTempDir(name); }

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// verify writes a pinned mid-stance state; dynamics on it must agree with itself within the bounds.
TEST(CliDynamics, MidStanceStateFromVerifyGivesConsistentJson) {
  const std::string dir = tempDir("verify");
  const Result v = run("verify --configs 20 --json --out " + dir);
  ASSERT_EQ(v.code, 0) << v.out;
  const auto vj = nlohmann::json::parse(v.out);
  EXPECT_EQ(vj["configs"], 20);
  EXPECT_TRUE(fs::exists(dir + "/fig7_ground_mass_sweep.csv"));
  // docs/dynamics.md, Fig. 7: the Lambda~ and b~ errors fall as 1/M to their minimum near Eq. 58 (about 1e6 x the
  // robot's mass), then rounding takes over; the J~^T error keeps falling to 1e8 x the mass.
  {
    const auto csv = gaittune::io::readCsv(dir + "/fig7_ground_mass_sweep.csv");
    const int cM = csv.column("normalized_ground_mass"), cL = csv.column("lambda_rel_err"),
              cJ = csv.column("jtildeT_rel_err"), cB = csv.column("b_rel_err");
    ASSERT_TRUE(cM >= 0 && cL >= 0 && cJ >= 0 && cB >= 0);
    auto argmin = [&](int col) {
      size_t best = 0;
      for (size_t r = 1; r < csv.rows.size(); ++r)
        if (csv.rows[r][col] < csv.rows[best][col]) best = r;
      return csv.rows[best][cM];
    };
    EXPECT_GT(argmin(cL), 1e4);
    EXPECT_LT(argmin(cL), 1e7) << "Lambda~: rounding takes over past Eq. 58";
    EXPECT_LT(argmin(cB), 1e7) << "b~: rounding takes over past Eq. 58";
    EXPECT_GE(argmin(cJ), 1e7) << "J~^T keeps falling to about 1e8 x the mass";
    // the 1/M regime: below 1e3 x the mass the Lambda~ error falls at every step of the sweep
    for (size_t r = 1; r < csv.rows.size(); ++r)
      if (csv.rows[r][cM] < 1e3) {
        EXPECT_LT(csv.rows[r][cL], csv.rows[r - 1][cL]) << "row " << r;
      }
  }
  const Result d = run("dynamics --state " + dir + "/mid_stance_state.json --contacts lf_foot,rh_foot --json");
  ASSERT_EQ(d.code, 0) << d.out;
  const auto j = nlohmann::json::parse(d.out);
  EXPECT_EQ(j["dofs"].size(), 18u);
  EXPECT_EQ(j["recursive"]["closed"]["JtildeT"].size(), 6u);
  EXPECT_EQ(j["recursive"]["closed"]["JtildeT"][0].size(), 18u);
  // About 100x the measured relative errors (open: round-off; closed: Table 2 at Eq. 58's ground mass,
  // docs/dynamics.md): open 2.5e-16 / 4.4e-16 / 4.6e-17, closed 1.0e-9 / 1.27e-8 / 3.0e-9 (Lambda / J^T / b).
  const auto& e = j["relative_error"];
  EXPECT_LT(e["open"]["Lambda"].get<double>(), 3e-14);
  EXPECT_LT(e["open"]["JbarT"].get<double>(), 5e-14);
  EXPECT_LT(e["open"]["b"].get<double>(), 5e-15);
  EXPECT_LT(e["closed"]["Lambda"].get<double>(), 1e-7);
  EXPECT_LT(e["closed"]["JtildeT"].get<double>(), 1.3e-6);
  EXPECT_LT(e["closed"]["b"].get<double>(), 3e-7);
  // the first six columns of JtildeT are the identity
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(j["recursive"]["closed"]["JtildeT"][r][c].get<double>(), r == c, 1e-12);
  // re-rooted at a shank: the dofs name the new columns, the joints keep their names
  const Result rr =
      run("dynamics --state " + dir + "/mid_stance_state.json --contacts rh_foot --task-body lf_shank_link --json");
  ASSERT_EQ(rr.code, 0) << rr.out;
  const auto jr = nlohmann::json::parse(rr.out);
  EXPECT_EQ(jr["task_body"], "lf_shank_link");
  EXPECT_EQ(jr["dofs"][6], "lf_knee");
}

// Eq. 59 over the default 500 random trot stances (docs/dynamics.md): measured 500 / 500 (an earlier build 499);
// the threshold leaves one stance for a grid-edge round-off change, and nothing may fall below the range.
TEST(CliDynamics, VerifyFindsTheErrorMinimaInsideEqFiftyNine) {
  const std::string dir = tempDir("verify_eq59");
  const Result v = run("verify --json --out " + dir);
  ASSERT_EQ(v.code, 0) << v.out;
  const auto j = nlohmann::json::parse(v.out);
  ASSERT_EQ(j["configs"], 500);
  EXPECT_GE(j["within_eq59"].get<int>(), 499) << v.out;
  EXPECT_GE(j["within_eq59_lambda"].get<int>(), 499) << v.out;
  EXPECT_GE(j["within_eq59_b"].get<int>(), 499) << v.out;
  EXPECT_EQ(j["below_eq59"].get<int>(), 0) << v.out;
}

// verify on the second quadruped (models/quadruped_b.urdf: ROS-style joint names, front knees bending backward and
// hind knees forward, stand height 0.42 m): the stance contacts default to its pair-0 feet, the swing legs (RF, LH)
// tuck by joint role and sign from its robot YAML (knee flexed 0.6 rad more, thigh 0.3 rad forward: hip coordinate
// down, as the YAML's (+) hips say; RF's knee coordinate down and LH's up, as its (-) and (+) knees say), the torso
// sits at the built-in robot's mid-stance height (0.56 m of 0.60) scaled to this robot's stand, and the state's
// stance feet are at rest (dynamics accepts it for the closed chain).
TEST(CliDynamics, VerifyTucksTheSecondQuadrupedsSwingLegsByRole) {
  const std::string dir = tempDir("verify_b");
  const Result v = run("verify --model " + kSrc + "/models/quadruped_b.urdf --configs 20 --json --out " + dir);
  ASSERT_EQ(v.code, 0) << v.out;
  const auto vj = nlohmann::json::parse(v.out.substr(v.out.find('{')));
  EXPECT_EQ(vj["contacts"], "LF_FOOT,RH_FOOT");
  EXPECT_EQ(vj["within_eq59"], 20) << "Eq. 59 holds on this robot too";
  const auto st = nlohmann::json::parse(std::ifstream(dir + "/mid_stance_state.json"));
  EXPECT_NEAR(st["base_position"][2].get<double>(), 0.56 * 0.42 / 0.60, 1e-12);
  // models/quadruped_b.yaml's stand pose
  const double hipF = 0.643501109, kneeF = -1.287002218;
  const auto& q = st["joint_positions"];
  const auto& qd = st["joint_velocities"];
  for (const char* stance : {"LF", "RH"}) {
    const double s = stance[0] == 'L' ? 1 : -1;  // LF: the front pose; RH: the hind pose, its mirror in x
    EXPECT_DOUBLE_EQ(q[std::string(stance) + "_HFE"].get<double>(), s * hipF) << stance;
    EXPECT_DOUBLE_EQ(q[std::string(stance) + "_KFE"].get<double>(), s * kneeF) << stance;
  }
  EXPECT_NEAR(q["RF_HFE"].get<double>(), hipF - 0.3, 1e-12);
  EXPECT_NEAR(q["RF_KFE"].get<double>(), kneeF - 0.6, 1e-12);
  EXPECT_NEAR(q["LH_HFE"].get<double>(), -hipF - 0.3, 1e-12);
  EXPECT_NEAR(q["LH_KFE"].get<double>(), -kneeF + 0.6, 1e-12);
  // rates: thigh forward at 4 rad/s, knee flexing and ab/ad toward +y at 2 rad/s (RF's ab/ad is (-))
  EXPECT_EQ(qd["RF_HFE"].get<double>(), -4.0);
  EXPECT_EQ(qd["LH_HFE"].get<double>(), -4.0);
  EXPECT_EQ(qd["RF_KFE"].get<double>(), -2.0);
  EXPECT_EQ(qd["LH_KFE"].get<double>(), 2.0);
  EXPECT_EQ(qd["RF_HAA"].get<double>(), -2.0);
  EXPECT_EQ(qd["LH_HAA"].get<double>(), 2.0);
  const Result d = run("dynamics --model " + kSrc + "/models/quadruped_b.urdf --state " + dir +
                       "/mid_stance_state.json --contacts LF_FOOT,RH_FOOT --json");
  ASSERT_EQ(d.code, 0) << d.out;
  EXPECT_LT(nlohmann::json::parse(d.out.substr(d.out.find('{')))["relative_error"]["closed"]["Lambda"].get<double>(),
            1e-7);
}

TEST(CliDynamics, MovingContactIsRefusedForTheClosedChain) {
  const std::string dir = tempDir("moving");
  ASSERT_EQ(run("verify --configs 1 --json --out " + dir).code, 0);
  auto st = nlohmann::json::parse(std::ifstream(dir + "/mid_stance_state.json"));
  st["joint_velocities"]["lf_knee"] = st["joint_velocities"]["lf_knee"].get<double>() + 1.0;
  write(dir + "/moving.json", st.dump());
  const Result r = run("dynamics --state " + dir + "/moving.json --contacts lf_foot,rh_foot --json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("moving.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("|J_c nu|"), std::string::npos) << r.out;
}

TEST(CliDynamics, BadInputsNameFileFieldAndExpectation) {
  const std::string dir = tempDir("bad");
  ASSERT_EQ(run("verify --configs 1 --json --out " + dir).code, 0);
  const auto good = nlohmann::json::parse(std::ifstream(dir + "/mid_stance_state.json"));
  struct Case {
    std::string name, contacts, expect;
    std::function<void(nlohmann::json&)> edit;
  };
  const std::vector<Case> cases = {
      {"unknown_joint", "lf_foot", "joint_positions.lf_elbow", [](auto& j) { j["joint_positions"]["lf_elbow"] = 0.1; }},
      {"missing_joint", "lf_foot", "joint_positions.rh_knee", [](auto& j) { j["joint_positions"].erase("rh_knee"); }},
      {"bad_quat", "lf_foot", "base_orientation_wxyz",
       [](auto& j) {
         j["base_orientation_wxyz"] = {2, 0, 0, 0};
       }},
      {"short_velocity", "lf_foot", "base_velocity_body",
       [](auto& j) {
         j["base_velocity_body"] = {0, 0, 0};
       }},
      {"unknown_key", "lf_foot", "colour", [](auto& j) { j["colour"] = "red"; }},
      {"unknown_frame", "lf_paw", "lf_paw", [](auto&) {}},
  };
  for (const auto& c : cases) {
    auto j = good;
    c.edit(j);
    const std::string path = dir + "/" + c.name + ".json";
    write(path, j.dump());
    const Result r = run("dynamics --state " + path + " --contacts " + c.contacts);
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.name << ": " << r.out;
  }
  write(dir + "/broken.json", "{ \"base_position\": [0, 0");
  Result r = run("dynamics --state " + dir + "/broken.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("broken.json"), std::string::npos) << r.out;
  r = run("dynamics --state " + dir + "/nothere.json");
  EXPECT_EQ(r.code, 2);
  r = run("dynamics --model " + dir + "/nothere.urdf --state " + dir + "/mid_stance_state.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("nothere.urdf"), std::string::npos) << r.out;
  r = run("dynamics --state " + dir + "/mid_stance_state.json --task-body lf_tail");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("lf_tail"), std::string::npos) << r.out;
}

// README's command table: bench reports the medians of every algorithm it names and writes the Fig. 8 family
// (CSV + PNG). The times are measurements (docs/dynamics.md "Timing"), so only their presence is asserted; the
// Fig. 8 FLOP estimates are deterministic, and docs/dynamics.md says the closed form grows faster than the
// recursive O(nd) algorithm in both families: their ratio must grow with the links.
TEST(CliBench, ReportsEveryMedianAndTheFigureEightFamily) {
  const std::string dir = tempDir("bench");
  const Result b = gaittune::testing::runCli("bench --json --seconds 0.02 --out " + dir, false);
  ASSERT_EQ(b.code, 0) << b.out;
  const auto j = nlohmann::json::parse(b.out);
  EXPECT_EQ(j["n"], 18);
  EXPECT_EQ(j["bodies"], 13);
  EXPECT_EQ(j["depth"], 4);
  for (const char* k : {"recursive_open", "recursive_closed", "closed_form_open", "closed_form_closed", "direct_open",
                        "direct_closed", "aba", "crba"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_GT(j[k].get<double>(), 0) << k;
  }
  for (const char* f : {"bench.json", "fig8_scaling.csv", "fig8_scaling.png"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  ASSERT_EQ(j["fig8"].size(), 14u);
  for (const char* family : {"links_in_legs", "legs_in_contact"}) {
    SCOPED_TRACE(family);
    double links = 0, ratio = 0;
    int points = 0;
    for (const auto& p : j["fig8"]) {
      if (p["family"] != family) continue;
      ++points;
      EXPECT_GT(p["links"].get<double>(), links);
      const double r = p["closed_form_flops"].get<double>() / p["recursive_flops"].get<double>();
      EXPECT_GT(r, ratio) << "links " << p["links"];
      links = p["links"].get<double>(), ratio = r;
    }
    EXPECT_EQ(points, 7);
  }
}

}  // namespace
