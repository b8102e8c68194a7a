// Our CRBA and RNEA against Bullet's independent MultiBodyTree (BulletInverseDynamics) on three models, random
// states, fixed seed. Frame and velocity conventions: tests/support/bullet_id_from_model.hpp.
#include <gtest/gtest.h>

#include <random>

#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/rnea.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/model/state.hpp"
#include "gaittune/model/urdf.hpp"
#include "support/bullet_id_from_model.hpp"

namespace gaittune {
namespace {

using namespace gaittune::testing;

struct Sample {
  RobotState x;
  Eigen::VectorXd nudot;
};

Sample randomSample(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Sample s{RobotState::neutral(model), Eigen::VectorXd(model.nv)};
  for (int i = 0; i < 3; ++i) s.x.q[i] = u(rng);
  Quat qt(u(rng), u(rng), u(rng), u(rng));
  s.x.setBaseOrientation(qt.normalized());
  for (int j = 0; j < model.numJoints(); ++j) s.x.q[7 + j] = 1.5 * u(rng);
  for (int i = 0; i < model.nv; ++i) s.x.nu[i] = 2 * u(rng);
  for (int i = 0; i < model.nv; ++i) s.nudot[i] = 5 * u(rng);
  return s;
}

class BulletInverseDynamics : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    model_ = loadUrdf(std::string(GAITTUNE_SOURCE_DIR) + "/models/" + GetParam());
    tree_ = multiBodyTreeFromModel(model_);
    ASSERT_TRUE(tree_) << "Bullet rejected the tree";
  }
  Model model_;
  std::unique_ptr<bid::MultiBodyTree> tree_;
};

TEST_P(BulletInverseDynamics, MassMatrixEqualsCrba) {
  DynamicsWorkspace ws(model_);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Sample s = randomSample(model_, rng);
    crba(model_, ws, s.x.q);
    bid::matxx Hb(model_.nv, model_.nv);
    ASSERT_EQ(tree_->calculateMassMatrix(idPositions(model_, s.x.q), &Hb), 0);
    const Eigen::MatrixXd H = fromId(Hb);
    EXPECT_LE((H - ws.H).norm(), 1e-10 * ws.H.norm()) << "trial " << trial << "\nours\n" << ws.H << "\nBullet\n" << H;
  }
}

TEST_P(BulletInverseDynamics, RneaEqualsBulletInverseDynamics) {
  DynamicsWorkspace ws(model_);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Sample s = randomSample(model_, rng);
    const Mat3 R = s.x.baseOrientation().toRotationMatrix();
    ASSERT_EQ(tree_->setGravityInWorldFrame(toId(Vec3(R.transpose() * model_.gravity))), 0);
    const bid::vecx q = idPositions(model_, s.x.q), u = toIdVec(s.x.nu);
    Eigen::VectorXd tau(model_.nv), CG(model_.nv);
    bid::vecx out(model_.nv);

    // Full inverse dynamics.
    rnea(model_, ws, s.x.q, s.x.nu, s.nudot, tau);
    ASSERT_EQ(tree_->calculateInverseDynamics(q, u, toIdVec(idAccelerations(s.x.nu, s.nudot)), &out), 0);
    EXPECT_LE((fromId(out) - tau).norm(), 1e-10 * (1 + tau.norm())) << "trial " << trial;

    // C + G: zero acceleration.
    nonlinearEffects(model_, ws, s.x.q, s.x.nu, CG);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_.nv);
    ASSERT_EQ(tree_->calculateInverseDynamics(q, u, toIdVec(idAccelerations(s.x.nu, zero)), &out), 0);
    EXPECT_LE((fromId(out) - CG).norm(), 1e-10 * (1 + CG.norm())) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, BulletInverseDynamics,
                         ::testing::Values("quadruped.urdf", "test/serial_chain.urdf", "test/hexapod.urdf"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace gaittune
