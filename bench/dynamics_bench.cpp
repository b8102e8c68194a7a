// Google Benchmark of the dynamics on the quadruped at a trot stance (feet LF+RH pinned): the paper's Sec. 6.1
// timing. Compare ratios within one run; `gaittune bench` prints the same medians with the Fig. 8 family.
#include <benchmark/benchmark.h>

#include "gaittune/dynamics/aba.hpp"
#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/osc_closed_form.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/dynamics/stance_state.hpp"
#include "gaittune/model/urdf.hpp"

namespace {

using namespace gaittune;

struct Fixture {
  Model model = loadUrdf(std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.urdf");
  std::vector<int> contacts{model.frameIndex("lf_foot"), model.frameIndex("rh_foot")};
  std::vector<Vec3> forces{Vec3(10, -5, 300), Vec3(-8, 4, 320)};
  DynamicsWorkspace ws{model};
  ClosedFormWorkspace cf{model, 2};
  OperationalSpace os{model.nv};
  RobotState s;
  Fixture() {
    std::mt19937 rng(3);
    Eigen::VectorXd lo(model.numJoints()), hi(model.numJoints());
    for (int j = 0; j < model.numJoints(); ++j) {
      const std::string& n = model.bodies[j + 1].jointName;
      lo[j] = n.ends_with("abad") ? -0.15 : n.ends_with("_hip") ? -0.3 : 0.7;
      hi[j] = n.ends_with("abad") ? 0.15 : n.ends_with("_hip") ? 1.4 : 1.8;
    }
    s = sampleTrotStance(model, ws, contacts, lo, hi, rng);
  }
};

Fixture& fx() {
  static Fixture f;
  return f;
}

void BM_RecursiveOpen(benchmark::State& st) {
  auto& f = fx();
  for (auto _ : st) oscOpenRecursive(f.model, f.ws, f.s.q, f.s.nu, {f.contacts, f.forces}, f.os);
}
void BM_RecursiveClosed(benchmark::State& st) {
  auto& f = fx();
  const double M = groundMassHeuristic(f.model);
  for (auto _ : st) oscClosedRecursive(f.model, f.ws, f.s.q, f.s.nu, f.contacts, M, f.os);
}
void BM_ClosedFormOpen(benchmark::State& st) {
  auto& f = fx();
  for (auto _ : st) oscOpenClosedForm(f.model, f.cf, f.s.q, f.s.nu, {f.contacts, f.forces}, f.os);
}
void BM_ClosedFormClosed(benchmark::State& st) {
  auto& f = fx();
  for (auto _ : st) oscClosedClosedForm(f.model, f.cf, f.s.q, f.s.nu, f.contacts, f.os);
}
void BM_DirectClosed(benchmark::State& st) {
  auto& f = fx();
  for (auto _ : st) oscClosedDirect(f.model, f.ws, f.s.q, f.s.nu, f.contacts, f.os);
}
void BM_Aba(benchmark::State& st) {
  auto& f = fx();
  Eigen::VectorXd tau = Eigen::VectorXd::Ones(f.model.nv), nudot(f.model.nv);
  for (auto _ : st) aba(f.model, f.ws, f.s.q, f.s.nu, tau, nudot);
}
void BM_Crba(benchmark::State& st) {
  auto& f = fx();
  for (auto _ : st) crba(f.model, f.ws, f.s.q);
}

BENCHMARK(BM_RecursiveOpen);
BENCHMARK(BM_RecursiveClosed);
BENCHMARK(BM_ClosedFormOpen);
BENCHMARK(BM_ClosedFormClosed);
BENCHMARK(BM_DirectClosed);
BENCHMARK(BM_Aba);
BENCHMARK(BM_Crba);

}  // namespace

namespace {
void BM_ForwardKinematicsWithVelocity(benchmark::State& st) {
  auto& f = fx();
  for (auto _ : st) gaittune::forwardKinematics(f.model, f.ws, f.s.q, f.s.nu);
}
BENCHMARK(BM_ForwardKinematicsWithVelocity);
}  // namespace
