// The paper's Table 2 through the installed package: the closed-chain operational-space quantities of a foot's
// body (the tree re-rooted there, Sec. 4.3) with the other feet pinned, from the recursive O(n) algorithm, checked
// against the closed form (Eqs. 17-26) on the original tree. Usage: table2 ROBOT.urdf [TASK_FOOT [CONTACT ...]]
#include <Eigen/Core>
#include <algorithm>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/osc_closed_form.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/dynamics/reroot_state.hpp"
#include "gaittune/dynamics/stance_state.hpp"
#include "gaittune/model/reroot.hpp"
#include "gaittune/model/urdf.hpp"

int main(int argc, char** argv) try {
  using namespace gaittune;
  if (argc < 2) throw InputError("", "ROBOT.urdf", "usage: table2 ROBOT.urdf [TASK_FOOT [CONTACT ...]]");
  const Model robot = loadUrdf(argv[1]);
  std::vector<std::string> feet(argv + std::min(argc, 3), argv + argc);
  if (feet.empty()) feet = {"rf_foot", "lh_foot", "rh_foot"};
  const int task = robot.frames[robot.frameIndex(argc > 2 ? argv[2] : "lf_foot")].body;
  const RerootedModel rr = reroot(robot, task);  // the foot's body becomes the floating base, the task
  std::vector<int> cOld, cNew;
  for (const auto& f : feet) cOld.push_back(robot.frameIndex(f)), cNew.push_back(rr.model.frameIndex(f));
  // A moving stance: joints in the middle of their limits, base moving, the contact feet at rest.
  Eigen::VectorXd lo(robot.numJoints()), hi(robot.numJoints());
  for (int j = 0; j < robot.numJoints(); ++j) {
    const JointLimits& l = robot.bodies[j + 1].limits;
    const bool finite = l.upper - l.lower < 100;
    lo[j] = finite ? l.lower + 0.3 * (l.upper - l.lower) : 0.3;
    hi[j] = finite ? l.lower + 0.7 * (l.upper - l.lower) : 0.9;
  }
  DynamicsWorkspace ws(robot), wsNew(rr.model);
  std::mt19937 rng(1);
  const RobotState s = sampleTrotStance(robot, ws, cOld, lo, hi, rng);
  const RobotState sNew = rerootState(robot, rr, s);
  OperationalSpace rec(rr.model.nv), ref(robot.nv);
  oscClosedRecursive(rr.model, wsNew, sNew.q, sNew.nu, cNew, groundMassHeuristic(rr.model), rec);  // Table 2
  ClosedFormWorkspace cf(robot, static_cast<int>(cOld.size()));
  oscClosedClosedForm(robot, cf, s.q, s.nu, cOld, ref, task);  // the exact constraint, J_t of the foot's body
  // Table 1 (measured contact forces, no approximation): the same comparison, exact to rounding.
  const std::vector<Vec3> forces(feet.size(), Vec3(0, 0, 9.81 * robot.totalMass() / feet.size()));
  OperationalSpace recOpen(rr.model.nv), refOpen(robot.nv);
  oscOpenRecursive(rr.model, wsNew, sNew.q, sNew.nu, {cNew, forces}, recOpen);
  oscOpenClosedForm(robot, cf, s.q, s.nu, {cOld, forces}, refOpen, task);
  auto rel = [](const auto& a, const auto& b) { return (a - b).norm() / b.norm(); };
  const Eigen::IOFormat fmt(6, 0, " ", "\n", "  ");
  const double dL2 = rel(rec.Lambda, ref.Lambda), db2 = rel(rec.b, ref.b);
  const double dL1 = rel(recOpen.Lambda, refOpen.Lambda), db1 = rel(recOpen.b, refOpen.b);
  std::cout << "task body " << rr.model.bodies[0].name << ", n = " << robot.nv << ", " << feet.size()
            << " feet pinned\nLambda~ (recursive, Table 2):\n"
            << rec.Lambda.format(fmt) << "\nb~: " << rec.b.transpose().format(fmt)
            << "\nrelative difference to the closed form:\n  Table 2 Lambda~ " << dL2 << " b~ " << db2
            << " (bounds 1e-5, 1e-4)\n  Table 1 Lambda " << dL1 << " b " << db1 << " (bound 1e-9)\n";
  // Table 2's big ground inertia (Eq. 58) is an approximation, ~1e-9 relative here; docs/dynamics.md bounds it at
  // 1e-5 (Lambda~) and 1e-4 (b~). Table 1 has no approximation: rounding only.
  const bool ok = dL2 < 1e-5 && db2 < 1e-4 && dL1 < 1e-9 && db1 < 1e-9;
  std::cout << (ok ? "agrees with the closed form\n" : "DIFFERS from the closed form\n");
  return ok ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "table2: error: " << e.what() << "\n";
  return 2;
}
