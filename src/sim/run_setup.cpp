#include "gaittune/sim/run_setup.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <array>

#include "gaittune/common/splitmix.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/model/leg_kinematics.hpp"
#include "gaittune/model/robot.hpp"

namespace gaittune::sim {

namespace {
// A draw in [-a, a) (common/splitmix.hpp: a perturbation seed means the same state everywhere).
double uniform(SplitMix64& rng, double a) { return a * (2.0 * rng.unit() - 1.0); }
}  // namespace

RobotState startState(const Simulation& sim, const StartOptions& o) {
  const Model& model = sim.model();
  const RobotConfig& cfg = sim.config();
  RobotState x0 = sim.state();
  const int nj = model.numJoints();
  x0.nu.setZero();
  x0.nu[3] = o.forwardSpeed;
  if (o.perturbSeed != 0) {
    SplitMix64 rng{o.perturbSeed};
    const StartPerturbation& p = o.perturbation;
    // Rates scale with 1 / T and speeds with l / T, T = sqrt(l / l_ref) the Froude time of the robot.
    const double T = std::sqrt(thresholdScale(model, cfg).length);
    for (int j = 0; j < nj; ++j) {
      const JointLimits& L = model.bodies[j + 1].limits;
      x0.q[7 + j] = std::clamp(x0.q[7 + j] + uniform(rng, p.jointAngle), L.lower, L.upper);
    }
    for (int i = 0; i < 3; ++i) x0.nu[i] += uniform(rng, p.baseAngularRate / T);
    for (int i = 3; i < 6; ++i) x0.nu[i] += uniform(rng, p.baseVelocity * T);
    for (int j = 0; j < nj; ++j) x0.nu[6 + j] += uniform(rng, p.jointRate / T);
  }
  // On a slope every foot starts on the surface below it: each leg is lengthened or shortened by inverse kinematics
  // (the torso level, the legs vertical, as a robot stands on an incline), about the mean. Level legs of equal length
  // leave the feet at one end x tan(slope) above the surface (x their hips' fore-aft offset): the trot's first
  // stance pair then stands on one foot, the controller reads that foot's liftoff as flight and retracts all four
  // legs, and the torso falls.
  DynamicsWorkspace ws(model);
  if (sim.options().terrain.kind == Terrain::Kind::Slope && sim.options().terrain.slope != 0 && cfg.legs.size() == 4 &&
      x0.q.segment<4>(3).isApprox(Eigen::Vector4d(1, 0, 0, 0), 0)) {
    forwardKinematics(model, ws, x0.q);
    std::array<double, 4> dz{};
    double mean = 0;
    for (int f = 0; f < 4; ++f) {
      const Vec3 p = framePositionWorld(model, ws, cfg.legs[f].chain.foot);
      dz[f] = sim.groundHeight(p.x(), p.y()) - p.z();  // the surface relative to the foot
      mean += dz[f] / 4;
    }
    for (int f = 0; f < 4; ++f) {
      const LegDescription& L = cfg.legs[f];
      const Vec3 q(x0.q[7 + L.joint[0]], x0.q[7 + L.joint[1]], x0.q[7 + L.joint[2]]);
      const LegInverseResult r = legInverse(L.chain, legFootPosition(L.chain, q) + Vec3(0, 0, dz[f] - mean), q, true);
      for (int i = 0; i < 3; ++i) x0.q[7 + L.joint[i]] = r.q[i];
    }
  }
  // Rest the lowest foot sphere on the terrain.
  forwardKinematics(model, ws, x0.q);
  double lift = -1e300;
  for (int f : cfg.feet) {
    const Vec3 p = framePositionWorld(model, ws, f);
    lift = std::max(lift, sim.groundHeight(p.x(), p.y()) + cfg.footRadius - p.z());
  }
  if (cfg.feet.empty()) lift = 0;
  x0.q[2] += lift + o.dropHeight;
  return x0;
}

void startRun(Simulation& sim, Controller& controller, const RobotState& x0) {
  sim.setState(x0);
  Commands first;
  first.resize(sim.model(), sim.config());
  controller.reset(sim.state(), sim.time());
  controller.compute(sim.time(), sim.state(), sim.contacts(), first);
  if (first.kneeDelta.size()) sim.setKneeDelta(first.kneeDelta);
}

void applyBaseForce(Simulation& sim, const Vec3& f) { sim.multiBody()->addBaseForce(btVector3(f.x(), f.y(), f.z())); }

Vec3 pushForceAt(const std::vector<Push>& pushes, double t) {
  Vec3 f = Vec3::Zero();
  for (const Push& p : pushes)
    if (t >= p.time - 1e-12 && t < p.time + p.duration - 1e-12) f += p.force_W;
  return f;
}

}  // namespace gaittune::sim
