// Export: every format parses back (YAML, JSON, CSV) or compiles (the C++ header, built and run here with the
// system compiler) with exactly the numbers of the best file; a gain schedule gives one row per speed.
#include "gaittune/tune/export.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "tune_test_support.hpp"

namespace gaittune::tune {
namespace {

using namespace gaittune::tune::testing;

// A two-speed best file with distinct, awkward numbers (not representable in few digits), made in memory.
BestFile scheduleBest() {
  BestFile b;
  b.problemName = "schedule-test";
  b.problemFile = "/tmp/p.yaml";
  b.problemText =
      tinyProblemText({{"name: tiny", "name: schedule-test\nspeeds: [1.5, 2.5]"}, {"    speed_m_s: 1.0\n", ""}});
  b.problemHash = textHash(b.problemText);
  b.projectVersion = "0.1.0";
  b.controller = "osc-closed";
  b.algorithm = "LN_SBPLX";
  b.seed = 42;
  for (double v : {1.5, 2.5}) {
    BestStage s;
    s.speed = v;
    int k = 0;
    for (const auto& spec : ControllerParams::specs()) {
      // A value inside the bounds with 17 significant digits.
      const double x = spec.lo + (spec.hi - spec.lo) * std::fmod(0.1234567890123 * (++k) + v / 7, 1.0);
      s.params.set(spec.name, spec.isFlag() ? std::round(x) : x);
    }
    s.names = {"stance.k_roll"};
    s.values = {s.params.kRoll};
    b.stages.push_back(s);
  }
  return b;
}

double valueOf(const BestFile& b, size_t stage, const ExportEntry& e) { return b.stages[stage].params.get(e.param); }

TEST(Export, EntriesCoverEveryParameterOnce) {
  std::set<std::string> seen;
  for (const auto& e : exportEntries()) EXPECT_TRUE(seen.insert(e.param).second) << e.param;
  EXPECT_EQ(seen.size(), ControllerParams::specs().size());
  for (const auto& e : exportEntries()) EXPECT_FALSE(e.unit.empty()) << e.param;
}

TEST(Export, JsonParsesBackWithTheSameNumbers) {
  const BestFile b = scheduleBest();
  const auto j = nlohmann::json::parse(exportGains(b, ExportFormat::Json));
  EXPECT_EQ(j["schema_version"], kExportSchemaVersion);
  EXPECT_EQ(j["provenance"]["problem_hash"], b.problemHash);
  EXPECT_EQ(j["provenance"]["seed"], 42);
  EXPECT_EQ(j["speeds_m_s"], (std::vector<double>{1.5, 2.5}));
  for (const auto& e : exportEntries()) {
    const auto& g = j["parts"][e.part]["gains"][e.field];
    EXPECT_EQ(g["unit"], e.unit);
    for (size_t s = 0; s < 2; ++s) EXPECT_EQ(g["values"][s].get<double>(), valueOf(b, s, e)) << e.param;
  }
  EXPECT_TRUE(j["parts"]["stance_task"]["gains"]["k_roll"]["tuned"].get<bool>());
}

// The ROS 2 parameter file: a node named for the problem (or --node), the parameter names of the
// gaittune parameter files (step.k_vx), on/off flags as bool, every double with a point (rcl reads "0" as an integer
// and refuses it for a double parameter), the tuned values marked.
TEST(Export, YamlIsRosParametersNamedAsTheParamsFile) {
  BestFile b = scheduleBest();
  b.stages[0].params.yawPassive = false, b.stages[1].params.yawPassive = true;
  b.stages[0].params.groundMass = 0;  // an integral double: must still read as a double
  const std::string text = exportGains(b, ExportFormat::Yaml);
  const YAML::Node root = YAML::Load(text);
  ASSERT_TRUE(root["schedule_test"]) << "the node name from the problem name 'schedule-test'\n" << text;
  const YAML::Node p = root["schedule_test"]["ros__parameters"];
  ASSERT_TRUE(p);
  EXPECT_EQ(p["gaittune"]["schema_version"].as<int>(), kExportSchemaVersion);
  EXPECT_EQ(p["gaittune"]["seed"].Scalar(), "42");
  EXPECT_EQ(p["gaittune"]["speeds_m_s"].size(), 2u);
  EXPECT_FALSE(p["step_gains"]) << "no renamed groups";
  for (const auto& spec : ControllerParams::specs()) {
    const std::string name = spec.name;
    const YAML::Node n = p[name.substr(0, name.find('.'))][name.substr(name.find('.') + 1)];
    ASSERT_TRUE(n && n.IsSequence() && n.size() == 2) << name << ": one value per speed";
    for (size_t s = 0; s < 2; ++s) {
      const double v = b.stages[s].params.get(name);
      if (spec.isFlag()) {
        EXPECT_EQ(n[s].Scalar(), v == 1 ? "true" : "false") << name;
      } else {
        EXPECT_NE(n[s].Scalar().find('.'), std::string::npos) << name << " '" << n[s].Scalar() << "' reads as an int";
        EXPECT_EQ(n[s].as<double>(), v) << name;
      }
    }
  }
  EXPECT_EQ(p["stance"]["ground_mass"][0].Scalar(), "0.0");
  EXPECT_EQ(p["stance"]["yaw_passive"][0].Scalar(), "false");
  EXPECT_EQ(p["stance"]["yaw_passive"][1].Scalar(), "true");
  // "tuned" on exactly the tuned parameter's line (stance.k_roll, not hip.k_roll).
  std::istringstream lines(text);
  std::string group;
  int marked = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("    ", 0) == 0 && line.size() > 4 && line[4] != ' ' && line.back() == ':') group = line.substr(4);
    const bool t = line.find(", tuned") != std::string::npos;
    marked += t;
    EXPECT_EQ(t, group == "stance:" && line.rfind("      k_roll: ", 0) == 0) << line;
  }
  EXPECT_EQ(marked, 1);

  // One stage: plain scalars; --node names the node; a name ROS 2 refuses is an input error.
  BestFile one = b;
  one.stages.resize(1);
  const YAML::Node q = YAML::Load(exportGains(one, ExportFormat::Yaml, "trot_gains"))["trot_gains"]["ros__parameters"];
  ASSERT_TRUE(q);
  EXPECT_TRUE(q["stance"]["k_roll"].IsScalar());
  EXPECT_EQ(q["stance"]["k_roll"].as<double>(), one.stages[0].params.kRoll);
  EXPECT_EQ(q["step"]["k_vx"].as<double>(), one.stages[0].params.kVx);
  EXPECT_EQ(q["stance"]["yaw_passive"].as<bool>(), false);
  for (const char* bad : {"9lives", "a-b", "my node", "x.y"})
    EXPECT_THROW(exportGains(one, ExportFormat::Yaml, bad), InputError) << bad;
  EXPECT_EQ(rosNodeName("trot-3.6"), "trot_3_6");
  EXPECT_EQ(rosNodeName("3d"), "gaittune_3d");
}

TEST(Export, CsvHasOneRowPerSpeedWithTheSameNumbers) {
  const BestFile b = scheduleBest();
  const std::string d = freshDir("csv");
  io::writeFileAtomic(d + "/g.csv", exportGains(b, ExportFormat::Csv));
  const io::CsvTable t = io::readCsv(d + "/g.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][0], 1.5);
  EXPECT_EQ(t.rows[1][0], 2.5);
  for (const auto& e : exportEntries()) {
    const int c = t.column(e.part + "." + e.field + " (" + e.unit + ")");
    ASSERT_GE(c, 0) << e.param;
    for (size_t s = 0; s < 2; ++s) EXPECT_EQ(t.rows[s][c], valueOf(b, s, e)) << e.param;
  }
}

TEST(Export, CppHeaderCompilesAndHoldsTheSameNumbers) {
  const BestFile b = scheduleBest();
  const std::string d = freshDir("cpp");
  io::writeFileAtomic(d + "/gains.hpp", exportGains(b, ExportFormat::Cpp));
  // A program that prints every field through the struct (not a flat table), and checks constexpr-ness.
  std::ostringstream m;
  m << "#include <cstdio>\n#include <cstring>\n#include \"gains.hpp\"\n";
  m << "static_assert(gaittune_gains::kSchemaVersion == " << kExportSchemaVersion << ");\n";
  m << "static_assert(gaittune_gains::kGainCount == 2);\n";
  m << "static_assert(gaittune_gains::kGains[1].speed_m_s == 2.5);\n";
  m << "int main() {\n  using namespace gaittune_gains;\n";
  m << "  if (std::strcmp(kProvenance.problemHash, \"" << b.problemHash
    << "\") != 0 || kProvenance.seed != 42) return 3;\n";
  m << "  for (int s = 0; s < kGainCount; ++s) {\n    const Gains& g = kGains[s];\n";
  for (const auto& e : exportEntries()) m << "    std::printf(\"%.17g\\n\", g." << e.part << "." << e.field << ");\n";
  m << "  }\n}\n";
  io::writeFileAtomic(d + "/main.cpp", m.str());
  const char* cxx = std::getenv("CXX");
  const std::string compiler = cxx && *cxx ? cxx : "c++";
  ASSERT_EQ(
      run(compiler + " -std=c++17 -Wall -Wextra -Werror -o " + d + "/prog " + d + "/main.cpp > " + d + "/cc.log 2>&1"),
      0)
      << readText(d + "/cc.log") << "\n"
      << readText(d + "/gains.hpp");
  ASSERT_EQ(run(d + "/prog > " + d + "/out.txt"), 0);
  std::istringstream out(readText(d + "/out.txt"));
  for (size_t s = 0; s < 2; ++s)
    for (const auto& e : exportEntries()) {
      std::string line;
      ASSERT_TRUE(std::getline(out, line));
      EXPECT_EQ(std::strtod(line.c_str(), nullptr), valueOf(b, s, e)) << e.param << " stage " << s;
    }
}

TEST(Export, UnknownFormatIsAnInputError) { EXPECT_THROW(exportFormat("xml"), InputError); }

}  // namespace
}  // namespace gaittune::tune

namespace gaittune::tune {
namespace {
// Every format says which speeds' gains are feasible (no run fell, the cycle the problem asks for), so that the
// gains of a trot that falls cannot pass for a tuned one.
TEST(Export, EveryFormatMarksFeasibility) {
  BestFile b = scheduleBest();
  b.stages[0].feasible = true;
  b.stages[1].feasible = false;
  const auto j = nlohmann::json::parse(exportGains(b, ExportFormat::Json));
  EXPECT_EQ(j["feasible"], nlohmann::json::array({true, false}));
  const YAML::Node y = YAML::Load(exportGains(b, ExportFormat::Yaml));
  const YAML::Node f = y["schedule_test"]["ros__parameters"]["gaittune"]["feasible"];
  ASSERT_TRUE(f && f.IsSequence());
  EXPECT_TRUE(f[0].as<bool>());
  EXPECT_FALSE(f[1].as<bool>());
  std::istringstream csv(exportGains(b, ExportFormat::Csv));
  std::string head, row0, row1;
  std::getline(csv, head), std::getline(csv, row0), std::getline(csv, row1);
  EXPECT_EQ(head.rfind("speed_m_s,feasible,", 0), 0u) << head;
  EXPECT_EQ(row0.substr(row0.find(',') + 1, 2), "1,");
  EXPECT_EQ(row1.substr(row1.find(',') + 1, 2), "0,");
  EXPECT_NE(exportGains(b, ExportFormat::Cpp).find("kFeasible[kGainCount] = {true, false}"), std::string::npos);
}
}  // namespace
}  // namespace gaittune::tune
