// The control step allocates nothing: every heap call (malloc family and every operator new / delete, see
// support/heap_counter.hpp) is counted over a few hundred closed-loop steps of a Bullet trot, after a warm-up, for
// every controller and every combination of phase.continuous_events and swing.extend_at_tof. The counter is shown
// first to see the allocations it is meant to catch. Simulation::step is counted separately (its bound is Bullet's,
// measured and documented in docs/simulation.md).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <iostream>
#include <memory>
#include <vector>

#include "gaittune/control/controller_factory.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulation.hpp"
#include "support/heap_counter.hpp"
#include "support/robots.hpp"

namespace gaittune {
namespace {

using testing::HeapCalls;
using testing::HeapCount;

const std::string kSrc = GAITTUNE_SOURCE_DIR;

const Robot& robot() { return gaittune::testing::builtinRobot(); }

// Keeps the optimiser from deleting an allocation whose result is unused (GCC removes new/delete pairs).
template <class T>
void escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
}

#define SKIP_WITHOUT_COUNTER()                                                             \
  if (!testing::heapCountingAvailable()) GTEST_SKIP() << "the sanitizer owns malloc here"; \
  static_assert(true)

TEST(HeapCounter, SeesEigenAndVectorAllocations) {
  SKIP_WITHOUT_COUNTER();
  {
    HeapCount count;
    Eigen::VectorXd v(100);
    escape(v.data());
    count.stop();
    EXPECT_GE(count.calls().allocations(), 1) << count.calls().str();
    // The data, plus Eigen's alignment slack where malloc's 16 bytes are not enough: with AVX (-march=x86-64-v3)
    // Eigen aligns to 32 bytes by hand, asking malloc for 32 more (832 here in the native build, 800 otherwise).
    const std::size_t slack = EIGEN_MAX_ALIGN_BYTES > 16 ? EIGEN_MAX_ALIGN_BYTES : 0;
    EXPECT_GE(count.calls().firstSize, 100 * sizeof(double)) << count.calls().str();
    EXPECT_LE(count.calls().firstSize, 100 * sizeof(double) + slack) << count.calls().str();
  }
  {
    std::vector<int> v;
    HeapCount count;
    for (int i = 0; i < 100; ++i) v.push_back(i);  // grows by doubling: several reallocations
    escape(v.data());
    count.stop();
    EXPECT_GE(count.calls().opNew, 5) << count.calls().str();
    EXPECT_GE(count.calls().opDelete, 4) << count.calls().str();
  }
  {
    HeapCount count;
    void* p = std::malloc(24);
    escape(p);
    p = std::realloc(p, 4096);
    escape(p);
    std::free(p);
    void* q = nullptr;
    EXPECT_EQ(posix_memalign(&q, 64, 128), 0);
    escape(q);
    std::free(q);
    count.stop();
    const HeapCalls& c = count.calls();
    EXPECT_EQ(c.malloc, 1);
    EXPECT_EQ(c.realloc, 1);
    EXPECT_EQ(c.memalign, 1);
    EXPECT_EQ(c.free, 2);
  }
  {
    // Only started intervals count; an inner counter counts alone and hands back to the outer one.
    HeapCount idle(false), outer;
    {
      HeapCount inner;
      void* p = std::malloc(8);
      escape(p);
      std::free(p);
      inner.stop();
      EXPECT_EQ(inner.calls().total(), 2) << inner.calls().str();
    }
    void* p = std::malloc(8);
    escape(p);
    std::free(p);
    outer.stop();
    EXPECT_EQ(outer.calls().total(), 2) << outer.calls().str();
    EXPECT_EQ(idle.calls().total(), 0) << idle.calls().str();
  }
  {
    // Code that does not allocate counts nothing.
    HeapCount count;
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Identity();
    escape(m.data());
    count.stop();
    EXPECT_EQ(count.calls().total(), 0) << count.calls().str();
  }
}

struct Case {
  std::string controller;  // stand, osc-closed, osc-open, hip-torque
  bool yawPassive = true;  // stance.yaw_passive
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.controller << " yaw_passive " << c.yawPassive; }
std::string caseName(const ::testing::TestParamInfo<Case>& i) {
  std::string n = i.param.controller;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n + (i.param.yawPassive ? "" : "_yaw_damped");
}
int column(const Controller& c, const std::string& name) {
  const auto names = c.telemetryNames();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

class ControlStepAllocations : public ::testing::TestWithParam<Case> {};

// Warm-up, then the counted window: every call of compute() and, separately, of Simulation::step.
TEST_P(ControlStepAllocations, ComputeAllocatesNothingInATrot) {
  // Under a sanitizer nothing is counted, but the trot still runs every option's code path (ASan/UBSan stage).
  const Case& k = GetParam();
  const Robot& r = robot();
  ControllerParams p = ControllerParams::load(kSrc + "/problems/params/hand.yaml");
  p.yawPassive = k.yawPassive;
  const ControllerContext ctx{r.model, r.config, 1000, "", 1.5};
  std::unique_ptr<Controller> c = makeController(k.controller, ctx, p);
  sim::Simulation s(r.model, r.config);
  sim::startRun(s, *c, sim::startState(s, {}));
  c->reset(s.state(), s.time());  // as simulate() starts the run
  Commands cmd;
  cmd.resize(r.model, r.config);
  cmd.kneeDelta = s.kneeDelta();
  constexpr int kWarm = 2000, kCounted = 800;  // the first flight (TOF) comes near 2 s at 1.5 m/s
  HeapCount inCompute(false), inStep(false), inFirstStep(false), inWarmStep(false);
  auto* trot = dynamic_cast<TrotController*>(c.get());
  const int steps = trot ? column(*trot, "steps") : 0, tof = trot ? column(*trot, "tof") : 0;
  int touchdowns = 0, tofs = 0;
  for (int i = 0; i < kWarm + kCounted; ++i) {
    const bool counted = i >= kWarm;
    const double before = trot ? trot->telemetry()[steps] : 0;  // touchdowns so far
    if (counted) inCompute.resume();
    c->compute(s.time(), s.state(), s.contacts(), cmd);
    inCompute.stop();
    if (counted && trot) {
      touchdowns += static_cast<int>(trot->telemetry()[steps] - before);
      tofs += trot->telemetry()[tof] > 0.5;
    }
    ASSERT_FALSE(s.contacts().bodyContact) << "fell at " << s.time() << " s";
    HeapCount& stepCount = counted ? inStep : i == 0 ? inFirstStep : inWarmStep;
    stepCount.resume();
    s.step(cmd);
    stepCount.stop();
  }
  const bool counting = testing::heapCountingAvailable();
  if (counting) {
    EXPECT_EQ(inCompute.calls().total(), 0) << c->name() << ": " << inCompute.calls().str();
  }
  if (trot) {
    // The window must contain the phase events whose code paths differ (touchdown, TOF), or it proves little.
    EXPECT_GE(touchdowns, 2) << c->name();
    EXPECT_GE(tofs, 1) << c->name();
  }
  // Simulation::step: Bullet's per-step heap calls in steady state (docs/simulation.md, "Heap calls per step").
  if (counting) {
    EXPECT_EQ(inStep.calls().total(), 0) << "Simulation::step over " << kCounted << " steps: " << inStep.calls().str();
  }
  // For the record (docs/simulation.md): Bullet's heap calls in the first step and in the rest of the warm-up.
  RecordProperty("warmup_step_heap_calls", std::to_string(inFirstStep.calls().total() + inWarmStep.calls().total()));
  std::cout << c->name() << ": Simulation::step heap calls, first step: " << inFirstStep.calls().str() << "; steps 2-"
            << kWarm << ": " << inWarmStep.calls().str() << "\n";
}

std::vector<Case> allCases() {
  std::vector<Case> v{{"stand"}};
  for (const char* n : {"osc-closed", "osc-open", "hip-torque"}) v.push_back({n});
  for (const char* n : {"osc-closed", "osc-open"}) v.push_back({n, false});
  return v;
}
INSTANTIATE_TEST_SUITE_P(EveryControllerAndOption, ControlStepAllocations, ::testing::ValuesIn(allCases()), caseName);

}  // namespace
}  // namespace gaittune
