// A gain schedule over the command grid through the CLI: tune tunes one stage per grid point, the straight points
// first and each other point warm-started from its forward speed's straight one, and writes best.yaml, which loads
// as the grid schedule the controller interpolates; the runs of a lateral stage are commanded sideways; export
// writes the table over the grid as CSV and refuses the per-speed formats.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gaittune/control/gain_schedule.hpp"
#include "support/cli.hpp"

using gaittune::testing::freshTempDir;
using gaittune::testing::runCli;

namespace {
const std::string kSrc = GAITTUNE_SOURCE_DIR;

std::string read(const std::string& path) {
  std::ifstream f(path);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// The csv's rows as cells.
std::vector<std::vector<std::string>> csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) rows.back().push_back(c);
  }
  return rows;
}
}  // namespace

TEST(CliEnvelope, TunesEachGridPointWarmStartedAndWritesTheGridSchedule) {
  const std::string d = freshTempDir("envelope");
  std::ofstream(d + "/grid.yaml")
      << "name: grid\nmodel: " << kSrc << "/models/quadruped.urdf\ncontroller: osc-closed\nbase_params: " << kSrc
      << "/problems/params/hand.yaml\n"
         "parameters:\n  - {name: step.k_vx, bounds: [0.0, 0.3]}\n  - {name: stance.k_roll, bounds: [100, 5000], "
         "scale: log}\n"
         "envelope: {vx_m_s: [1.0, 1.4], vy_m_s: [0, 0.2]}\n"
         "scenarios:\n  - {name: walk, duration_s: 2, warmup_s: 1, perturb_seeds: [0]}\n"
         "objective: {survival: 100, speed_error: 10}\n"
         "optimizer: {algorithm: LN_SBPLX, max_evaluations: 3, initial_step: 0.2}\n";
  const auto r = runCli("tune --quiet " + d + "/grid.yaml --out " + d + "/out --threads 1");
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.out;
  // Tuning order: the straight points of rising speed, then the lateral ones.
  const YAML::Node best = YAML::LoadFile(d + "/out/best.yaml");
  ASSERT_EQ(best["stages"].size(), 4u) << r.out;
  const double want[4][2] = {{1.0, 0}, {1.4, 0}, {1.0, 0.2}, {1.4, 0.2}};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(best["stages"][k]["speed_m_s"].as<double>(), want[k][0]) << k;
    EXPECT_EQ(best["stages"][k]["lateral_m_s"].as<double>(), want[k][1]) << k;
    EXPECT_EQ(best["stages"][k]["yaw_rate_rad_s"].as<double>(), 0.0) << k;
  }
  EXPECT_NE(r.out.find("stage 2 (1 m/s, lateral 0.2 m/s, yaw 0 rad/s)"), std::string::npos) << r.out;
  // Warm starts: each stage's first call is the best of the stage it starts from (stage 2 from 0, 3 from 1).
  const auto conv = csv(read(d + "/out/convergence.csv"));
  ASSERT_GT(conv.size(), 1u);
  const auto& h = conv[0];
  const auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  ASSERT_LT(col("lateral_m_s"), h.size());
  ASSERT_LT(col("step.k_vx"), h.size());
  for (const auto& [stage, from] : {std::pair{2, 0}, std::pair{3, 1}}) {
    const std::string firstCall = [&] {
      for (size_t i = 1; i < conv.size(); ++i)
        if (conv[i][col("stage")] == std::to_string(stage)) return conv[i][col("step.k_vx")];
      return std::string();
    }();
    EXPECT_DOUBLE_EQ(std::stod(firstCall), best["stages"][from]["tuned"]["step.k_vx"].as<double>()) << stage;
  }
  // The runs of a lateral stage move sideways (left, +y), those of a straight one do not.
  EXPECT_LT(std::abs(best["stages"][0]["runs"][0]["summary"]["mean_speed_y"].as<double>()), 0.1);
  EXPECT_GT(best["stages"][2]["runs"][0]["summary"]["mean_speed_y"].as<double>(), 0.1);
  // The best loads as the grid schedule.
  const gaittune::GainSchedule g = gaittune::GainSchedule::load(d + "/out/best.yaml");
  EXPECT_EQ(g.axis(0), (std::vector<double>{1.0, 1.4}));
  EXPECT_EQ(g.axis(1), (std::vector<double>{0.0, 0.2}));
  EXPECT_TRUE(std::filesystem::exists(d + "/out/best_replay_1mps_0.2mps_0radps")) << r.out;
  // cycle of a lateral stage analyses the sideways trot its gains were tuned for, unless --command says otherwise.
  const std::string cycle = "cycle " + d + "/out/best.yaml --stage 3 --quick --json --no-plots --threads 1 --out ";
  const auto c = runCli(cycle + d + "/c3", false), cs = runCli(cycle + d + "/c3s --command 1.4,0,0", false);
  ASSERT_TRUE(c.code == 0 || c.code == 3) << c.out;
  ASSERT_TRUE(cs.code == 0 || cs.code == 3) << cs.out;
  const auto cj = nlohmann::json::parse(c.out), csj = nlohmann::json::parse(cs.out);
  EXPECT_EQ(cj["speed_m_s"].get<double>(), 1.4);
  EXPECT_EQ(cj["lateral_speed_m_s"].get<double>(), 0.2);
  EXPECT_EQ(csj["lateral_speed_m_s"].get<double>(), 0.0);
  EXPECT_NE(cj["settled_iterates"].dump(), csj["settled_iterates"].dump()) << "two different trots";
  // export: the table over the grid as CSV; the per-speed formats refused, naming the envelope.
  const auto e = runCli("export " + d + "/out/best.yaml --format csv -o " + d + "/gains.csv");
  ASSERT_EQ(e.code, 0) << e.out;
  const auto rows = csv(read(d + "/gains.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][1], "lateral_m_s");
  EXPECT_EQ(std::stod(rows[3][0]), 1.0);  // the rows in best.yaml's order: stage 2, (1 m/s, 0.2 m/s)
  EXPECT_EQ(std::stod(rows[3][1]), 0.2);
  const auto j = runCli("export " + d + "/out/best.yaml --format json -o " + d + "/gains.json");
  EXPECT_EQ(j.code, 2) << j.out;
  EXPECT_NE(j.out.find("envelope"), std::string::npos) << j.out;
  EXPECT_FALSE(std::filesystem::exists(d + "/gains.json"));
}
