// Courses end to end: `simulate --commands` drives a course for its own duration and writes the tracking figures
// and course.png; `replay --commands` drives a tuned best on a course (the run scored as steered) beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "gaittune/io/files.hpp"
#include "support/cli.hpp"

using gaittune::testing::freshTempDir;
using gaittune::testing::runCli;
namespace fs = std::filesystem;
const std::string kSrc = GAITTUNE_SOURCE_DIR;

namespace {

// A 6 s course: 2 s straight at 1 m/s, then a heading of 30 degrees to turn onto.
std::string writeCourse(const std::string& d) {
  const std::string p = d + "/course.yaml";
  std::ofstream(p) << "name: short\nduration_s: 6\ncommands:\n  - {t: 0, vx: 1}\n  - {t: 2, vx: 1, heading_deg: 30}\n";
  return p;
}

}  // namespace

TEST(CourseCli, SimulateDrivesACourseForItsDurationWithTrackingFigures) {
  const std::string d = freshTempDir("course_sim");
  const auto r = runCli("simulate --params " + kSrc + "/problems/params/hand.yaml --commands " + writeCourse(d) +
                        " --out " + d + "/sim");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("running osc-closed"), std::string::npos) << "a course asks for the trot: " << r.out;
  const auto j = nlohmann::json::parse(gaittune::io::readFile(d + "/sim/summary.json"));
  EXPECT_FALSE(j["fell"].get<bool>());
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 6);  // the course's duration
  for (const char* k :
       {"track_vx_rms_m_s", "track_vy_rms_m_s", "track_wz_rms_rad_s", "heading_error_end_deg", "path_deviation_end_m"})
    EXPECT_TRUE(j[k].is_number()) << k;
  EXPECT_TRUE(fs::exists(d + "/sim/course.csv"));
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) EXPECT_TRUE(fs::exists(d + "/sim/course.png"));
}

TEST(CourseCli, ReplayDrivesATunedBestOnACourse) {
  const std::string d = freshTempDir("course_replay");
  std::string text = gaittune::io::readFile(kSrc + "/problems/tiny.yaml");
  text = std::regex_replace(text, std::regex("model: .*"), "model: " + kSrc + "/models/quadruped.urdf");
  text = std::regex_replace(text, std::regex("base_params: .*"), "base_params: " + kSrc + "/problems/params/hand.yaml");
  std::ofstream(d + "/tiny.yaml") << text;
  ASSERT_EQ(runCli("tune " + d + "/tiny.yaml --budget 1 --quiet --out " + d + "/study").code, 0);
  const auto r = runCli("replay " + d + "/study/best.yaml --commands " + writeCourse(d) + " --no-report");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("replay course: tracking"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(gaittune::io::readFile(d + "/study/replay_course/summary.json"));
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 6);
  EXPECT_TRUE(j["track_wz_rms_rad_s"].is_number());
}
