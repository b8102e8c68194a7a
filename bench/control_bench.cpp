// The trot controller's control step (issue 4): phase machine, step planner, swing servos, closed-chain recursive
// operational-space quantities (Table 2) and Eq. 55's truncated SVD, on recorded mid-stance states of a trot.
// The paper: 13.1 us (algorithm) + 12.6 us (the rest of the controller) on a 2014 laptop.
#include <benchmark/benchmark.h>

#include "gaittune/control/trot_controller.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune {
namespace {

struct Recorded {
  Robot robot = io::loadRobot(std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.urdf");
  std::vector<RobotState> states;
  std::vector<ContactReadings> contacts;
  std::vector<double> times;
  Recorded() {
    // Two seconds of a 1.5 m/s trot: every control input, replayed below.
    sim::Simulation s(robot.model, robot.config);
    TrotController c(robot.model, robot.config, ControllerParams{}, StanceMode::OscClosed, 1.5);
    sim::startRun(s, c, sim::startState(s, {}));
    sim::SimulateOptions opt;
    opt.duration = 2.0;
    opt.onStep = [&](const sim::Simulation& x) {
      states.push_back(x.state());
      contacts.push_back(x.contacts());
      times.push_back(x.time());
      return true;
    };
    sim::simulate(s, c, opt);
  }
};
const Recorded& recorded() {
  static const Recorded r;
  return r;
}

// The whole control step, replaying the recorded inputs in order (the phase machine sees a real gait).
void BM_TrotControlStep(benchmark::State& st, StanceMode mode) {
  const Recorded& r = recorded();
  TrotController c(r.robot.model, r.robot.config, ControllerParams{}, mode, 1.5);
  Commands cmd;
  cmd.resize(r.robot.model, r.robot.config);
  size_t i = 0;
  c.reset(r.states[0], r.times[0]);
  long active = 0;
  for (auto _ : st) {
    c.compute(r.times[i], r.states[i], r.contacts[i], cmd);
    active += c.stance().active;
    benchmark::DoNotOptimize(cmd.tau.data());
    if (++i == r.states.size()) {
      i = 0;
      st.PauseTiming();
      c.reset(r.states[0], r.times[0]);
      st.ResumeTiming();
    }
  }
  st.counters["torso_control_share"] = static_cast<double>(active) / st.iterations();
}
BENCHMARK_CAPTURE(BM_TrotControlStep, osc_closed, StanceMode::OscClosed);
BENCHMARK_CAPTURE(BM_TrotControlStep, osc_open, StanceMode::OscOpen);
BENCHMARK_CAPTURE(BM_TrotControlStep, hip_torque, StanceMode::HipTorque);

// The closed-chain algorithm alone on the stance states (the paper's 13.1 us part).
void BM_OscClosedStancePair(benchmark::State& st) {
  const Recorded& r = recorded();
  DynamicsWorkspace ws(r.robot.model);
  OperationalSpace os(r.robot.model.nv);
  const double M = groundMassHeuristic(r.robot.model);
  const int frames[2] = {r.robot.config.feet[0], r.robot.config.feet[3]};
  size_t i = r.states.size() / 2;
  for (auto _ : st) {
    oscClosedRecursive(r.robot.model, ws, r.states[i].q, r.states[i].nu, frames, M, os);
    benchmark::DoNotOptimize(os.b.data());
    if (++i == r.states.size()) i = 0;
  }
}
BENCHMARK(BM_OscClosedStancePair);

// Eq. 55 alone: the weighted truncated SVD solve of a 6 x 4 stance matrix.
void BM_Eq55Solve(benchmark::State& st) {
  StanceMatrix A(6, 4);
  A.setRandom();
  Eigen::Matrix<double, 6, 1> rhs;
  rhs.setRandom();
  const double w[6] = {10, 10, 1, 1, 1, 1};
  StanceVector x;
  for (auto _ : st) {
    benchmark::DoNotOptimize(weightedTruncatedSolve(A, rhs, w, 0.01, x));
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_Eq55Solve);

}  // namespace
}  // namespace gaittune
