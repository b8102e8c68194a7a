// The trot controllers in the Bullet simulation: the three stance controllers each trot 5 s; the stance torques
// of Eq. 55 realise the commanded task accelerations where J~^T S_st^T has full rank (four feet planted, checked
// through Bullet's next-step acceleration); with a diagonal pair (rank 4) the torques act as the closed-chain
// model predicts.
#include "gaittune/control/trot_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "gaittune/control/stand_controller.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/sim/robot_config.hpp"
#include "gaittune/sim/simulate.hpp"

namespace gaittune {
namespace {

const std::string kSrc = GAITTUNE_SOURCE_DIR;

const sim::LoadedRobot& robot() {
  static const sim::LoadedRobot r = sim::loadRobot(kSrc + "/models/quadruped.urdf");
  return r;
}

// The stand pose with the foot spheres resting on flat ground, knee actuators where the controller wants them.
void placeStanding(sim::Simulation& s, Controller& c) {
  const sim::LoadedRobot r{s.model(), s.config()};
  RobotState x = s.state();
  x.q.tail(r.model.numJoints()) = r.config.standPose;
  DynamicsWorkspace ws(r.model);
  forwardKinematics(r.model, ws, x.q);
  double lift = -1e300;
  for (int f : r.config.feet) lift = std::max(lift, r.config.footRadius - framePositionWorld(r.model, ws, f).z());
  x.q[2] += lift;
  s.setState(x);
  Commands first;
  first.resize(r.model, r.config);
  c.reset(s.state(), s.time());
  c.compute(s.time(), s.state(), s.contacts(), first);
  if (first.kneeDelta.size()) s.setKneeDelta(first.kneeDelta);
}

class ThreeControllers : public testing::TestWithParam<StanceMode> {};

TEST_P(ThreeControllers, TrotFiveSecondsWithoutError) {
  const sim::LoadedRobot& r = robot();
  sim::Simulation s(r.model, r.config);
  TrotController c(r.model, r.config, ControllerParams{}, GetParam(), 1.0);
  placeStanding(s, c);
  sim::SimulateOptions opt;
  opt.duration = 5;
  opt.commandedSpeed = 1.0;
  sim::Trajectory traj;
  const sim::SimulateSummary sum = sim::simulate(s, c, opt, &traj);
  EXPECT_FALSE(sum.fell) << c.name() << ": " << sum.fallReason << " at " << sum.survivedSeconds << " s";
  // It keeps stepping: at least two touchdowns a second (a pair's stance is 0.3 s, its stride about 0.45 s; the
  // hip-torque baseline made 11 in these 5 s with the limit-cycle phase logic, 12 with the grid logic).
  EXPECT_GE(sum.steps, 10) << c.name();
  EXPECT_TRUE(std::isfinite(sum.meanSpeedX));
  EXPECT_GT(sum.meanSpeedX, 0.4) << c.name() << " moves forward";
  EXPECT_GE(traj.column("roll_des_rad"), 0) << "telemetry recorded";
  EXPECT_TRUE(s.state().allFinite());
}

INSTANTIATE_TEST_SUITE_P(Modes, ThreeControllers,
                         testing::Values(StanceMode::OscClosed, StanceMode::OscOpen, StanceMode::HipTorque),
                         [](const auto& i) {
                           return std::string(i.param == StanceMode::OscClosed ? "OscClosed"
                                              : i.param == StanceMode::OscOpen ? "OscOpen"
                                                                               : "HipTorque");
                         });

// Task acceleration [omegadot; pdd] (torso coordinates) over one simulation step from the current state.
Vec6 stepAcceleration(sim::Simulation& s, const Commands& cmd) {
  const RobotState x0 = s.state();
  const Mat3 R0 = x0.baseOrientation().normalized().toRotationMatrix();
  s.step(cmd);
  const RobotState& x1 = s.state();
  const Mat3 R1 = x1.baseOrientation().normalized().toRotationMatrix();
  Vec6 a;
  a.head<3>() = (x1.nu.head<3>() - x0.nu.head<3>()) / s.dt();
  a.tail<3>() = R0.transpose() * (R1 * x1.nu.segment<3>(3) - R0 * x0.nu.segment<3>(3)) / s.dt();
  return a;
}

TEST(StanceTorques, RealiseTaskAccelerationsWithFullRank) {
  // Four feet planted (rigid contact), every joint a stance joint (the knees by direct torque on top of their
  // springs): J~^T S_st^T is 6 x 12 of full rank 6, so Eq. 55 can realise any task acceleration. (With the
  // ab/ad and hip joints alone the vertical direction's singular value falls below the 1/100 cut: vertical
  // force needs the knees.)
  const sim::LoadedRobot& r = robot();
  sim::SimOptions so;
  so.contactStiffness = 0;  // rigid: the big-ground-inertia model pins the feet
  so.solverIterations = 100;
  sim::Simulation s(r.model, r.config, so);
  StandController stand(r.model, r.config);
  placeStanding(s, stand);
  Commands cmd;
  cmd.resize(r.model, r.config);
  for (int k = 0; k < 300; ++k) {
    stand.compute(s.time(), s.state(), s.contacts(), cmd);
    s.step(cmd);
  }
  const RobotState x = s.state();
  const int nj = r.model.numJoints();
  DynamicsWorkspace ws(r.model);
  OperationalSpace os(r.model.nv);
  oscClosedRecursive(r.model, ws, x.q, x.nu, r.config.feet, groundMassHeuristic(r.model), os);
  // Known torques: the knee springs (delta held where it is).
  Eigen::VectorXd tauKnown = Eigen::VectorXd::Zero(nj);
  for (size_t k = 0; k < r.config.knees.size(); ++k) {
    const int j = r.config.knees[k] - 1;
    tauKnown[j] = r.config.spring.torque(x.q[7 + j], x.nu[6 + j], s.kneeDelta()[k]);
  }
  const auto JT = os.JbarT.rightCols(nj);
  StanceMatrix A(6, nj);
  std::vector<int> cols;
  for (int j = 0; j < nj; ++j) cols.push_back(j);
  for (int i = 0; i < nj; ++i) A.col(i) = JT.col(cols[i]);
  const Vec6 xddPassive = os.Lambda.ldlt().solve(JT * tauKnown - os.b);
  const double w[6] = {1, 1, 1, 1, 1, 1};

  auto realise = [&](const Vec6& xddDesired, TruncatedSolveInfo& info) {
    const Vec6 rhs = os.Lambda * xddDesired + os.b - JT * tauKnown;
    StanceVector tau;
    info = weightedTruncatedSolve(A, rhs, w, 0.01, tau);
    Commands c;
    c.resize(r.model, r.config);
    c.kneeDelta = s.kneeDelta();
    for (int i = 0; i < nj; ++i) c.tau[cols[i]] = tau[i];
    s.setState(x);
    return stepAcceleration(s, c);
  };
  TruncatedSolveInfo info;
  const Vec6 aPassive = realise(xddPassive, info);
  EXPECT_EQ(info.rank, 6);
  Vec6 delta;
  delta << 3.0, -2.0, 1.5, 0.4, -0.3, 0.5;  // rad/s^2, m/s^2
  const Vec6 a = realise(xddPassive + delta, info);
  EXPECT_EQ(info.rank, 6);
  // The realised change of acceleration equals the commanded change, component by component.
  const Vec6 realised = a - aPassive;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(realised[i], delta[i], 0.05 * delta.norm()) << "component " << i;
  EXPECT_LT((realised - delta).norm(), 0.05 * delta.norm()) << "realised " << realised.transpose();
  // And the absolute acceleration is the desired one (Bullet's contact stabilisation adds a small bias).
  EXPECT_LT((a - (xddPassive + delta)).norm(), 0.15 * delta.norm() + 0.05)
      << "a " << a.transpose() << "\ndesired " << (xddPassive + delta).transpose();
}

// The built-in robot as it is (series-spring knees) and with its knees made direct drives (the controller then
// emulates the spring and solves Eq. 55 for all six stance joints).
class KneeActuations : public testing::TestWithParam<KneeActuation> {};

TEST_P(KneeActuations, PairStanceActsAsTheClosedChainModelPredicts) {
  // One diagonal pair planted (rigid contact), the other retracted in the air: J~^T S_st^T is 6 x 4 (rank 4) with
  // spring knees, 6 x 6 (rank 5: a pair of point feet cannot turn the torso about the line through them) with
  // direct-drive knees. The controller's stance torques change the torso acceleration by
  // Lambda~^-1 J~^T S_st^T tau_st, as the closed-chain model says, measured as the difference of two Bullet steps
  // from the same state.
  sim::LoadedRobot r = robot();
  r.config.kneeActuation = GetParam();
  const bool direct = GetParam() == KneeActuation::Direct;
  sim::SimOptions so;
  so.contactStiffness = 0;
  so.solverIterations = 100;
  sim::Simulation s(r.model, r.config, so);
  TrotController c(r.model, r.config, ControllerParams{}, StanceMode::OscClosed, 1.0);
  RobotState x0 = s.state();
  x0.q.tail(r.model.numJoints()) = r.config.standPose;
  for (int f : GaitPhaseMachine::kPairFeet[1]) {
    const int shank = r.model.frames[r.config.feet[f]].body;
    x0.q[r.model.bodies[shank].qIndex] = 1.5;                          // knee flexed
    x0.q[r.model.bodies[r.model.bodies[shank].parent].qIndex] = 0.75;  // hip: foot under the hip
  }
  // Tilted about the planted diagonal (both of its feet stay level), so the roll/pitch PD has work to do.
  x0.setBaseOrientation(Quat(Eigen::AngleAxisd(0.02, Vec3(0.5, 0.225, 0).normalized())));
  x0.nu[0] = 0.05;  // some roll and pitch rate, so that the PD terms act
  x0.nu[1] = -0.04;
  DynamicsWorkspace ws(r.model);
  forwardKinematics(r.model, ws, x0.q);
  double lift = -1e300;
  for (int f : GaitPhaseMachine::kPairFeet[0])
    lift = std::max(lift, r.config.footRadius - framePositionWorld(r.model, ws, r.config.feet[f]).z());
  x0.q[2] += lift - 5e-4;  // feet 0.5 mm into the ground so the first step finds the contacts
  s.setState(x0);
  Commands cmd;
  cmd.resize(r.model, r.config);
  c.reset(s.state(), s.time());
  c.compute(s.time(), s.state(), s.contacts(), cmd);
  if (!direct) s.setKneeDelta(cmd.kneeDelta);
  // Let the stance load up (40 ms of the controller) so the feet carry the weight inside their friction cones.
  for (int k = 0; k < 40; ++k) {
    s.step(cmd);
    c.compute(s.time(), s.state(), s.contacts(), cmd);
  }
  const RobotState x1 = s.state();
  ASSERT_TRUE(s.contacts().feet[0].inContact && s.contacts().feet[3].inContact);
  ASSERT_FALSE(s.contacts().feet[1].inContact || s.contacts().feet[2].inContact);
  c.compute(s.time(), x1, s.contacts(), cmd);
  ASSERT_TRUE(c.stance().active);
  const StanceDiagnostics d = c.stance();
  EXPECT_EQ(d.svd.rank, direct ? 5 : 4);
  if (direct) {
    EXPECT_EQ(d.stanceJoints[2], r.config.legs[d.pair == 0 ? 0 : 1].joint[2]) << "the knee is a stance joint";
    EXPECT_EQ(s.kneeDelta().size(), 0) << "no spring actuator is simulated";
  }
  Commands zero = cmd;
  ASSERT_EQ(d.numStanceJoints, direct ? 6 : 4);
  for (int k = 0; k < d.numStanceJoints; ++k) zero.tau[d.stanceJoints[k]] = 0;
  s.setState(x1);
  const Vec6 a0 = stepAcceleration(s, zero);
  s.setState(x1);
  const Vec6 a = stepAcceleration(s, cmd);
  // Prediction of the closed-chain model for the same feet.
  const int nj = r.model.numJoints();
  std::vector<int> frames;
  for (int f : GaitPhaseMachine::kPairFeet[d.pair]) frames.push_back(r.config.feet[f]);

  OperationalSpace os(r.model.nv);
  oscClosedRecursive(r.model, ws, x1.q, x1.nu, frames, groundMassHeuristic(r.model), os);
  Eigen::VectorXd dtau = cmd.tau - zero.tau;
  const Vec6 predicted = os.Lambda.ldlt().solve(os.JbarT.rightCols(nj) * dtau);
  EXPECT_GT(predicted.norm(), 0.5) << "the stance torques do something";
  // 20 %: the model pins the foot sphere's centre, Bullet's sphere rolls on its contact point (measured: 11 %
  // here, against 5 % for the four-foot case above whose feet hardly rotate).
  EXPECT_LT((a - a0 - predicted).norm(), 0.2 * predicted.norm())
      << "realised " << (a - a0).transpose() << "\npredicted " << predicted.transpose();
}

INSTANTIATE_TEST_SUITE_P(Knees, KneeActuations, testing::Values(KneeActuation::Spring, KneeActuation::Direct),
                         [](const auto& i) {
                           return std::string(i.param == KneeActuation::Spring ? "Spring" : "Direct");
                         });

TEST(DirectDriveKnees, TheBuiltInRobotTrotsWithItsKneesMadeRigid) {
  sim::LoadedRobot r = robot();
  r.config.kneeActuation = KneeActuation::Direct;
  sim::Simulation s(r.model, r.config);
  TrotController c(r.model, r.config, ControllerParams::load(kSrc + "/problems/params/hand.yaml"),
                   StanceMode::OscClosed, 1.5);
  placeStanding(s, c);
  sim::SimulateOptions opt;
  opt.duration = 6;
  opt.commandedSpeed = 1.5;
  const sim::SimulateSummary sum = sim::simulate(s, c, opt, nullptr);
  EXPECT_FALSE(sum.fell) << sum.fallReason << " at " << sum.survivedSeconds << " s";
  EXPECT_NEAR(sum.meanSpeedX, 1.5, 0.1);
  EXPECT_LT(sum.stanceRollErrRmsDeg, 1.0);
}

}  // namespace
}  // namespace gaittune
