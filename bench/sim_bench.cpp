// Real-time factor of the Bullet simulation with a controller in the loop (issue 3): simulated seconds per
// wall second for the quadruped standing and trotting, the closed-chain recursive operational-space algorithm
// (oscClosedRecursive, feet in contact pinned) evaluated every control step. Argument: solver iterations (the
// default settings), or the named settings.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "gaittune/control/controller_factory.hpp"
#include "gaittune/control/stand_controller.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune {
namespace {

const Robot& quadruped() {
  static const Robot q = io::loadRobot(std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.urdf");
  return q;
}

// Stand (the hop mode swings the knee set-points at 2 Hz; unused since the trot controller exists) plus the
// closed-chain operational-space quantities of the feet in contact, as the trot's stance controller will need.
class LoadedController final : public Controller {
 public:
  LoadedController(const Model& m, const RobotConfig& c, bool hop)
      : model_(m), config_(c), stand_(m, c), ws_(m), os_(m.nv), hop_(hop), groundMass_(groundMassHeuristic(m)) {
    frames_.reserve(c.feet.size());
  }
  std::string name() const override { return hop_ ? "hop+osc" : "stand+osc"; }
  void reset(const RobotState& x, double t) override { stand_.reset(x, t); }
  void compute(double t, const RobotState& x, const ContactReadings& cr, Commands& out) override {
    stand_.compute(t, x, cr, out);
    if (hop_)
      for (int k = 0; k < out.kneeDelta.size(); ++k) out.kneeDelta[k] += 0.35 * std::sin(2 * M_PI * 2.0 * t);
    frames_.clear();
    for (size_t k = 0; k < cr.feet.size(); ++k)
      if (cr.feet[k].inContact) frames_.push_back(config_.feet[k]);
    oscClosedRecursive(model_, ws_, x.q, x.nu, frames_, groundMass_, os_);
    benchmark::DoNotOptimize(os_.b);
  }

 private:
  const Model& model_;
  const RobotConfig& config_;
  StandController stand_;
  DynamicsWorkspace ws_;
  OperationalSpace os_;
  bool hop_;
  double groundMass_;
  std::vector<int> frames_;
};

// options: the simulation settings; iterations > 0 overrides their solver iterations. The controller runs once a
// simulation step.
void run(benchmark::State& state, bool trot, sim::SimOptions opt, int iterations) {
  const Robot& q = quadruped();
  if (iterations > 0) opt.solverIterations = iterations;
  const double rate = 1 / opt.dt;
  double simulated = 0, wall = 0, bullet = 0, ctrl = 0, drift = 0, grf = 0, pen = 0;
  for (auto _ : state) {
    sim::Simulation sim(q.model, q.config, opt);
    // standing: PD stand + the closed-chain quantities every step; trotting: the osc-closed trot controller at
    // 1.5 m/s with the hand-set parameters (Table 2 and Eq. 55 every stance control step)
    std::unique_ptr<Controller> ctl;
    if (trot) {
      const ControllerContext ctx{q.model, sim.config(), rate,
                                  std::string(GAITTUNE_SOURCE_DIR) + "/problems/params/hand.yaml", 1.5};
      ctl = makeController("osc-closed", ctx);
    } else {
      ctl = std::make_unique<LoadedController>(q.model, sim.config(), false);
    }
    sim::StartOptions start;
    sim::startRun(sim, *ctl, sim::startState(sim, start));
    sim::SimulateOptions so;
    so.duration = 5;
    so.controlRate = rate;
    so.record = false;
    so.commandedSpeed = trot ? 1.5 : 0.0;
    const auto s = sim::simulate(sim, *ctl, so, nullptr);
    simulated += s.survivedSeconds;
    wall += s.wallSeconds;
    bullet += s.bulletSeconds;
    ctrl += s.controllerSeconds;
    drift = s.footDriftMax;
    grf = s.grfZOverMg;
    pen = s.maxPenetration;
    if (s.fell) state.SkipWithError("fell");
  }
  state.counters["rtf"] = simulated / wall;
  // per millisecond simulated (a step at dt = 1 ms; two control steps' worth at 2 ms)
  state.counters["bullet_us"] = 1e6 * bullet / (simulated * 1000);
  state.counters["ctrl_us"] = 1e6 * ctrl / (simulated * 1000);
  state.counters["drift_mm"] = drift * 1e3;
  state.counters["grf_mg"] = grf;
  state.counters["pen_mm"] = pen * 1e3;
}

// What every run of a tuning evaluation pays before its first step: a Bullet world with the robot, its colliders
// and the ground (the tiny and trot problems build one per run, 4 to 64 per evaluation).
void BM_SimulationConstruction(benchmark::State& state) {
  const Robot& q = quadruped();
  const sim::SimOptions opt;
  for (auto _ : state) {
    sim::Simulation sim(q.model, q.config, opt);
    benchmark::DoNotOptimize(&sim);
  }
}
BENCHMARK(BM_SimulationConstruction)->Unit(benchmark::kMicrosecond);

void BM_RealTimeFactorStanding(benchmark::State& s) { run(s, false, {}, static_cast<int>(s.range(0))); }
void BM_RealTimeFactorTrotting(benchmark::State& s) { run(s, true, {}, static_cast<int>(s.range(0))); }
// The named settings side by side in one run (docs/simulation.md, "Fast and accurate settings").
void BM_RealTimeFactorSettings(benchmark::State& s, bool trot, bool fast) {
  run(s, trot, fast ? sim::SimOptions::fast() : sim::SimOptions::accurate(), 0);
}
BENCHMARK_CAPTURE(BM_RealTimeFactorSettings, standing_accurate, false, false)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_RealTimeFactorSettings, standing_fast, false, true)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_RealTimeFactorSettings, trotting_accurate, true, false)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_RealTimeFactorSettings, trotting_fast, true, true)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_RealTimeFactorStanding)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(30)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK(BM_RealTimeFactorTrotting)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(30)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
}  // namespace gaittune
