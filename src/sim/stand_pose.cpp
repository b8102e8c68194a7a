#include "gaittune/sim/stand_pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/jacobians.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/rnea.hpp"
#include "gaittune/model/state.hpp"

namespace gaittune::sim {

namespace {

bool limited(double v) { return std::abs(v) < 1e299; }

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The least of margin_j / kStandMargin and kStandTorqueFraction / (|tau_j| / effort_j): >= 1 meets both.
double slack(const StandEvaluation& e) {
  return std::min(e.minMargin / kStandMargin, kStandTorqueFraction / std::max(e.maxTorqueFraction, 1e-12));
}

}  // namespace

Eigen::VectorXd standingTorques(const Model& model, const std::vector<int>& feet, const Eigen::VectorXd& pose) {
  const int nj = model.numJoints();
  DynamicsWorkspace ws(model);
  RobotState x = RobotState::neutral(model);
  x.q.tail(nj) = pose;
  Eigen::VectorXd G(model.nv);
  nonlinearEffects(model, ws, x.q, x.nu, G);
  Eigen::VectorXd tau = G.tail(nj);
  if (feet.empty()) return tau;
  forwardKinematics(model, ws, x.q);
  const Vec3 F(0, 0, model.totalMass() * model.gravity.norm() / feet.size());
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, model.nv);
  for (int f : feet) {
    pointJacobianWorld(model, ws, f, J);
    tau -= J.rightCols(nj).transpose() * F;
  }
  return tau;
}

StandEvaluation evaluateStand(const Model& model, const std::vector<LegDescription>& legs,
                              const Eigen::VectorXd& pose) {
  StandEvaluation e;
  const int nj = model.numJoints();
  e.pose = pose;
  std::vector<int> feet;
  for (const auto& L : legs) feet.push_back(L.chain.foot);
  e.torque = standingTorques(model, feet, pose);
  e.margin = Eigen::VectorXd::Constant(nj, 1e300);
  for (int j = 0; j < nj; ++j) {
    const JointLimits& L = model.bodies[j + 1].limits;
    if (limited(L.lower)) e.margin[j] = std::min(e.margin[j], pose[j] - L.lower);
    if (limited(L.upper)) e.margin[j] = std::min(e.margin[j], L.upper - pose[j]);
    if (e.margin[j] < e.minMargin) e.minMargin = e.margin[j], e.minMarginJoint = j;
    const double t = L.effort > 0 && limited(L.effort) ? std::abs(e.torque[j]) / L.effort : 0;
    if (t > e.maxTorqueFraction) e.maxTorqueFraction = t, e.maxTorqueJoint = j;
  }
  for (size_t k = 0; k < legs.size() && k < 4; ++k) e.flexion[k] = legs[k].flexion(pose[legs[k].joint[2]]);
  return e;
}

bool standPoseAt(const Model& model, const std::vector<LegDescription>& legs, double h, double radius,
                 Eigen::VectorXd& pose, const Eigen::VectorXd* guess, double* error) {
  pose = guess ? *guess : Eigen::VectorXd::Zero(model.numJoints());
  double worst = 0;
  for (const auto& L : legs) {
    const Vec3 target(0, 0, -h + radius - L.root.z());
    Vec3 g;
    for (int i = 0; i < 3; ++i) g[i] = pose[L.joint[i]];
    const LegInverseResult r = legInverseFromRoot(L, target, guess ? &g : nullptr, false);
    worst = std::max(worst, r.converged ? 0.0 : r.error);
    for (int i = 0; i < 3; ++i) pose[L.joint[i]] = r.q[i];
  }
  if (error) *error = worst;
  return worst == 0;
}

double targetFlexion(const LegDescription& L) {
  double lo = 0.1, hi = 2.7;
  const double a = L.chain.lower[2], b = L.chain.upper[2];
  if (limited(a) && limited(b)) {
    const double fa = L.flexion(a), fb = L.flexion(b);
    lo = std::max(lo, std::min(fa, fb));
    hi = std::min(hi, std::max(fa, fb));
  }
  return std::clamp(0.5 * (lo + hi), 1.2, 1.5);
}

StandChoice chooseStandHeight(const Model& model, const std::vector<LegDescription>& legs, double radius,
                              const std::string& sourceFile) {
  double top = 1e300, bottom = -1e300;
  for (const auto& L : legs) {
    top = std::min(top, -L.root.z() + 0.99 * L.reach + radius);
    bottom = std::max(bottom, -L.root.z() + 0.25 * L.reach + radius);
  }
  StandChoice best;
  double bestCost = 1e300, bestSlack = -1e300;
  bool haveGuess = false, any = false;
  Eigen::VectorXd pose, prev;
  // From nearly straight legs down: each height starts from the one above, so the knees stay on their branch.
  for (long mm = std::lround(std::floor(top * 1000)); mm >= std::lround(std::ceil(bottom * 1000)); --mm) {
    const double h = mm / 1000.0;
    if (!standPoseAt(model, legs, h, radius, pose, haveGuess ? &prev : nullptr)) continue;
    prev = pose;
    haveGuess = true;
    const StandEvaluation e = evaluateStand(model, legs, pose);
    double cost = 0;
    for (size_t k = 0; k < legs.size(); ++k) cost += std::pow(e.flexion[k] - targetFlexion(legs[k]), 2);
    bool bent = true;
    for (size_t k = 0; k < legs.size(); ++k) bent &= e.flexion[k] > 0.1;
    if (!bent) continue;
    any = true;
    const double s = slack(e);
    if (e.meetsLimits() && cost < bestCost) {
      bestCost = cost;
      best.height = h, best.eval = e, best.found = true;
    } else if (!best.found && s > bestSlack) {
      bestSlack = s;
      best.height = h, best.eval = e;
    }
  }
  if (!any)
    throw InputError(sourceFile, "stand_height",
                     "a stand height the legs reach with bent knees (none between " + fmt(bottom) + " and " + fmt(top) +
                         " m; give --height)");
  return best;
}

std::vector<std::string> placeholderLimits(const Model& model, const std::vector<LegDescription>& legs) {
  double reach = 1e300;
  for (const auto& L : legs) reach = std::min(reach, L.reach);
  const double m = model.totalMass(), g = model.gravity.norm();
  const double effortMax = 5 * m * g * reach, rateMax = 20 * std::sqrt(g / reach);
  std::string effort, rate, range;
  double effortSeen = 0, rateSeen = 0;
  for (const auto& L : legs)
    for (int i = 0; i < 3; ++i) {
      const Body& b = model.bodies[L.chain.body[i]];
      const JointLimits& lim = b.limits;
      auto add = [&](std::string& list) { list += (list.empty() ? "" : ", ") + b.jointName; };
      if (limited(lim.effort) && lim.effort > effortMax) add(effort), effortSeen = std::max(effortSeen, lim.effort);
      if (limited(lim.velocity) && lim.velocity > rateMax) add(rate), rateSeen = std::max(rateSeen, lim.velocity);
      if (limited(lim.lower) && limited(lim.upper) && lim.upper - lim.lower > 2 * M_PI) add(range);
    }
  std::vector<std::string> out;
  const std::string robot = " (" + fmt(m) + " kg, " + fmt(reach) + " m legs)";
  if (!effort.empty())
    out.push_back("effort limits up to " + fmt(effortSeen) + " N*m are " + fmt(effortSeen / (m * g * reach)) +
                  " times m g l" + robot + ", where real joints have 0.25-1: placeholders, not the motors (" + effort +
                  ")");
  if (!rate.empty())
    out.push_back("velocity limits up to " + fmt(rateSeen) + " rad/s are " + fmt(rateSeen / std::sqrt(g / reach)) +
                  " times sqrt(g / l)" + robot + ", where real joints have 2-6: placeholders (" + rate + ")");
  if (!range.empty())
    out.push_back("position ranges wider than a turn say nothing about where the joints stop (" + range + ")");
  return out;
}

}  // namespace gaittune::sim
