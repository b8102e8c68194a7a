// Sec. 4.3, Fig. 4(b): a leg's end body as the task by re-rooting. The recursive algorithms on the re-rooted
// tree must match (i) the closed form on the re-rooted tree and (ii) the closed form on the ORIGINAL tree with
// the shank's body Jacobian as J_t — Lambda, b and the joint columns of JbarT are physical quantities that no
// renumbering may change.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/osc_closed_form.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/dynamics/reroot_state.hpp"
#include "gaittune/dynamics/stance_state.hpp"
#include "gaittune/model/reroot.hpp"
#include "gaittune/model/urdf.hpp"
#include "random_trees.hpp"

using namespace gaittune;
using namespace gaittune::testing;

namespace {

const std::string kQuadruped = std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.urdf";

// Column of JbarT in `to` for each joint column of `from` (matched by joint name).
int columnOf(const Model& m, const std::string& joint) { return m.bodies[m.jointBody(joint)].vIndex; }

TEST(RerootedOperationalSpace, ShankAsTaskMatchesClosedFormOnBothTrees) {
  const Model quad = loadUrdf(kQuadruped);
  const RerootedModel rr = reroot(quad, "lf_shank_link");
  const Model& m = rr.model;
  const int shankOld = quad.bodyIndex("lf_shank_link");
  // the other three feet in contact (the paper's example: end-effector control with the other limbs on the ground)
  const std::vector<std::string> feet = {"rf_foot", "lh_foot", "rh_foot"};
  std::vector<int> cOld, cNew;
  for (const auto& f : feet) {
    cOld.push_back(quad.frameIndex(f));
    cNew.push_back(m.frameIndex(f));
  }
  std::mt19937 rng(5);
  DynamicsWorkspace wsOld(quad), wsNew(m);
  ClosedFormWorkspace cfOld(quad, 3), cfNew(m, 3);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(quad.numJoints(), -0.1), hi = lo;
  for (int j = 0; j < quad.numJoints(); ++j) {
    const std::string& n = quad.bodies[j + 1].jointName;
    if (n.ends_with("_hip")) lo[j] = 0.2, hi[j] = 0.8;
    if (n.ends_with("knee")) lo[j] = 0.6, hi[j] = 1.4;
    if (n.ends_with("abad")) lo[j] = -0.1, hi[j] = 0.1;
  }
  for (int t = 0; t < 5; ++t) {
    const RobotState sOld = sampleTrotStance(quad, wsOld, cOld, lo, hi, rng);
    const RobotState sNew = rerootState(quad, rr, sOld);
    OperationalSpace recOpen(m.nv), cfOpenNew(m.nv), cfOpenOld(quad.nv);
    std::vector<Vec3> forces = {Vec3(5, 2, 250), Vec3(-3, 1, 240), Vec3(0, -4, 260)};
    oscOpenRecursive(m, wsNew, sNew.q, sNew.nu, {cNew, forces}, recOpen);
    oscOpenClosedForm(m, cfNew, sNew.q, sNew.nu, {cNew, forces}, cfOpenNew);
    oscOpenClosedForm(quad, cfOld, sOld.q, sOld.nu, {cOld, forces}, cfOpenOld, shankOld);
    EXPECT_LT(relErr(recOpen.Lambda, cfOpenNew.Lambda), 1e-10);
    EXPECT_LT(relErr(recOpen.JbarT, cfOpenNew.JbarT), 1e-10);
    EXPECT_LT(relErr(recOpen.b, cfOpenNew.b), 1e-10);
    EXPECT_LT(relErr(recOpen.Lambda, cfOpenOld.Lambda), 1e-9);
    EXPECT_LT(relErr(recOpen.b, cfOpenOld.b), 1e-9);

    OperationalSpace recClosed(m.nv), cfClosedNew(m.nv), cfClosedOld(quad.nv);
    oscClosedRecursive(m, wsNew, sNew.q, sNew.nu, cNew, groundMassHeuristic(m), recClosed);
    oscClosedClosedForm(m, cfNew, sNew.q, sNew.nu, cNew, cfClosedNew);
    oscClosedClosedForm(quad, cfOld, sOld.q, sOld.nu, cOld, cfClosedOld, shankOld);
    EXPECT_LT(relErr(recClosed.Lambda, cfClosedNew.Lambda), 1e-5);
    EXPECT_LT(relErr(recClosed.JbarT, cfClosedNew.JbarT), 1e-5);
    EXPECT_LT(relErr(recClosed.b, cfClosedNew.b), 1e-4);
    EXPECT_LT(relErr(recClosed.Lambda, cfClosedOld.Lambda), 1e-5);
    EXPECT_LT(relErr(recClosed.b, cfClosedOld.b), 1e-4);
    // a joint torque maps to the same task force whichever body is the root
    Eigen::MatrixXd jNew(6, quad.numJoints()), jOld(6, quad.numJoints());
    for (int j = 0; j < quad.numJoints(); ++j) {
      const std::string& name = quad.bodies[j + 1].jointName;
      jNew.col(j) = recClosed.JbarT.col(columnOf(m, name));
      jOld.col(j) = cfClosedOld.JbarT.col(columnOf(quad, name));
    }
    EXPECT_LT(relErr(jNew, jOld), 1e-5);
  }
}

// Table 2 at the heuristic ground mass on the real quadruped over trot ranges (the 1e-5 / 1e-4 bounds).
TEST(QuadrupedOperationalSpace, ClosedChainWithinBoundsOverTrotStances) {
  const Model quad = loadUrdf(kQuadruped);
  std::vector<int> contacts = {quad.frameIndex("lf_foot"), quad.frameIndex("rh_foot")};
  DynamicsWorkspace ws(quad);
  ClosedFormWorkspace cf(quad, 2);
  std::mt19937 rng(9);
  Eigen::VectorXd lo(quad.numJoints()), hi(quad.numJoints());
  for (int j = 0; j < quad.numJoints(); ++j) {
    const std::string& n = quad.bodies[j + 1].jointName;
    lo[j] = n.ends_with("abad") ? -0.15 : n.ends_with("_hip") ? -0.3 : 0.7;
    hi[j] = n.ends_with("abad") ? 0.15 : n.ends_with("_hip") ? 1.4 : 1.8;
  }
  for (int t = 0; t < 50; ++t) {
    const RobotState s = sampleTrotStance(quad, ws, contacts, lo, hi, rng);
    ASSERT_LT(maxContactSpeed(quad, ws, s, contacts), 1e-9);
    OperationalSpace rec(quad.nv), ref(quad.nv);
    oscClosedRecursive(quad, ws, s.q, s.nu, contacts, groundMassHeuristic(quad), rec);
    oscClosedClosedForm(quad, cf, s.q, s.nu, contacts, ref);
    EXPECT_LT(relErr(rec.Lambda, ref.Lambda), 1e-5);
    EXPECT_LT(relErr(rec.JbarT, ref.JbarT), 1e-5);
    EXPECT_LT(relErr(rec.b, ref.b), 1e-4);
  }
}

// docs/dynamics.md "Sec. 6.1 reproduced": Eq. 58's ground mass for the quadruped is 6.71e7 kg, m_min = 1.0 kg,
// 8.8e5 x the total mass. m_min is the lightest moving body of models/README.md's mass table (the hip link and the
// merged shank, 1.0 kg each), so the figure is m_min / sqrt(eps) worked out by hand, not read from the code.
TEST(QuadrupedOperationalSpace, EqFiftyEightGroundMassIsTheDocumentedFigure) {
  const Model quad = loadUrdf(kQuadruped);
  const double M = groundMassHeuristic(quad);
  EXPECT_NEAR(M, 1.0 / std::sqrt(std::numeric_limits<double>::epsilon()), 1e-6 * M);
  EXPECT_NEAR(M, 6.71e7, 0.005e7);
  EXPECT_NEAR(M / quad.totalMass(), 8.8e5, 0.05e5);
}

}  // namespace
