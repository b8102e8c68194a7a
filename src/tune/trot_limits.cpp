#include "gaittune/tune/trot_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_params.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/model/leg_kinematics.hpp"

namespace gaittune::tune {

namespace {

// d(leg length)/d(knee flexion) at the stand pose, by finite differences of the leg's own kinematics.
double lengthPerFlexion(const RobotConfig& c, const LegDescription& L) {
  Vec3 q(c.standPose[L.joint[0]], c.standPose[L.joint[1]], c.standPose[L.joint[2]]);
  constexpr double h = 1e-4;
  Vec3 qp = q, qm = q;
  qp[2] = L.kneeFromFlexion(L.flexion(q[2]) + h);
  qm[2] = L.kneeFromFlexion(L.flexion(q[2]) - h);
  const Vec3 root = L.root - L.chain.abadOrigin;
  return std::abs((legFootPosition(L.chain, qp) - root).norm() - (legFootPosition(L.chain, qm) - root).norm()) /
         (2 * h);
}

// Joint torques that hold force F (world z, up) at the foot in the stand pose: tau = J^T F.
Vec3 holdingTorques(const RobotConfig& c, const LegDescription& L, double force) {
  const Vec3 q(c.standPose[L.joint[0]], c.standPose[L.joint[1]], c.standPose[L.joint[2]]);
  Vec3 p;
  Mat3 J;
  legFootJacobian(L.chain, q, p, J);
  return J.transpose() * Vec3(0, 0, force);
}

}  // namespace

TrotLimits trotLimits(const Robot& robot) {
  const Model& m = robot.model;
  const RobotConfig& c = robot.config;
  const RobotScale sc = robotScale(robot);
  const ControllerParams p = ControllerParams{}.scaledTo(sc.mass, sc.length, sc.height);
  TrotLimits t;
  t.fastest = std::numeric_limits<double>::infinity();
  t.kneeVelocityLimit = std::numeric_limits<double>::infinity();
  const double mg = m.totalMass() * m.gravity.norm();
  double retractNeeded = p.retractTime;
  for (const LegDescription& L : c.legs) {
    // Swing: the hip sweeps back what the stance swept, v T_st / r, in f T_st.
    const double hipLimit = m.bodies[L.chain.body[1]].limits.velocity;
    const double v = hipLimit * p.legLengthTd * p.swingFraction / 1.5;
    if (v < t.fastest) t.fastest = v, t.fastestJoint = m.bodies[L.chain.body[1]].jointName;
    // Retraction: the flexion change that shortens the leg by swing.retract.
    const double kneeLimit = m.bodies[L.chain.body[2]].limits.velocity;
    const double dFlex = p.retract / std::max(1e-9, lengthPerFlexion(c, L));
    t.kneeRetractRate = std::max(t.kneeRetractRate, 1.5 * dFlex / p.retractTime);
    t.kneeVelocityLimit = std::min(t.kneeVelocityLimit, kneeLimit);
    retractNeeded = std::max(retractNeeded, 1.5 * dFlex / kneeLimit);
    // Stance: the peak vertical force of a leg in a trot, m g pi / 4.
    const Vec3 tau = holdingTorques(c, L, mg * M_PI / 4);
    for (int i = 0; i < 3; ++i) {
      const double ratio = std::abs(tau[i]) / m.bodies[L.chain.body[i]].limits.effort;
      if (ratio > t.stanceTorqueRatio)
        t.stanceTorqueRatio = ratio, t.stanceTorqueJoint = m.bodies[L.chain.body[i]].jointName;
    }
  }
  t.retractTimeNeeded = retractNeeded;
  return t;
}

std::string TrotLimits::report() const {
  auto n = [](double v) { return io::significant(v, 3); };
  std::string s;
  s += "the hips' velocity limits allow trotting up to about " + n(fastest) + " m/s (" + fastestJoint +
       " binds first)\n";
  s += "the swing knees retract at up to " + n(kneeRetractRate) + " rad/s against a limit of " + n(kneeVelocityLimit) +
       " rad/s";
  s +=
      kneeRetractRate > kneeVelocityLimit ? " (too fast: a retraction of " + n(retractTimeNeeded) + " s fits)\n" : "\n";
  s += "a trot's peak stance torque is about " + n(stanceTorqueRatio) + " of its effort limit at " + stanceTorqueJoint +
       (stanceTorqueRatio > 1 ? " (ABOVE it: expect the stance to sag)" : "") + "\n";
  return s;
}

}  // namespace gaittune::tune
