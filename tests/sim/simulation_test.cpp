// The Bullet simulation against our dynamics (one-step acceleration vs ABA, mass matrix vs CRBA), standing,
// a passive drop (no energy gain), determinism and bad input.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>

#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/control/stand_controller.hpp"
#include "gaittune/dynamics/aba.hpp"
#include "gaittune/dynamics/crba.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/model/urdf.hpp"
#include "gaittune/model/urdf_collision.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "support/bullet_inverse_dynamics.hpp"
#include "support/temp_dir.hpp"

namespace gaittune {
namespace {

namespace bid = btInverseDynamicsBullet3;

const std::string kSrc = GAITTUNE_SOURCE_DIR;

Robot loadRobot(const std::string& urdf, bool withYaml) {
  Robot r;
  r.model = loadUrdf(kSrc + "/models/" + urdf);
  attachUrdfCollisions(r.model, kSrc + "/models/" + urdf);
  r.config = withYaml ? io::loadRobotConfig(io::robotConfigPathFor(kSrc + "/models/" + urdf), r.model)
                      : defaultRobotConfig(r.model);
  return r;
}

RobotState randomState(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  RobotState x = RobotState::neutral(model);
  x.q.head<3>() = Vec3(u(rng), u(rng), 1 + u(rng));
  x.setBaseOrientation(Quat(u(rng), u(rng), u(rng), u(rng)).normalized());
  for (int j = 0; j < model.numJoints(); ++j) {
    const JointLimits& L = model.bodies[j + 1].limits;
    const double lo = std::max(L.lower, -1.5), hi = std::min(L.upper, 1.5);
    x.q[7 + j] = lo + (hi - lo) * (0.2 + 0.6 * (0.5 + 0.5 * u(rng)));  // well inside the limits
  }
  for (int i = 0; i < model.nv; ++i) x.nu[i] = 2 * u(rng);
  return x;
}

// Free floating, gravity on, known torques: the velocity change Bullet integrates over one tiny step, read
// back in our convention, is our ABA's nudot. dt = 1e-8 s: the finite difference's O(dt) error (~1e-8
// relative) and its rounding (~1e-8) both sit far below the 1e-6 tolerance.
class SimVersusDynamics : public ::testing::TestWithParam<const char*> {};

TEST_P(SimVersusDynamics, OneStepAccelerationMatchesAba) {
  Robot r = loadRobot(GetParam(), false);
  sim::SimOptions opt;
  opt.ground = false;
  opt.dt = 1e-8;
  sim::Simulation sim(r.model, r.config, opt);
  DynamicsWorkspace ws(r.model);
  std::mt19937 rng(3);
  Commands cmd;
  cmd.resize(r.model, r.config);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const RobotState x0 = randomState(r.model, rng);
    for (int j = 0; j < cmd.tau.size(); ++j) cmd.tau[j] = 20 * u(rng);
    sim.setState(x0);
    sim.step(cmd);
    const Eigen::VectorXd fd = (sim.state().nu - x0.nu) / opt.dt;
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(r.model.nv), nudot(r.model.nv);
    tau.tail(r.model.numJoints()) = sim.appliedTorques();
    aba(r.model, ws, x0.q, x0.nu, tau, nudot);
    EXPECT_LE((fd - nudot).norm(), 1e-6 * nudot.norm())
        << "trial " << trial << "\nBullet " << fd.transpose() << "\nABA    " << nudot.transpose();
  }
}

// Bullet's mass matrix of the btMultiBody we built, from the multibody's own link data (COM frames, principal
// inertias, pivot offsets as Bullet stores them) through BulletInverseDynamics, mapped to our velocity
// coordinates (Bullet's base velocity is the COM's in principal axes): equals our CRBA.
TEST_P(SimVersusDynamics, BulletMassMatrixEqualsCrba) {
  Robot r = loadRobot(GetParam(), false);
  sim::SimOptions opt;
  opt.ground = false;
  sim::Simulation sim(r.model, r.config, opt);
  btMultiBody* mb = sim.multiBody();
  auto toV = [](const btVector3& v) { return bid::vec3(v); };
  bid::MultiBodyTree tree;
  // Body frames for Bullet ID: at each pivot, oriented as Bullet's link (COM) frame; the base's at its COM.
  {
    const btVector3 I0 = mb->getBaseInertia();
    btMatrix3x3 I;
    I.setValue(I0.x(), 0, 0, 0, I0.y(), 0, 0, 0, I0.z());
    ASSERT_EQ(
        tree.addBody(0, -1, bid::FLOATING, toV(btVector3(0, 0, 0)), bid::mat33(btMatrix3x3::getIdentity()),
                     toV(btVector3(0, 0, 1)), mb->getBaseMass(), toV(btVector3(0, 0, 0)), bid::mat33(I), 0, nullptr),
        0);
  }
  for (int i = 0; i < mb->getNumLinks(); ++i) {
    const btMultibodyLink& L = mb->getLink(i);
    const btVector3 d = L.m_dVector;  // pivot -> COM, this frame
    const btVector3 parentD = L.m_parent >= 0 ? mb->getLink(L.m_parent).m_dVector : btVector3(0, 0, 0);
    const btVector3 r = parentD + L.m_eVector;  // parent pivot -> this pivot, parent frame
    btMatrix3x3 I;
    I.setValue(L.m_inertiaLocal.x(), 0, 0, 0, L.m_inertiaLocal.y(), 0, 0, 0, L.m_inertiaLocal.z());
    btMatrix3x3 dd;  // parallel axis: I_pivot = I_com + m (|d|^2 1 - d d^T)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) dd[a][b] = L.m_mass * ((a == b ? d.length2() : 0) - d[a] * d[b]);
    const bool revolute = L.m_jointType == btMultibodyLink::eRevolute;
    ASSERT_EQ(tree.addBody(i + 1, L.m_parent + 1, revolute ? bid::REVOLUTE : bid::PRISMATIC, toV(r),
                           bid::mat33(btMatrix3x3(L.m_zeroRotParentToThis)),
                           toV(revolute ? L.getAxisTop(0) : L.getAxisBottom(0)), L.m_mass, toV(d), bid::mat33(I + dd),
                           0, nullptr),
              0);
  }
  ASSERT_EQ(tree.finalize(), 0);
  DynamicsWorkspace ws(r.model);
  std::mt19937 rng(5);
  // nu_Bullet = T nu_ours with T = blockdiag(CX_0, 1): C the base's COM frame (origin c0, axes Rc0).
  const Vec3 c0 = r.model.bodies[0].inertia.com();
  const btQuaternion& zero = mb->getWorldToBaseRot();
  (void)zero;
  for (int trial = 0; trial < 5; ++trial) {
    const RobotState x = randomState(r.model, rng);
    sim.setState(x);
    // Bullet's base axes relative to our base frame, from the simulator's own base pose.
    const btMatrix3x3 R_CW(mb->getWorldToBaseRot());
    Mat3 R_WC;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) R_WC(a, b) = R_CW[b][a];
    const Mat3 Rc0 = x.baseOrientation().toRotationMatrix().transpose() * R_WC;
    bid::vecx q(r.model.nv);
    for (int i = 0; i < 6; ++i) q(i) = 0;
    for (int j = 0; j < r.model.numJoints(); ++j) q(6 + j) = mb->getJointPos(j);
    bid::matxx Hb(r.model.nv, r.model.nv);
    ASSERT_EQ(tree.calculateMassMatrix(q, &Hb), 0);
    Eigen::MatrixXd H(r.model.nv, r.model.nv);
    for (int a = 0; a < r.model.nv; ++a)
      for (int b = 0; b < r.model.nv; ++b) H(a, b) = Hb(a, b);
    Eigen::MatrixXd T = Eigen::MatrixXd::Identity(r.model.nv, r.model.nv);
    T.topLeftCorner<6, 6>() = Transform{Rc0.transpose(), c0}.matrix();
    const Eigen::MatrixXd Hours = T.transpose() * H * T;
    crba(r.model, ws, x.q);
    EXPECT_LE((Hours - ws.H).norm(), 1e-10 * ws.H.norm()) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, SimVersusDynamics, ::testing::Values("quadruped.urdf", "test/hexapod.urdf"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// The stand pose with the feet on the ground, the knee actuators where the controller wants them.
void placeStanding(sim::Simulation& sim, Controller& ctl, double above = 0) {
  const Model& m = sim.model();
  RobotState x = RobotState::neutral(m);
  x.q.tail(m.numJoints()) = sim.config().standPose;
  DynamicsWorkspace ws(m);
  forwardKinematics(m, ws, x.q);
  double lift = -1e300;
  for (int f : sim.config().feet) lift = std::max(lift, sim.config().footRadius - framePositionWorld(m, ws, f).z());
  x.q[2] = lift + above;
  sim.setState(x);
  Commands c;
  c.resize(m, sim.config());
  ctl.reset(x, 0);
  ctl.compute(0, x, sim.contacts(), c);
  sim.setKneeDelta(c.kneeDelta);
}

TEST(Simulation, StandsTenSecondsWithoutDrift) {
  Robot r = loadRobot("quadruped.urdf", true);
  sim::Simulation sim(r.model, r.config);
  StandController ctl(r.model, sim.config());
  placeStanding(sim, ctl);
  sim::SimulateOptions opt;
  opt.duration = 10;
  sim::Trajectory traj;
  const auto s = sim::simulate(sim, ctl, opt, &traj);
  EXPECT_FALSE(s.fell) << s.fallReason;
  EXPECT_LT(s.footDriftMax, 1e-3);
  EXPECT_NEAR(s.grfZOverMg, 1.0, 0.01);
  const double mg = r.model.totalMass() * 9.81;
  EXPECT_NEAR(sim.contacts().totalForce_W().z(), mg, 0.01 * mg);  // and at the end, not only on average
  EXPECT_LT(sim.contacts().totalForce_W().head<2>().norm(), 0.01 * mg);
  int bodyCol = traj.column("body_contact");
  for (int row = 0; row < traj.rows(); ++row) ASSERT_EQ(traj.at(row, bodyCol), 0) << "row " << row;
}

// A controller doing nothing: joints free, knee springs at their rest set-point.
class Passive final : public Controller {
 public:
  explicit Passive(Eigen::VectorXd delta) : delta_(std::move(delta)) {}
  std::string name() const override { return "passive"; }
  void reset(const RobotState&, double) override {}
  void compute(double, const RobotState&, const ContactReadings&, Commands& out) override {
    out.tau.setZero();
    out.kneeDelta = delta_;
  }
  Eigen::VectorXd delta_;
};

double totalEnergy(const sim::Simulation& sim) {
  const Model& m = sim.model();
  DynamicsWorkspace ws(m);
  forwardKinematics(m, ws, sim.state().q, sim.state().nu);
  double e = kineticEnergy(m, ws) + potentialEnergy(m, ws);
  for (size_t k = 0; k < sim.config().knees.size(); ++k)
    e += sim.config().spring.energy(sim.state().q[7 + sim.config().knees[k] - 1], sim.kneeDelta()[k]);
  return e;
}

TEST(Simulation, DropOntoPassiveSpringsGainsNoEnergy) {
  Robot r = loadRobot("quadruped.urdf", true);
  sim::Simulation sim(r.model, r.config);
  StandController stand(r.model, sim.config());
  placeStanding(sim, stand, 0.2);
  Passive passive(sim.kneeDelta());
  const double e0 = totalEnergy(sim);
  double emax = e0, eFlightEnd = e0;
  bool touched = false;
  for (int k = 0; k < 1000; ++k) {
    Commands c;
    c.resize(r.model, sim.config());
    passive.compute(sim.time(), sim.state(), sim.contacts(), c);
    sim.step(c);
    const double e = totalEnergy(sim);
    emax = std::max(emax, e);
    bool any = false;
    for (const auto& f : sim.contacts().feet) any |= f.inContact;
    if (!touched && !any) eFlightEnd = e;
    touched |= any;
  }
  ASSERT_TRUE(touched);
  const double scale = r.model.totalMass() * 9.81 * 0.2;  // the drop's potential energy
  EXPECT_LE(eFlightEnd - e0, 1e-3 * scale) << "energy drift in flight";
  EXPECT_LE(emax - e0, 1e-3 * scale) << "energy gained across the bounce";
  EXPECT_LT(totalEnergy(sim), e0 - 0.1 * scale) << "contact and spring damping dissipate";
}

TEST(Simulation, DeterministicBitForBit) {
  Robot r = loadRobot("quadruped.urdf", true);
  std::vector<double> runs[2];
  for (auto& out : runs) {
    sim::Simulation sim(r.model, r.config);
    StandController ctl(r.model, sim.config());
    placeStanding(sim, ctl, 0.05);  // a drop: contacts made and broken
    sim::SimulateOptions opt;
    opt.duration = 2;
    sim::Trajectory traj;
    sim::simulate(sim, ctl, opt, &traj);
    out = traj.data;
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  EXPECT_EQ(std::memcmp(runs[0].data(), runs[1].data(), runs[0].size() * sizeof(double)), 0);
}

// Skipping the narrow phase of links far above a ground plane (SimOptions::cullDistantPlanePairs) must leave
// the physics bit for bit as Bullet computes it without the skip: the trot at 3.6 m/s on flat ground, on a
// slope and on the step field (whose catch plane is a plane too) until it falls on the rough ones (body parts
// touch: contacts on links the skip had left out), and a drop onto the stand controller (every foot lands).
TEST(Simulation, CullingDistantPlanePairsLeavesTheTrajectoryBitIdentical) {
  Robot r = loadRobot("quadruped.urdf", true);
  for (const char* terrain : {"flat", "slope:0.03", "steps:0.02", "drop"}) {
    SCOPED_TRACE(terrain);
    const bool drop = std::string(terrain) == "drop";
    std::vector<double> runs[2];
    bool fell[2] = {false, false};
    for (int cull = 0; cull < 2; ++cull) {
      sim::SimOptions so;
      so.cullDistantPlanePairs = cull == 1;
      if (!drop) so.terrain = sim::Terrain::parse(terrain);
      sim::Simulation sim(r.model, r.config, so);
      std::unique_ptr<Controller> ctl;
      if (drop) {
        ctl = std::make_unique<StandController>(r.model, sim.config());
      } else {
        const ControllerContext ctx{r.model, sim.config(), 1000, kSrc + "/problems/params/hand.yaml", 3.6};
        ctl = makeController("osc-closed", ctx);
      }
      sim::StartOptions start;
      start.dropHeight = drop ? 0.1 : 0.0;
      sim::startRun(sim, *ctl, sim::startState(sim, start));
      sim::SimulateOptions opt;
      opt.duration = drop ? 2 : 6;
      opt.commandedSpeed = drop ? 0 : 3.6;
      sim::Trajectory traj;
      fell[cull] = sim::simulate(sim, *ctl, opt, &traj).fell;
      runs[cull] = traj.data;
    }
    ASSERT_EQ(runs[0].size(), runs[1].size());
    EXPECT_GT(runs[0].size(), 1000u);
    EXPECT_EQ(fell[0], fell[1]);
    EXPECT_EQ(std::memcmp(runs[0].data(), runs[1].data(), runs[0].size() * sizeof(double)), 0);
  }
}

// The touchdown groups of the summary against the recorded contact flags: the same onsets grouped here from the
// trajectory's columns, the fore foot of each pair told by its name (lf, rf are the fore feet of the built-in robot).
TEST(Simulation, TouchdownGroupsAreTheRecordedContactOnsets) {
  Robot r = loadRobot("quadruped.urdf", true);
  sim::Simulation sim(r.model, r.config);
  const ControllerContext ctx{r.model, sim.config(), 1000, kSrc + "/problems/params/hand.yaml", 1.5};
  auto ctl = makeController("osc-closed", ctx);
  sim::startRun(sim, *ctl, sim::startState(sim));
  sim::SimulateOptions opt;
  opt.duration = 8;
  opt.scoreAfter = 3;
  opt.commandedSpeed = 1.5;
  sim::Trajectory traj;
  const sim::SimulateSummary s = sim::simulate(sim, *ctl, opt, &traj);
  ASSERT_FALSE(s.fell);
  const int nf = static_cast<int>(r.config.feet.size());
  std::vector<int> col(nf);
  std::vector<bool> fore(nf);
  for (int f = 0; f < nf; ++f) {
    const std::string n = r.model.frames[r.config.feet[f]].name;
    col[f] = traj.column(n + "_contact");
    ASSERT_GE(col[f], 0) << n;
    fore[f] = n[1] == 'f';
  }
  const int cT = traj.column("time_s");
  std::vector<std::pair<double, int>> onsets;  // (time, foot), scored window only
  for (int row = 1; row < traj.rows(); ++row)
    for (int f = 0; f < nf; ++f)
      if (traj.at(row, col[f]) > 0.5 && traj.at(row - 1, col[f]) < 0.5 && traj.at(row, cT) >= 3 - 1e-9)
        onsets.push_back({traj.at(row, cT), f});
  int groups = 0;
  double spreadSum = 0, spreadMax = 0, leadSum = 0;
  int pairs = 0;
  for (size_t i = 0; i < onsets.size();) {
    size_t j = i + 1;
    while (j < onsets.size() && onsets[j].first - onsets[i].first <= 0.03 + 1e-9) ++j;
    if (j - i >= 2) {
      ++groups;
      const double spread = onsets[j - 1].first - onsets[i].first;
      spreadSum += spread;
      spreadMax = std::max(spreadMax, spread);
      if (j - i == 2) {
        ++pairs;
        const auto& a = onsets[i];
        const auto& b = onsets[i + 1];
        ASSERT_NE(fore[a.second], fore[b.second]) << "a trot pair is a fore and a hind foot";
        leadSum += fore[a.second] ? b.first - a.first : a.first - b.first;
      }
    }
    i = j;
  }
  EXPECT_GT(groups, 15);  // 5 s of a 1.5 m/s trot
  EXPECT_EQ(s.touchdownGroups, groups);
  EXPECT_NEAR(s.touchdownSpreadMeanMs, 1e3 * spreadSum / groups, 1e-9);
  EXPECT_NEAR(s.touchdownSpreadMaxMs, 1e3 * spreadMax, 1e-9);
  ASSERT_GT(pairs, 0);
  EXPECT_NEAR(s.touchdownForeLeadMeanMs, 1e3 * leadSum / pairs, 1e-9);
}

TEST(Simulation, SetStateIsExactAndRepeatable) {
  Robot r = loadRobot("quadruped.urdf", true);
  sim::Simulation sim(r.model, r.config);
  StandController ctl(r.model, sim.config());
  placeStanding(sim, ctl, 0.02);
  Commands c;
  c.resize(r.model, sim.config());
  for (int k = 0; k < 300; ++k) {
    ctl.compute(sim.time(), sim.state(), sim.contacts(), c);
    sim.step(c);
  }
  const RobotState mid = sim.state();
  const Eigen::VectorXd delta = sim.kneeDelta();
  sim.setState(mid);
  EXPECT_LE((sim.state().q - mid.q).cwiseAbs().maxCoeff(), 1e-15);
  std::vector<Eigen::VectorXd> a, b;
  for (auto* out : {&a, &b}) {
    sim.setState(mid);
    sim.setKneeDelta(delta);
    for (int k = 0; k < 200; ++k) {
      ctl.compute(sim.time(), sim.state(), sim.contacts(), c);
      sim.step(c);
      out->push_back(sim.state().q);
    }
  }
  for (size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(a[k] == b[k]) << "step " << k;
}

// models/README.md "Knee spring": knee torque = k (theta0 + delta - theta) - c theta_dot in flexion coordinates
// (+ the controller's knee torque), clipped to the URDF effort limit, with delta moving toward its command at
// most delta_rate_max per second. The table's values, and the torque Bullet is given in one step.
TEST(Simulation, KneeSpringTorqueIsTheSeriesElasticLawAtTheDocumentedValues) {
  Robot r = loadRobot("quadruped.urdf", true);
  const RobotConfig& cfg = r.config;
  ASSERT_EQ(cfg.knees.size(), 4u);
  EXPECT_EQ(cfg.spring.stiffness, 280);
  EXPECT_EQ(cfg.spring.damping, 6);
  EXPECT_EQ(cfg.spring.deltaRateMax, 10);
  for (double f0 : cfg.kneeRest) EXPECT_EQ(f0, 0.9);
  sim::Simulation sim(r.model, r.config);
  const Model& m = sim.model();
  const int nj = m.numJoints();
  RobotState x = RobotState::neutral(m);
  x.q.tail(nj) = cfg.standPose;
  x.q[2] = 2;  // in the air: the knee torque does not depend on contact
  // Knee k: flexion 0.9 + 0.05 (k - 1.5) around the rest angle, flexion rate 0.3 k rad/s.
  for (int k = 0; k < 4; ++k) {
    const int j = cfg.knees[k] - 1;
    x.q[7 + j] = cfg.kneeStraight[k] + cfg.kneeSign[k] * (0.9 + 0.05 * (k - 1.5));
    x.nu[6 + j] = cfg.kneeSign[k] * 0.3 * k;
  }
  sim.setState(x);
  const Eigen::VectorXd delta0 = Eigen::VectorXd::Constant(4, 0.02);
  sim.setKneeDelta(delta0);
  Commands c;
  c.resize(m, sim.config());
  c.tau.setZero();
  c.kneeDelta = Eigen::VectorXd::Constant(4, 1.0);  // far above: delta moves at its rate limit
  c.tau[cfg.knees[3] - 1] = 7;                      // the controller's own knee torque adds
  sim.step(c);
  const double dDelta = 10 * sim.dt();
  for (int k = 0; k < 4; ++k) {
    const int j = cfg.knees[k] - 1;
    EXPECT_NEAR(sim.kneeDelta()[k], 0.02 + dDelta, 1e-15) << "knee " << k;
    const double flex = 0.9 + 0.05 * (k - 1.5), flexRate = 0.3 * k;
    const double springFlexion = 280 * (0.9 + (0.02 + dDelta) - flex) - 6 * flexRate;  // N*m along flexion
    const double expected = cfg.kneeSign[k] * springFlexion + (k == 3 ? 7 : 0);
    EXPECT_NEAR(sim.appliedTorques()[j], expected, 1e-9) << "knee " << k;
  }
  // Spring and controller torque together past the URDF's effort limit (400 N*m): clipped to it.
  const int j0 = cfg.knees[0] - 1;
  x.q[7 + j0] = cfg.kneeStraight[0] + cfg.kneeSign[0] * 0.3;
  x.nu.setZero();
  sim.setState(x);
  sim.setKneeDelta(delta0);
  c.kneeDelta = delta0;
  c.tau.setZero();
  c.tau[j0] = cfg.kneeSign[0] * 300;
  const double limit = m.bodies[j0 + 1].limits.effort;
  ASSERT_LT(limit, 300 + 280 * (0.9 + 0.02 - 0.3)) << "the test needs a torque past the limit";
  sim.step(c);
  EXPECT_EQ(sim.appliedTorques()[j0], cfg.kneeSign[0] * limit);
}

// docs/robustness.md: a fall is body contact with the ground, |roll| or |pitch| beyond 30 degrees, or the torso
// below half its initial height above the ground; each criterion alone, with the others switched off.
TEST(Simulation, FallCriteriaAreBodyContactTiltAndHalfTheHeight) {
  Robot r = loadRobot("quadruped.urdf", true);
  const Model& m = r.model;
  auto run = [&](double roll, double height, double fallAngle, double heightFraction, double duration) {
    sim::Simulation sim(r.model, r.config);
    Passive ctl(Eigen::VectorXd::Zero(static_cast<int>(r.config.knees.size())));
    RobotState x = RobotState::neutral(m);
    x.q.tail(m.numJoints()) = r.config.standPose;
    x.q[2] = height;
    x.setBaseOrientation(Quat(Eigen::AngleAxisd(roll, Vec3::UnitX())));
    sim.setState(x);
    sim::SimulateOptions opt;
    opt.duration = duration;
    opt.record = false;
    opt.fallAngle = fallAngle;
    opt.fallHeightFraction = heightFraction;
    return sim::simulate(sim, ctl, opt);
  };
  const double deg30 = 30 * M_PI / 180;
  // Tilt: 31 degrees in the air is a fall at the first control step, 29 degrees is not.
  const auto tilted = run(31 * M_PI / 180, 3, deg30, 0, 0.05);
  EXPECT_TRUE(tilted.fell);
  EXPECT_EQ(tilted.fallReason, "roll/pitch");
  EXPECT_NE(tilted.fallCause.find("roll 31 deg"), std::string::npos) << tilted.fallCause;
  EXPECT_LE(tilted.survivedSeconds, 0.0011);
  EXPECT_FALSE(run(29 * M_PI / 180, 3, deg30, 0, 0.05).fell);
  // Height: level, dropped from 2 m with nothing below for 1.5 m: below 1 m after sqrt(2 * 1 m / g) of free fall.
  const auto dropped = run(0, 2, deg30, 0.5, 1);
  EXPECT_TRUE(dropped.fell);
  EXPECT_EQ(dropped.fallReason, "height");
  EXPECT_NEAR(dropped.survivedSeconds, std::sqrt(2 * 1.0 / 9.81), 0.003);
  // Body contact: upside down from 1 m (tilt and height criteria off) lands on its back.
  const auto flipped = run(M_PI, 1, 4, 0, 1.5);
  EXPECT_TRUE(flipped.fell);
  EXPECT_EQ(flipped.fallReason, "body contact");
  EXPECT_GT(flipped.survivedSeconds, 0.2);
  // The cause names the body that touched: upside down, the torso lands first.
  EXPECT_EQ(flipped.fallCause.rfind("torso touched the ground", 0), 0u) << flipped.fallCause;
}

TEST(Simulation, BadInputIsAClearError) {
  Robot r = loadRobot("quadruped.urdf", true);
  sim::Simulation sim(r.model, r.config);
  RobotState x = sim.state();
  x.nu[4] = std::nan("");
  EXPECT_THROW(sim.setState(x), InputError);
  ControllerContext ctx{r.model, r.config, 1000, "", 0};
  try {
    makeController("trot-magic", ctx);
    FAIL() << "no error for an unknown controller";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stand"), std::string::npos) << e.what();
  }
  // A spring section without its stiffness.
  const std::string dir = gaittune::testing::uniqueTempDir("sim_bad_input");
  const std::string path = dir + "/missing_spring.yaml";
  {
    std::ofstream f(path);
    f << "knee_spring:\n  damping_nms_per_rad: 6\n  rest_angle_rad: 0.9\n  delta_rate_max_rad_per_s: 10\n";
  }
  try {
    io::loadRobotConfig(path, r.model);
    FAIL() << "no error for a missing spring field";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "knee_spring.stiffness_nm_per_rad");
  }
  // The command line maps it to exit code 2.
  const std::string cmd =
      std::string(GAITTUNE_BINARY) + " simulate --controller nope --out " + dir + "/x > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}

// Friction: the robot standing, launched sideways at 1 m/s: while a foot slides, its horizontal over vertical
// ground force is the kinetic coefficient 0.6 (not Bullet's product of the two colliders'
// coefficients: 0.36 if both carried 0.6), and sliding ends with the feet stuck.
TEST(Simulation, SlidingFeetFeelTheKineticCoefficient) {
  Robot r = loadRobot("quadruped.urdf", true);
  sim::Simulation sim(r.model, r.config);
  StandController ctl(r.model, sim.config());
  placeStanding(sim, ctl);
  Commands c;
  c.resize(r.model, sim.config());
  for (int k = 0; k < 200; ++k) {  // settle
    ctl.compute(sim.time(), sim.state(), sim.contacts(), c);
    sim.step(c);
  }
  RobotState x = sim.state();
  x.nu.segment<3>(3) += Vec3(0, 1.0, 0);  // base coordinates = world here (level, yaw 0)
  sim.setState(x);
  double ratioMin = 1e9, ratioMax = 0;
  int sliding = 0;
  std::vector<double> slipBefore(sim.contacts().feet.size(), 0.0);
  for (int k = 0; k < 40; ++k) {
    ctl.compute(sim.time(), sim.state(), sim.contacts(), c);
    sim.step(c);
    // A foot that slipped in the previous step carries the kinetic coefficient and, still sliding, sits on
    // the edge of its friction cone.
    for (size_t f = 0; f < slipBefore.size(); ++f) {
      const auto& cf = sim.contacts().feet[f];
      if (slipBefore[f] > 0.02 && cf.slipSpeed > 0.02 && cf.force_W.z() > 1) {
        const double ratio = cf.force_W.head<2>().norm() / cf.force_W.z();
        ratioMin = std::min(ratioMin, ratio);
        ratioMax = std::max(ratioMax, ratio);
        ++sliding;
      }
      slipBefore[f] = cf.slipSpeed;
    }
  }
  EXPECT_GT(sliding, 4);
  EXPECT_NEAR(ratioMin, 0.6, 0.01);
  EXPECT_NEAR(ratioMax, 0.6, 0.01);
  for (int k = 0; k < 500; ++k) {
    ctl.compute(sim.time(), sim.state(), sim.contacts(), c);
    sim.step(c);
  }
  for (const auto& f : sim.contacts().feet) EXPECT_LT(f.slipSpeed, 1e-3);
}

}  // namespace
}  // namespace gaittune
