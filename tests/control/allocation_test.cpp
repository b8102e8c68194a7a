// The control step allocates nothing (preallocated workspaces, fixed-size Eigen): global operator new is counted
// while the three trot controllers replay a recorded trot.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "gaittune/control/trot_controller.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"
#include "gaittune/sim/robot_config.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"

namespace {
std::atomic<long> gNews{0};
}
void* operator new(std::size_t n) {
  ++gNews;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace gaittune {
namespace {

TEST(ControlStep, DoesNotAllocate) {
  const std::string urdf = std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.urdf";
  Model model = loadUrdf(urdf);
  attachUrdfCollisions(model, urdf);
  const RobotConfig cfg = sim::loadRobotConfig(sim::robotConfigPathFor(urdf), model);
  std::vector<RobotState> xs;
  std::vector<ContactReadings> cs;
  std::vector<double> ts;
  {
    sim::Simulation s(model, cfg);
    TrotController c(model, cfg, ControllerParams{}, StanceMode::OscClosed, 1.5);
    sim::startRun(s, c, sim::startState(s, {}));
    sim::SimulateOptions opt;
    opt.duration = 1.5;
    opt.onStep = [&](const sim::Simulation& x) {
      xs.push_back(x.state());
      cs.push_back(x.contacts());
      ts.push_back(x.time());
      return true;
    };
    sim::simulate(s, c, opt);
  }
  ASSERT_GT(xs.size(), 1000u);
  for (StanceMode mode : {StanceMode::OscClosed, StanceMode::OscOpen, StanceMode::HipTorque}) {
    TrotController c(model, cfg, ControllerParams{}, mode, 1.5);
    Commands cmd;
    cmd.resize(model, cfg);
    c.reset(xs[0], ts[0]);
    long active = 0;
    const long before = gNews.load();
    for (size_t i = 0; i < xs.size(); ++i) {
      c.compute(ts[i], xs[i], cs[i], cmd);
      active += c.stance().active;
    }
    EXPECT_EQ(gNews.load() - before, 0) << c.name();
    EXPECT_GT(active, 500) << "torso control ran";
  }
}

}  // namespace
}  // namespace gaittune
