// gaittune export refuses the gains of an infeasible best (a trot that falls, or not the cycle its problem asks for)
// unless --force, which writes them marked feasible: false; nothing is written on a refusal.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "gaittune/io/files.hpp"
#include "support/cli.hpp"

namespace {

namespace fs = std::filesystem;
using gaittune::testing::freshTempDir;
using gaittune::testing::runCli;
const std::string kSrc = GAITTUNE_SOURCE_DIR;

// problems/tiny.yaml tuned for 2 evaluations into d/study (its best.yaml feasible: the hand-set trot at 1.5 m/s).
void tuneTiny(const std::string& d) {
  std::string text = gaittune::io::readFile(kSrc + "/problems/tiny.yaml");
  text = std::regex_replace(text, std::regex("model: .*"), "model: " + kSrc + "/models/quadruped.urdf");
  text = std::regex_replace(text, std::regex("base_params: .*"), "base_params: " + kSrc + "/problems/params/hand.yaml");
  std::ofstream(d + "/tiny.yaml") << text;
  ASSERT_EQ(runCli("tune " + d + "/tiny.yaml --budget 2 --quiet --out " + d + "/study").code, 0);
}

TEST(ExportCli, AnInfeasibleBestIsRefusedUnlessForced) {
  const std::string d = freshTempDir("export");
  ASSERT_NO_FATAL_FAILURE(tuneTiny(d));
  const std::string best = gaittune::io::readFile(d + "/study/best.yaml");
  ASSERT_NE(best.find("feasible: true"), std::string::npos);
  const auto ok = runCli("export " + d + "/study/best.yaml --format json -o " + d + "/ok.json");
  ASSERT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(gaittune::io::readFile(d + "/ok.json").find("\"feasible\": [\n    true\n  ]"), std::string::npos);
  // The same best, infeasible.
  std::ofstream(d + "/bad.yaml") << std::regex_replace(best, std::regex("feasible: true"), "feasible: false");
  const auto no = runCli("export " + d + "/bad.yaml --format yaml -o " + d + "/bad_gains.yaml");
  EXPECT_EQ(no.code, 3) << no.out;
  EXPECT_NE(no.out.find("INFEASIBLE"), std::string::npos) << no.out;
  EXPECT_NE(no.out.find("--force"), std::string::npos) << no.out;
  EXPECT_FALSE(fs::exists(d + "/bad_gains.yaml"));
  const auto forced = runCli("export " + d + "/bad.yaml --format yaml --force -o " + d + "/bad_gains.yaml");
  ASSERT_EQ(forced.code, 0) << forced.out;
  EXPECT_NE(gaittune::io::readFile(d + "/bad_gains.yaml").find("feasible: [false]"), std::string::npos);
}

// Gains back in: the ROS 2 parameter file and the JSON that export writes read back as --params, giving the same
// controller as the best.yaml they came from (the same trajectory, byte for byte); a damaged value is refused naming
// the file and the field (exit 2).
TEST(ExportCli, ExportedGainsReadBackAsTheSameController) {
  const std::string d = freshTempDir("export_back");
  ASSERT_NO_FATAL_FAILURE(tuneTiny(d));
  auto simulate = [&](const std::string& params, const std::string& out) {
    const auto r = runCli("simulate --params " + params + " --speed 1.5 --duration 2 --out " + d + "/" + out);
    EXPECT_EQ(r.code, 0) << r.out;
    return gaittune::io::readFile(d + "/" + out + "/trajectory.csv");
  };
  const std::string reference = simulate(d + "/study/best.yaml", "from_best");
  ASSERT_GT(reference.size(), 1000u);
  for (const char* format : {"yaml", "json"}) {
    SCOPED_TRACE(format);
    const std::string gains = d + "/gains." + format;
    ASSERT_EQ(runCli("export " + d + "/study/best.yaml --format " + format + " -o " + gains).code, 0);
    EXPECT_EQ(simulate(gains, std::string("from_") + format), reference);
  }
  // A damaged ROS 2 file: the field it names, and nothing run.
  const std::string ros = gaittune::io::readFile(d + "/gains.yaml");
  std::ofstream(d + "/bad.yaml") << std::regex_replace(ros, std::regex("kp_hip: [^ ]*"), "kp_hip: fast",
                                                       std::regex_constants::format_first_only);
  const auto bad = runCli("simulate --params " + d + "/bad.yaml --speed 1.5 --duration 2 --out " + d + "/bad");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("bad.yaml"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("swing.kp_hip"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(d + "/bad/trajectory.csv"));
}

}  // namespace
