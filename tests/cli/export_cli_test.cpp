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


TEST(ExportCli, AnInfeasibleBestIsRefusedUnlessForced) {
  const std::string d = freshTempDir("export");
  std::string text = gaittune::io::readFile(kSrc + "/problems/tiny.yaml");
  text = std::regex_replace(text, std::regex("model: .*"), "model: " + kSrc + "/models/quadruped.urdf");
  text = std::regex_replace(text, std::regex("base_params: .*"), "base_params: " + kSrc + "/problems/params/hand.yaml");
  std::ofstream(d + "/tiny.yaml") << text;
  ASSERT_EQ(runCli("tune " + d + "/tiny.yaml --budget 2 --quiet --out " + d + "/study").code, 0);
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

}  // namespace
