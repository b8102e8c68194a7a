// Courses end to end: `simulate --commands` drives a course for its own duration and writes the tracking figures
// and course.png; `replay --commands` drives a tuned best on a course (the run scored as steered) beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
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

// problems/tiny.yaml tuned for one evaluation into d/study (its best.yaml); the tune's exit code.
int tuneTiny(const std::string& d) {
  std::string text = gaittune::io::readFile(kSrc + "/problems/tiny.yaml");
  text = std::regex_replace(text, std::regex("model: .*"), "model: " + kSrc + "/models/quadruped.urdf");
  text = std::regex_replace(text, std::regex("base_params: .*"), "base_params: " + kSrc + "/problems/params/hand.yaml");
  std::ofstream(d + "/tiny.yaml") << text;
  return runCli("tune " + d + "/tiny.yaml --budget 1 --quiet --out " + d + "/study").code;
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
  ASSERT_EQ(tuneTiny(d), 0);
  const auto r = runCli("replay " + d + "/study/best.yaml --commands " + writeCourse(d) + " --no-report");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("replay course: tracking"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(gaittune::io::readFile(d + "/study/replay_course/summary.json"));
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 6);
  EXPECT_TRUE(j["track_wz_rms_rad_s"].is_number());
}

// simulate --perturb-seed K starts from the perturbed stand pose a problem's perturb_seeds K gives its runs (a
// replay of seed K), so that a gain schedule, which only simulate drives, can be run from the tuner's starts.
TEST(CourseCli, SimulatePerturbSeedStartsWhereTheTunersSeedDoes) {
  const std::string d = freshTempDir("perturb_seed");
  ASSERT_EQ(tuneTiny(d), 0);
  ASSERT_EQ(
      runCli("replay " + d + "/study/best.yaml --perturb-seed 3 --duration 0.1 --no-report --out " + d + "/r3").code,
      0);
  const std::string sim =
      "simulate --params " + kSrc + "/problems/params/hand.yaml --speed 1 --duration 0.1 --no-plots";
  ASSERT_EQ(runCli(sim + " --perturb-seed 3 --out " + d + "/s3").code, 0);
  ASSERT_EQ(runCli(sim + " --out " + d + "/s0").code, 0);
  // The joint angles and rates of the first row (the start state).
  auto start = [](const std::string& csv) {
    std::istringstream in(gaittune::io::readFile(csv));
    std::string head, row;
    std::getline(in, head);
    std::getline(in, row);
    std::istringstream h(head), r(row);
    std::string name, cell, joints;
    while (std::getline(h, name, ',') && std::getline(r, cell, ','))
      if (name.rfind("q_", 0) == 0 || name.rfind("qd_", 0) == 0) joints += name + "=" + cell + " ";
    return joints;
  };
  const std::string s3 = start(d + "/s3/trajectory.csv");
  ASSERT_FALSE(s3.empty());
  EXPECT_EQ(s3, start(d + "/r3/trajectory.csv")) << "the tuner's start of seed 3";
  EXPECT_NE(s3, start(d + "/s0/trajectory.csv")) << "seed 3 is perturbed";
  EXPECT_EQ(nlohmann::json::parse(gaittune::io::readFile(d + "/s3/summary.json"))["perturb_seed"].get<int>(), 3);
}
