// ControllerParams: YAML parsing with clear errors (file, field, what was expected), get/set by name with
// bounds, the committed parameter files load, YAML round trip.
#include "gaittune/control/controller_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/io/robot_file.hpp"
#include "support/temp_dir.hpp"

namespace gaittune {
namespace {

const std::string kSrc = GAITTUNE_SOURCE_DIR;

// Expects an InputError naming file and field, its message containing `what`.
void expectError(const std::string& yaml, const std::string& field, const std::string& what) {
  try {
    ControllerParams::fromYamlString(yaml, "bad.yaml");
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ControllerParams, WrongKeysAndValuesFailClearly) {
  expectError("stance:\n  w_wq: 3\n", "stance.w_wq", "a known parameter of group 'stance'");
  expectError("stanse:\n  w_wx: 3\n", "stanse", "a parameter group");
  expectError("stance:\n  w_wx: -1\n", "stance.w_wx", "a value in [0.01, 100]");
  expectError("stance:\n  k_roll: fast\n", "stance.k_roll", "a number");
  expectError("stance:\n  k_roll: [1, 2]\n", "stance.k_roll", "a number");
  expectError("stance:\n  k_roll: .nan\n", "stance.k_roll", "a value in");
  expectError("stance: 3\n", "stance", "a map");
  expectError("[1, 2]\n", "", "a map of parameter groups");
  expectError("stance: {w_wx: 1\n", "line 2, column 1", "valid YAML");  // the strict reader names where
}

TEST(ControllerParams, WrongFileFailsThroughTheFactory) {
  const std::string path = gaittune::testing::uniqueTempDir("params") + "/wrong_key.yaml";
  std::ofstream(path) << "swing:\n  kp_hipp: 100\n";
  const std::string urdf = kSrc + "/models/quadruped.urdf";
  Model model = loadUrdf(urdf);
  const RobotConfig cfg = io::loadRobotConfig(io::robotConfigPathFor(urdf), model);
  ControllerContext ctx{model, cfg, 1000, path, 1.0};
  try {
    makeController("osc-closed", ctx);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), "swing.kp_hipp");
  }
  ctx.paramsFile = gaittune::testing::uniqueTempDir("params_missing") + "/does_not_exist.yaml";
  EXPECT_THROW(makeController("hip-torque", ctx), InputError);
}

TEST(ControllerParams, GetSetByNameWithinBounds) {
  ControllerParams p;
  const auto names = ControllerParams::names();
  EXPECT_EQ(names.size(), ControllerParams::specs().size());
  for (const auto& s : ControllerParams::specs()) {
    EXPECT_LT(s.lo, s.hi) << s.name;
    const double def = p.get(s.name);
    EXPECT_GE(def, s.lo) << s.name << ": default inside its bounds";
    EXPECT_LE(def, s.hi) << s.name;
    if (s.isFlag()) {
      for (double v : {0.0, 1.0}) {
        p.set(s.name, v);
        EXPECT_EQ(p.get(s.name), v) << s.name;
        EXPECT_EQ(p.*(s.flag), v == 1) << s.name;
      }
      EXPECT_THROW(p.set(s.name, 0.5), InputError) << s.name << ": an on/off switch is 0 or 1";
      continue;
    }
    const double mid = 0.5 * (s.lo + s.hi);
    p.set(s.name, mid);
    EXPECT_EQ(p.get(s.name), mid) << s.name;
    EXPECT_EQ(p.*(s.field), mid) << s.name;
  }
  EXPECT_THROW(p.set("stance.w_wx", 1000), InputError);
  EXPECT_THROW(p.set("nope", 1), InputError);
  EXPECT_THROW(p.get("stance"), InputError);
  double w[6];
  ControllerParams q;
  q.set("stance.w_vy", 3);
  q.taskWeights(w);
  EXPECT_EQ(w[4], 3);
}

// hand.yaml writes the defaults out: one set of numbers, two places, kept equal here.
TEST(ControllerParams, TheHandSetFileIsTheDefaults) {
  const ControllerParams hand = ControllerParams::load(kSrc + "/problems/params/hand.yaml"), defaults;
  for (const auto& s : ControllerParams::specs()) EXPECT_EQ(hand.value(s), defaults.value(s)) << s.name;
}

TEST(ControllerParams, CommittedFilesLoadAndRoundTrip) {
  const ControllerParams hand = ControllerParams::load(kSrc + "/problems/params/hand.yaml");
  double w[6];
  hand.taskWeights(w);
  EXPECT_EQ(std::vector<double>(w, w + 6), (std::vector<double>{10, 10, 1, 1, 1, 1}));
  const ControllerParams lat = ControllerParams::load(kSrc + "/problems/params/hand_lateral.yaml");
  lat.taskWeights(w);
  EXPECT_EQ(std::vector<double>(w, w + 6), (std::vector<double>{2, 2, 1, 1, 3, 1}));
  ControllerParams p;
  p.set("step.k_vx", 0.123456789012345);
  const ControllerParams back = ControllerParams::fromYamlString(p.toYaml(), "roundtrip");
  for (const auto& n : ControllerParams::names()) EXPECT_EQ(back.get(n), p.get(n)) << n;
  EXPECT_THROW(ControllerParams::load(kSrc + "/problems/params/none.yaml"), InputError);
}

// problems/params/README.md's parameter table is the user's reference for names, units, defaults and the box the
// tuner and the file reader enforce: every parameter once, each column as the code has it.
TEST(ControllerParams, TheReadmeTableListsEveryParameterWithItsUnitDefaultAndBounds) {
  std::ifstream in(kSrc + "/problems/params/README.md");
  ASSERT_TRUE(in.good());
  const std::regex row(R"(^\| `([a-z_]+\.[a-z_]+)` \| ([^|]+) \| ([^|]+) \| \[([^,]+), ([^\]]+)\] \|)");
  std::map<std::string, int> seen;
  const ControllerParams defaults;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const std::string name = m[1];
    ++seen[name];
    const auto& s = ControllerParams::spec(name);  // throws on a documented name the code does not know
    auto trim = [](std::string v) {
      while (!v.empty() && v.back() == ' ') v.pop_back();
      while (!v.empty() && v.front() == ' ') v.erase(v.begin());
      return v;
    };
    EXPECT_EQ(trim(m[2]), s.unit) << name;
    if (s.isFlag())
      EXPECT_EQ(trim(m[3]), defaults.yamlValue(s)) << name;
    else
      EXPECT_EQ(std::stod(m[3]), defaults.get(name)) << name;
    EXPECT_EQ(std::stod(m[4]), s.lo) << name;
    EXPECT_EQ(std::stod(m[5]), s.hi) << name;
  }
  for (const auto& n : ControllerParams::names()) EXPECT_EQ(seen[n], 1) << n << " rows in problems/params/README.md";
}

}  // namespace
}  // namespace gaittune
