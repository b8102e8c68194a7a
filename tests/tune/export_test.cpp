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
      s.params.set(spec.name, x);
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

TEST(Export, YamlIsRosParametersWithTheSameNumbers) {
  const BestFile b = scheduleBest();
  const YAML::Node root = YAML::Load(exportGains(b, ExportFormat::Yaml));
  const YAML::Node p = root["gaittune_gains"]["ros__parameters"];
  ASSERT_TRUE(p);
  EXPECT_EQ(p["schema_version"].as<int>(), kExportSchemaVersion);
  EXPECT_EQ(p["speeds_m_s"].size(), 2u);
  for (const auto& e : exportEntries()) {
    // (yaml-cpp's Node::operator= writes into the tree: look up into a fresh node.)
    const YAML::Node part = p[e.part];
    const auto dot = e.field.find('.');
    const YAML::Node n =
        dot == std::string::npos ? part[e.field] : part[e.field.substr(0, dot)][e.field.substr(dot + 1)];
    ASSERT_TRUE(n.IsSequence()) << e.param << ": one value per speed";
    for (size_t s = 0; s < 2; ++s) EXPECT_EQ(n[s].as<double>(), valueOf(b, s, e)) << e.param;
  }
  // A single stage gives plain scalars (ROS double parameters).
  BestFile one = b;
  one.stages.resize(1);
  const YAML::Node q = YAML::Load(exportGains(one, ExportFormat::Yaml))["gaittune_gains"]["ros__parameters"];
  EXPECT_TRUE(q["stance_task"]["k_roll"].IsScalar());
  EXPECT_EQ(q["stance_task"]["k_roll"].as<double>(), one.stages[0].params.kRoll);
  EXPECT_EQ(q["swing_servo"]["hip"]["kp"].as<double>(), one.stages[0].params.kpHip);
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
