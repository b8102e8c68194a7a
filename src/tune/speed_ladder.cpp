#include "gaittune/tune/speed_ladder.hpp"

#include <cmath>

#include "gaittune/control/trot_controller.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune::tune {

namespace {
// The scaled defaults trot `time` s at `speed` from each perturbed start without a fall; else fall says how the
// first start that fell did.
bool defaultsTrot(const Robot& robot, const ControllerParams& params, StanceMode mode, double speed,
                  const SpeedLadderOptions& o, std::string& fall) {
  for (int seed = 1; seed <= o.probeStarts; ++seed) {
    sim::Simulation s(robot.model, robot.config);
    TrotController c(robot.model, robot.config, params, mode, speed);
    sim::StartOptions start;
    start.perturbSeed = static_cast<std::uint64_t>(seed);
    sim::startRun(s, c, sim::startState(s, start));
    sim::SimulateOptions opt;
    opt.duration = o.probeTime;
    opt.record = false;
    opt.commandedSpeed = speed;
    const sim::SimulateSummary r = sim::simulate(s, c, opt, nullptr);
    if (r.fell) {
      fall = "perturbed start " + std::to_string(seed) + " fell after " + io::significant(r.survivedSeconds, 2) +
             " s: " + r.fallCause;
      return false;
    }
  }
  return true;
}
}  // namespace

SpeedLadder speedLadder(const Robot& robot, const ControllerParams& first, StanceMode mode, double top,
                        const SpeedLadderOptions& o) {
  const RobotScale sc = robotScale(robot);
  const ControllerParams params = first.scaledTo(sc.mass, sc.length, sc.height);
  const double lowest = std::sqrt(o.lowestFroude * 9.81 * sc.reach);
  std::vector<double> rungs;  // falling
  for (double v = top; v >= lowest || rungs.empty(); v /= o.ratio) rungs.push_back(v);
  SpeedLadder L;
  size_t start = rungs.size() - 1;
  for (size_t k = 0; k < rungs.size(); ++k) {
    if (defaultsTrot(robot, params, mode, rungs[k], o, L.lowestFall)) {
      start = k;
      L.startTrots = true;
      L.lowestFall.clear();
      break;
    }
    L.fellAt = rungs[k];
  }
  for (size_t k = start + 1; k-- > 0;) L.speeds.push_back(rungs[k]);
  return L;
}

std::string SpeedLadder::report() const {
  const auto shortest = [](double v) { return io::significant(v, 3); };
  std::string s = "the stages start at " + shortest(speeds.front()) + " m/s";
  if (!startTrots)
    return s + ": the scaled defaults fell at every speed probed (the first stage may end infeasible; at " +
           shortest(speeds.front()) + " m/s, " + lowestFall + ")";
  s += ", where the scaled defaults trot";
  if (fellAt > 0) s += " (they fell at " + shortest(fellAt) + " m/s)";
  return s;
}

}  // namespace gaittune::tune
