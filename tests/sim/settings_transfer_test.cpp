// The fast and the accurate simulation settings (SimOptions::fast / accurate) against each other on tuned trots:
// a trot tuned with one survives ten perturbed starts with the other, at the speed it runs with its own, and tracks
// its torso roll and pitch within the paper's 0.1 deg with both. The two files: problems/params/trot-3.6.yaml
// (tuned with the default, accurate settings) and problems/params/trot-3.6-fast.yaml (tuned with the fast ones,
// docs/simulation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <exception>
#include <thread>
#include <vector>

#include "gaittune/control/controller_factory.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune {
namespace {

const std::string kSrc = GAITTUNE_SOURCE_DIR;
constexpr double kSpeed = 3.6;
constexpr int kSeeds = 10;  // perturbed starts 101 .. 110

struct TrotRun {
  bool fell = true;
  double speed = NAN, tracking = NAN;  // mean forward speed; RMS of the stance roll and pitch errors (deg)
};

// The trot of `params` at 3.6 m/s from perturbed start 101 + k, for each k, with `options` and the controller
// called once a simulation step; the runs on two threads (each in a world of its own).
std::vector<TrotRun> perturbedStarts(const Robot& robot, const std::string& params, const sim::SimOptions& options,
                                     double duration) {
  std::vector<TrotRun> out(kSeeds);
  auto work = [&](int first) {
    for (int k = first; k < kSeeds; k += 2) {
      sim::Simulation s(robot.model, robot.config, options);
      const double rate = 1 / options.dt;
      auto c = makeController("osc-closed", ControllerContext{robot.model, s.config(), rate, params, kSpeed});
      sim::StartOptions start;
      start.perturbSeed = 101 + k;
      sim::startRun(s, *c, sim::startState(s, start));
      sim::SimulateOptions so;
      so.duration = duration;
      so.controlRate = rate;
      so.commandedSpeed = kSpeed;
      so.record = false;
      const sim::SimulateSummary r = sim::simulate(s, *c, so);
      out[k] = {r.fell, r.meanSpeedX,
                std::sqrt(0.5 * (r.stanceRollErrRmsDeg * r.stanceRollErrRmsDeg +
                                 r.stancePitchErrRmsDeg * r.stancePitchErrRmsDeg))};
    }
  };
  std::exception_ptr failed;
  std::thread other([&] {
    try {
      work(1);
    } catch (...) {
      failed = std::current_exception();
    }
  });
  work(0);
  other.join();
  if (failed) std::rethrow_exception(failed);
  return out;
}

class SettingsTransfer : public ::testing::TestWithParam<const char*> {};

TEST_P(SettingsTransfer, ATunedTrotRunsWithTheOtherSettings) {
  const Robot robot = io::loadRobot(kSrc + "/models/quadruped.urdf");
  const std::string params = kSrc + "/problems/params/" + GetParam();
  const double duration = 20;  // s; scored after the first 5
  const std::vector<TrotRun> accurate = perturbedStarts(robot, params, sim::SimOptions::accurate(), duration);
  const std::vector<TrotRun> fast = perturbedStarts(robot, params, sim::SimOptions::fast(), duration);
  for (int k = 0; k < kSeeds; ++k) {
    SCOPED_TRACE("perturbed start " + std::to_string(101 + k));
    EXPECT_FALSE(accurate[k].fell);
    EXPECT_FALSE(fast[k].fell);
    if (accurate[k].fell || fast[k].fell) continue;
    std::printf("  seed %d: accurate %.4f m/s, %.4f deg; fast %.4f m/s, %.4f deg\n", 101 + k, accurate[k].speed,
                accurate[k].tracking, fast[k].speed, fast[k].tracking);
    // Both within the paper's 0.1 deg (Fig. 9) and at the same speed. The tracking itself differs by the settings,
    // not by which one the trot was tuned with: both trots track 20-40 % better with the fast ones (docs/results.md).
    EXPECT_LT(fast[k].tracking, 0.1);
    EXPECT_LT(accurate[k].tracking, 0.1);
    EXPECT_NEAR(fast[k].speed, accurate[k].speed, 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(TunedTrots, SettingsTransfer, ::testing::Values("trot-3.6.yaml", "trot-3.6-fast.yaml"),
                         [](const auto& info) {
                           return std::string(info.param).find("fast") != std::string::npos
                                      ? std::string("TunedFast")
                                      : std::string("TunedAccurate");
                         });

}  // namespace
}  // namespace gaittune
