// The trot controllers in the Bullet simulation: the three stance controllers each trot 5 s; the stance torques
// of Eq. 55 realise the commanded task accelerations where J~^T S_st^T has full rank (four feet planted, checked
// through Bullet's next-step acceleration); with a diagonal pair (rank 4) the torques act as the closed-chain
// model predicts with the feet pinned at their contact points, and the open-chain model with Bullet's forces at those
// points predicts the torso acceleration; the touchdown angles put the foot where the step controller asks.
#include "gaittune/control/trot_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cstdio>

#include "gaittune/control/stand_controller.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/osc_recursive.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/leg_kinematics.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "support/robots.hpp"

namespace gaittune {
namespace {

const std::string kSrc = GAITTUNE_SOURCE_DIR;

const Robot& robot() { return gaittune::testing::builtinRobot(); }

// The stand pose with the foot spheres resting on flat ground, knee actuators where the controller wants them.
void placeStanding(sim::Simulation& s, Controller& c) {
  const Robot r{s.model(), s.config()};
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

// A trot of osc-closed with p from the simulation's start state (sim::startState), as simulate/tune run it.
sim::SimulateSummary trotFromStart(const ControllerParams& p, double speed, double duration,
                                   sim::Trajectory* record = nullptr) {
  const Robot& r = robot();
  sim::Simulation s(r.model, r.config);
  TrotController c(r.model, r.config, p, StanceMode::OscClosed, speed);
  sim::startRun(s, c, sim::startState(s));
  sim::SimulateOptions opt;
  opt.duration = duration;
  opt.commandedSpeed = speed;
  return sim::simulate(s, c, opt, record);
}

class ThreeControllers : public ::testing::TestWithParam<StanceMode> {};

TEST_P(ThreeControllers, TrotFiveSecondsWithoutError) {
  const Robot& r = robot();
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
                         ::testing::Values(StanceMode::OscClosed, StanceMode::OscOpen, StanceMode::HipTorque),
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
  const Robot& r = robot();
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
  // Known torques: the knee springs (delta held where it is).
  Eigen::VectorXd tauKnown = Eigen::VectorXd::Zero(nj);
  for (size_t k = 0; k < r.config.knees.size(); ++k) {
    const int j = r.config.knees[k] - 1;
    tauKnown[j] = r.config.spring.torque(x.q[7 + j], x.nu[6 + j], s.kneeDelta()[k]);
  }
  Vec6 delta;
  delta << 3.0, -2.0, 1.5, 0.4, -0.3, 0.5;  // rad/s^2, m/s^2
  // Eq. 55 on the closed-chain model with the feet pinned at `contacts`, realised in Bullet from the same state: the
  // commanded change of acceleration and the absolute acceleration, both checked against Bullet's.
  struct Result {
    Vec6 realised, delta, a, desired;
  };
  auto run = [&](const ContactSet& contacts) {
    OperationalSpace os(r.model.nv);
    oscClosedRecursive(r.model, ws, x.q, x.nu, contacts, groundMassHeuristic(r.model), os);
    const auto JT = os.JbarT.rightCols(nj);
    StanceMatrix A(6, nj);
    for (int i = 0; i < nj; ++i) A.col(i) = JT.col(i);
    const Vec6 xddPassive = os.Lambda.ldlt().solve(JT * tauKnown - os.b);
    const double w[6] = {1, 1, 1, 1, 1, 1};
    auto realise = [&](const Vec6& xddDesired) {
      const Vec6 rhs = os.Lambda * xddDesired + os.b - JT * tauKnown;
      StanceVector tau;
      const TruncatedSolveInfo info = weightedTruncatedSolve(A, rhs, w, 0.01, tau);
      EXPECT_EQ(info.rank, 6);
      Commands c;
      c.resize(r.model, r.config);
      c.kneeDelta = s.kneeDelta();
      for (int i = 0; i < nj; ++i) c.tau[i] = tau[i];
      s.setState(x);
      return stepAcceleration(s, c);
    };
    const Vec6 aPassive = realise(xddPassive);
    const Vec6 a = realise(xddPassive + delta);
    return Result{a - aPassive, delta, a, xddPassive + delta};
  };
  // The feet pinned at their contact points, -r n from the sphere centres (n Bullet's ground normal), and, for
  // comparison, at the centres (the placement before the contact-point stance model, which needed 5 % and 15 % + 0.05
  // here).
  std::vector<Vec3> offsets;
  for (const ContactReading& f : s.contacts().feet) offsets.push_back(-r.config.footRadius * f.normal_W);
  const Result res = run({r.config.feet, {}, offsets});
  const Result centre = run({r.config.feet, {}, {}});
  auto change = [&](const Result& q) { return (q.realised - q.delta).norm() / q.delta.norm(); };
  auto absolute = [&](const Result& q) { return (q.a - q.desired).norm() / q.delta.norm(); };
  std::printf(
      "  four feet, rel. to |delta|: change off by %.3g, absolute by %.3g at the contact points; %.3g, %.3g at "
      "the centres\n",
      change(res), absolute(res), change(centre), absolute(centre));
  // Measured 5.2e-4 and 6.7e-4 at the contact points, 4.4e-2 and 4.3e-2 at the centres.
  // The realised change of acceleration equals the commanded change, component by component.
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(res.realised[i], delta[i], 0.005 * delta.norm()) << "component " << i;
  EXPECT_LT(change(res), 0.005) << "realised " << res.realised.transpose();
  // And the absolute acceleration is the desired one.
  EXPECT_LT(absolute(res), 0.01) << "a " << res.a.transpose() << "\ndesired " << res.desired.transpose();
  EXPECT_GT(absolute(centre), 2 * absolute(res)) << "the centre-pinned model is the worse one";
}

// The built-in robot as it is (series-spring knees) and with its knees made direct drives (the controller then
// emulates the spring and solves Eq. 55 for all six stance joints).
class KneeActuations : public ::testing::TestWithParam<KneeActuation> {};

TEST_P(KneeActuations, PairStanceActsAsTheStanceModelsPredict) {
  // One diagonal pair planted (rigid contact), the other retracted in the air: J~^T S_st^T is 6 x 4 (rank 4) with
  // spring knees, 6 x 6 (rank 5: a pair of point feet cannot turn the torso about the line through them) with
  // direct-drive knees. The controller's stance torques change the torso acceleration by
  // Lambda~^-1 J~^T S_st^T tau_st, as the closed-chain model says, measured as the difference of two Bullet steps
  // from the same state.
  Robot r = robot();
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
  // What Bullet applied in that step: joint torques (springs included) and the feet's contact forces and normals.
  const Eigen::VectorXd tauApplied = s.appliedTorques();
  const ContactReadings stepContacts = s.contacts();
  // Prediction of the closed-chain model for the same feet, pinned at their contact points (-r n from the sphere
  // centres, n Bullet's ground normal: world z here) and, for comparison, at the centres (the old placement).
  const int nj = r.model.numJoints();
  std::vector<int> frames;
  std::vector<Vec3> offsets;
  for (int f : GaitPhaseMachine::kPairFeet[d.pair]) {
    frames.push_back(r.config.feet[f]);
    offsets.push_back(-r.config.footRadius * s.contacts().feet[f].normal_W);
  }
  const Eigen::VectorXd dtau = cmd.tau - zero.tau;
  auto predictClosed = [&](const ContactSet& cs) {
    OperationalSpace os(r.model.nv);
    oscClosedRecursive(r.model, ws, x1.q, x1.nu, cs, groundMassHeuristic(r.model), os);
    return Vec6(os.Lambda.ldlt().solve(os.JbarT.rightCols(nj) * dtau));
  };
  const Vec6 predicted = predictClosed({frames, {}, offsets});
  const Vec6 predictedCentre = predictClosed({frames, {}, {}});
  EXPECT_GT(predicted.norm(), 0.5) << "the stance torques do something";
  const double err = (a - a0 - predicted).norm() / predicted.norm();
  const double errCentre = (a - a0 - predictedCentre).norm() / predictedCentre.norm();
  std::printf("  closed chain, %s knees: prediction error %.3g at the contact points, %.3g at the sphere centres\n",
              direct ? "direct" : "spring", err, errCentre);
  // Measured: 0.12 % (spring knees) and 2.7e-5 (direct) pinned at the contact points, against 10.3 % and 0.53 % at
  // the sphere centres with the same torques (a pinned centre cannot roll; Bullet's sphere rolls on its contact point).
  // The bound was 20 % with the centres (the old controller's torques: 11 % measured).
  EXPECT_LT(err, 0.01) << "realised " << (a - a0).transpose() << "\npredicted " << predicted.transpose();
  EXPECT_GT(errCentre, 2 * err) << "the centre-pinned model is the worse one";

  // The open-chain model (Table 1) with Bullet's forces of that step at the contact points predicts the torso
  // acceleration itself: Lambda xdd + b(F) = J-bar^T S^T tau.
  std::vector<int> cf;
  std::vector<Vec3> forces, cOffsets;
  for (int f = 0; f < 4; ++f)
    if (stepContacts.feet[f].inContact) {
      cf.push_back(r.config.feet[f]);
      forces.push_back(stepContacts.feet[f].force_W);
      cOffsets.push_back(-r.config.footRadius * stepContacts.feet[f].normal_W);
    }
  ASSERT_EQ(cf.size(), 2u);
  auto predictOpen = [&](const ContactSet& cs) {
    OperationalSpace os(r.model.nv);
    oscOpenRecursive(r.model, ws, x1.q, x1.nu, cs, os);
    return Vec6(os.Lambda.ldlt().solve(os.JbarT.rightCols(nj) * tauApplied - os.b));
  };
  const Vec6 open = predictOpen({cf, forces, cOffsets});
  const Vec6 openCentre = predictOpen({cf, forces, {}});
  const double errOpen = (open - a).norm() / a.norm();
  const double errOpenCentre = (openCentre - a).norm() / a.norm();
  std::printf(
      "  open chain, %s knees: prediction error %.3g with the forces at the contact points, %.3g at the "
      "centres\n",
      direct ? "direct" : "spring", errOpen, errOpenCentre);
  // Measured 2.8e-14 (spring) and 1.3e-14 (direct): exact up to round-off, Bullet applies these impulses at these
  // points; with the forces at the centres (rho x F dropped) 5.4 % and 2.0 %.
  EXPECT_LT(errOpen, 1e-9) << "Bullet " << a.transpose() << "\nTable 1 " << open.transpose();
  EXPECT_GT(errOpenCentre, 0.01) << "dropping rho x F is the worse model";
}

INSTANTIATE_TEST_SUITE_P(Knees, KneeActuations, ::testing::Values(KneeActuation::Spring, KneeActuation::Direct),
                         [](const auto& i) {
                           return std::string(i.param == KneeActuation::Spring ? "Spring" : "Direct");
                         });

// Lateral foot placement: the touchdown angles of a commanded foot offset (x ahead, y beside the leg's root), put
// through the controller's leg inverse and the leg's forward kinematics, land the foot at that offset. The old
// lateral angle asin(y / r) ignored that the leg inverse realises r cos(phi) sin(a): the foot landed at
// y cos(phi), 17.5 % short at phi = 0.6 rad (measured below on the same grid: worst 1.75e-2 m of 0.1 m).
TEST(LateralPlacement, LegInverseRealisesTheCommandedOffset) {
  const Robot& r = robot();
  const ControllerParams p;
  TrotController c(r.model, r.config, p, StanceMode::OscClosed, 1.0);
  const double len = p.legLengthTd;
  double worst = 0, worstOld = 0;
  for (int f = 0; f < 4; ++f) {
    const LegDescription& D = r.config.legs[f];
    const Vec3 rootOffset = D.root - D.chain.abadOrigin;
    // The foot relative to the leg's root (torso coordinates = heading frame at zero roll and pitch).
    auto footAt = [&](double phi, double a) {
      double qa, qh, qk;
      c.legInverse(f, Mat3::Identity(), phi, a, len, qa, qh, qk);
      return Vec3(legFootPosition(D.chain, Vec3(qa, qh, qk)) - rootOffset);
    };
    for (double phi0 = -0.6; phi0 <= 0.6 + 1e-12; phi0 += 0.15)
      for (double y = -0.1; y <= 0.1 + 1e-12; y += 0.025) {
        const double x = len * std::sin(phi0);
        double phi, a;
        TrotController::touchdownAngles(x, y, len, 0.9, phi, a);
        const Vec3 foot = footAt(phi, a);
        EXPECT_NEAR(foot.y(), y, 1e-9) << "leg " << f << " phi " << phi0 << " y " << y;
        EXPECT_NEAR(foot.x(), x, 1e-9) << "leg " << f << " phi " << phi0 << " y " << y;
        EXPECT_NEAR(foot.norm(), len, 1e-9);
        worst = std::max(worst, std::abs(foot.y() - y));
        worstOld = std::max(worstOld, std::abs(footAt(phi, std::asin(y / len)).y() - y));
      }
  }
  std::printf("  lateral placement: worst |y - y_cmd| %.3g m (old asin(y / r): %.3g m)\n", worst, worstOld);
  EXPECT_GT(worstOld, 0.01) << "the old formula lands short (the grid reaches the 17 % case)";
}

TEST(DirectDriveKnees, TheBuiltInRobotTrotsWithItsKneesMadeRigid) {
  Robot r = robot();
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

// Why the stance roll error of a fast trot is what it is: the two feet of a diagonal pair land a few ms apart, the
// first takes the impact alone, and its moment rolls the torso about the support diagonal, which the stance pair
// cannot torque once both feet are down. The torso's pitch at touchdown sets which foot leads and by how much, and
// step.pitch_nominal sets the pitch (positive pitch is nose down: the fore foot comes down first). On the shipped
// 3.6 m/s trot, its set-point moved by -5, 0 and +5 mrad: the fore foot's lead grows with the set-point, and the
// roll error is smaller where the pair lands closer together than where it lands furthest apart.
TEST(StanceRoll, FollowsThePairsTouchdownSpreadWhichThePitchSetPointSets) {
  double lead[3], spread[3], roll[3];
  const double offset[3] = {-0.005, 0, 0.005};
  const ControllerParams tuned = ControllerParams::load(kSrc + "/problems/params/trot-3.6.yaml");
  for (int k = 0; k < 3; ++k) {
    ControllerParams p = tuned;
    p.pitchNominal = tuned.pitchNominal + offset[k];
    const sim::SimulateSummary sum = trotFromStart(p, 3.6, 12);
    ASSERT_FALSE(sum.fell) << offset[k];
    lead[k] = sum.touchdownForeLeadMeanMs;
    spread[k] = sum.touchdownSpreadMeanMs;
    roll[k] = sum.stanceRollErrRmsDeg;
    std::printf("pitch set-point %+g rad: touchdown spread %.3g ms (fore lead %.3g), stance roll RMS %.3g deg\n",
                offset[k], spread[k], lead[k], roll[k]);
  }
  EXPECT_LT(lead[0], lead[1]);
  EXPECT_LT(lead[1], lead[2]);
  const int closest = static_cast<int>(std::min_element(spread, spread + 3) - spread);
  const int furthest = static_cast<int>(std::max_element(spread, spread + 3) - spread);
  ASSERT_NE(closest, furthest);
  EXPECT_GT(spread[furthest] - spread[closest], 1.0);  // ms: the set-point moves the landing
  EXPECT_LT(roll[closest], roll[furthest]);
}

// step.td_length_split: shorter fore legs and longer hind ones at touchdown move the pair's landing order without
// tilting the torso. The feet come down at about 1 m/s, so each millimetre of split moves the fore foot's lead by
// about a millisecond, and the stance roll tracking follows the spread as it does for the pitch set-point above.
// On the shipped 3.6 m/s trot, its split moved by -4, 0 and +4 mm.
TEST(StanceRoll, ShorterForeLegsAtTouchdownLandThePairsHindFootFirst) {
  double lead[3], spread[3], roll[3];
  const double offset[3] = {-0.004, 0, 0.004};
  const ControllerParams tuned = ControllerParams::load(kSrc + "/problems/params/trot-3.6.yaml");
  for (int k = 0; k < 3; ++k) {
    ControllerParams p = tuned;
    p.tdLengthSplit = tuned.tdLengthSplit + offset[k];
    const sim::SimulateSummary sum = trotFromStart(p, 3.6, 12);
    ASSERT_FALSE(sum.fell) << offset[k];
    lead[k] = sum.touchdownForeLeadMeanMs;
    spread[k] = sum.touchdownSpreadMeanMs;
    roll[k] = sum.stanceRollErrRmsDeg;
    std::printf("touchdown length split %+g m: fore lead %.3g ms, stance roll RMS %.3g deg\n", offset[k], lead[k],
                roll[k]);
  }
  EXPECT_GT(lead[0], lead[1]);
  EXPECT_GT(lead[1], lead[2]);
  // About a millisecond per millimetre (the feet's fall speed of about 1 m/s): 8 mm move it by 4 to 16 ms.
  EXPECT_GT(lead[0] - lead[2], 4.0);
  EXPECT_LT(lead[0] - lead[2], 16.0);
  const int closest = static_cast<int>(std::min_element(spread, spread + 3) - spread);
  const int furthest = static_cast<int>(std::max_element(spread, spread + 3) - spread);
  ASSERT_NE(closest, furthest);
  EXPECT_LT(roll[closest], roll[furthest]);
}

// swing.retraction: the swing leg sweeps back before touchdown so that the foot meets the ground at k times the
// torso's speed less its own. Without it the feet of hand.yaml at 1.5 m/s land skidding at 0.66 m/s on average
// (the tuned 3.6 m/s trots at 2-3.4 m/s) and the skid ends in a stick whose timing makes the strides wander; the
// foot's tangential speed at its first contact step (recorded, not the controller's estimate) falls as 1 - k.
TEST(SwingRetraction, TheFootMeetsTheGroundAtTheSpeedLeftAfterTheSweep) {
  const double k[3] = {0, 0.5, 1};
  double slip[3];
  for (int j = 0; j < 3; ++j) {
    ControllerParams p = ControllerParams::load(kSrc + "/problems/params/hand.yaml");
    p.retraction = k[j];
    sim::Trajectory tr;
    const sim::SimulateSummary sum = trotFromStart(p, 1.5, 12, &tr);
    ASSERT_FALSE(sum.fell) << k[j];
    double total = 0;
    int n = 0;
    const int time = tr.column("time_s");
    for (const char* f : {"lf", "rf", "lh", "rh"}) {
      const int contact = tr.column(std::string(f) + "_foot_contact"),
                speed = tr.column(std::string(f) + "_foot_slip_m_s");
      ASSERT_GE(contact, 0);
      ASSERT_GE(speed, 0);
      for (int i = 1; i < tr.rows(); ++i)
        if (tr.at(i, time) > 5 && tr.at(i, contact) > 0.5 && tr.at(i - 1, contact) < 0.5) total += tr.at(i, speed), ++n;
    }
    ASSERT_GT(n, 30);
    slip[j] = total / n;
    std::printf("swing.retraction %g: mean slip speed at touchdown %.3g m/s over %d touchdowns\n", k[j], slip[j], n);
  }
  EXPECT_GT(slip[0], 0.4);
  EXPECT_GT(slip[1], 0.3 * slip[0]);
  EXPECT_LT(slip[1], 0.7 * slip[0]);
  EXPECT_LT(slip[2], 0.2 * slip[0]);
}

// The speed integral on the mean forward speed since the previous touchdown: a trot's forward speed dips and
// recovers within each step, so an integral that drove the speed at touchdown to the command would leave the mean
// off it (1.479 m/s of 1.5 measured so); on the step's mean it leaves none.
TEST(SpeedIntegral, TheStepsMeanSpeedReachesTheCommand) {
  const sim::SimulateSummary sum = trotFromStart(ControllerParams::load(kSrc + "/problems/params/hand.yaml"), 1.5, 12);
  ASSERT_FALSE(sum.fell) << sum.fallReason << " at " << sum.survivedSeconds << " s";
  EXPECT_NEAR(sum.meanSpeedX, 1.5, 0.005);
}

// Heights and the pitch set-point come from the plane through the feet's latest contacts, not z = 0: the trot goes
// up and down slopes tracking its stance attitude as on flat ground (a controller that measured from z = 0 fell
// on both: 0.08 rad uphill at 2.2 s, -0.05 downhill at 2 s, the start standing every foot on the slope).
TEST(GroundPlane, TrotsUpAndDownSlopes) {
  const Robot& r = robot();
  for (double slope : {0.08, -0.05}) {
    sim::SimOptions so;
    so.terrain = sim::Terrain::parse("slope:" + std::to_string(slope));
    sim::Simulation s(r.model, r.config, so);
    TrotController c(r.model, r.config, ControllerParams::load(kSrc + "/problems/params/hand.yaml"),
                     StanceMode::OscClosed, 1.5);
    sim::startRun(s, c, sim::startState(s));
    sim::SimulateOptions opt;
    opt.duration = 8;
    opt.commandedSpeed = 1.5;
    opt.scoreAfter = 4;
    const sim::SimulateSummary sum = sim::simulate(s, c, opt, nullptr);
    EXPECT_FALSE(sum.fell) << "slope " << slope << ": " << sum.fallReason << " at " << sum.survivedSeconds << " s";
    EXPECT_NEAR(sum.meanSpeedX, 1.5, 0.1) << slope;  // the controller holds the horizontal speed
    EXPECT_LT(sum.stanceRollErrRmsDeg, 0.2) << slope;
    EXPECT_LT(sum.stancePitchErrRmsDeg, 0.2) << slope;
  }
}

// The paper's hip-torque baseline (Eqs. 56-57) with its hand-set gains (the defaults, hand.yaml): 30 s at 1.5 m/s
// within 0.1 m/s of the command (docs/control.md's baselines line). Faster, these gains fall: the paper's point.
TEST(HipTorqueBaseline, HandSetGainsTrotThirtySecondsAtOneAndAHalf) {
  const Robot& r = robot();
  for (double v : {1.5}) {
    sim::Simulation s(r.model, r.config);
    TrotController c(r.model, r.config, ControllerParams::load(kSrc + "/problems/params/hand.yaml"),
                     StanceMode::HipTorque, v);
    placeStanding(s, c);
    sim::SimulateOptions opt;
    opt.duration = 30;
    opt.commandedSpeed = v;
    const sim::SimulateSummary sum = sim::simulate(s, c, opt, nullptr);
    EXPECT_FALSE(sum.fell) << v << " m/s: " << sum.fallReason << " at " << sum.survivedSeconds << " s";
    EXPECT_NEAR(sum.meanSpeedX, v, 0.1) << v << " m/s";
  }
}

}  // namespace
}  // namespace gaittune
