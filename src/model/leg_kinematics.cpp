#include "gaittune/model/leg_kinematics.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "gaittune/common/error.hpp"

namespace gaittune {

namespace {

Mat3 rotationAbout(const Vec3& axis, double q) { return Eigen::AngleAxisd(q, axis).toRotationMatrix(); }

// In-line leg: the built-in robot's analytic formulas, in canonical angles (ab/ad about +x, hip about +y, knee about
// -y), the written order kept so that the built-in robot's trajectories do not change by a bit.
Vec3 inLineFoot(const LegChain& L, const Vec3& q) {
  const double qa = L.inLineSign[0] * q[0], h = L.inLineSign[1] * q[1], th = L.inLineSign[2] * q[2];
  const Vec3 dPlane(-L.thigh * std::sin(h) - L.shank * std::sin(h - th), 0,
                    -L.thigh * std::cos(h) - L.shank * std::cos(h - th));
  Mat3 Rx;
  const double c = std::cos(qa), s = std::sin(qa);
  Rx << 1, 0, 0, 0, c, -s, 0, s, c;
  return Rx * dPlane;
}

}  // namespace

LegChain legChain(const Model& model, int footFrame) {
  LegChain L;
  if (footFrame < 0 || footFrame >= static_cast<int>(model.frames.size()))
    throw InputError(model.sourceFile, "feet", "a frame of the model");
  const std::string& footName = model.frames[footFrame].name;
  L.foot = footFrame;
  int b = model.frames[footFrame].body;
  for (int i = 2; i >= 0; --i) {
    if (b < 1 || model.bodies[b].jointType != JointType::Revolute)
      throw InputError(model.sourceFile, footName,
                       "a foot behind three revolute joints (ab/ad, hip, knee) below the torso; found " +
                           std::to_string(2 - i) + " before " + (b < 1 ? "the torso" : "a non-revolute joint"));
    L.body[i] = b;
    b = model.bodies[b].parent;
  }
  if (b != 0)
    throw InputError(model.sourceFile, footName,
                     "a leg of exactly three moving joints from the torso to the foot (the chain has more)");
  for (int i = 0; i < 3; ++i) {
    const Body& body = model.bodies[L.body[i]];
    L.origin[i] = body.Xtree.r;
    L.R0[i] = body.Xtree.rotation();
    L.axis[i] = body.axis;
    L.lower[i] = body.limits.lower;
    L.upper[i] = body.limits.upper;
  }
  L.footInKnee = model.frames[footFrame].X_body.r;
  L.abadOrigin = L.origin[0];

  // The in-line form: torso-frame geometry at q = 0 (frames may be rotated; only the composed picture counts).
  const Mat3 Ra = L.R0[0], Rh = Ra * L.R0[1], Rk = Rh * L.R0[2];
  const Vec3 axA = Ra * L.axis[0], axH = Rh * L.axis[1], axK = Rk * L.axis[2];
  const Vec3 hipOff = Ra * L.origin[1], thighV = Rh * L.origin[2], shankV = Rk * L.footInKnee;
  const double eps = 1e-12;
  auto along = [&](const Vec3& v, int k) {
    Vec3 rest = v;
    rest[k] = 0;
    return rest.norm() <= eps * std::max(1.0, v.norm());
  };
  L.inLine = hipOff.norm() <= eps && along(axA, 0) && along(axH, 1) && along(axK, 1) && along(thighV, 2) &&
             along(shankV, 2) && thighV.z() < 0 && shankV.z() < 0;
  if (L.inLine) {
    L.inLineSign[0] = axA.x() > 0 ? 1 : -1;
    L.inLineSign[1] = axH.y() > 0 ? 1 : -1;
    L.inLineSign[2] = axK.y() < 0 ? 1 : -1;
    L.thigh = thighV.norm();
    L.shank = shankV.norm();
  }
  return L;
}

Vec3 legFootPosition(const LegChain& L, const Vec3& q) {
  if (L.inLine) return inLineFoot(L, q);
  const Mat3 R0 = L.R0[0] * rotationAbout(L.axis[0], q[0]);
  const Mat3 R1 = L.R0[1] * rotationAbout(L.axis[1], q[1]);
  const Mat3 R2 = L.R0[2] * rotationAbout(L.axis[2], q[2]);
  return R0 * (L.origin[1] + R1 * (L.origin[2] + R2 * L.footInKnee));
}

void legFootJacobian(const LegChain& L, const Vec3& q, Vec3& p, Mat3& J) {
  const Mat3 A0 = L.R0[0] * rotationAbout(L.axis[0], q[0]);
  const Mat3 A1 = A0 * L.R0[1] * rotationAbout(L.axis[1], q[1]);
  const Mat3 A2 = A1 * L.R0[2] * rotationAbout(L.axis[2], q[2]);
  const Vec3 o1 = A0 * L.origin[1];
  const Vec3 o2 = o1 + A1 * L.origin[2];
  p = L.inLine ? inLineFoot(L, q) : Vec3(o2 + A2 * L.footInKnee);
  J.col(0) = (A0 * L.axis[0]).cross(p);
  J.col(1) = (A1 * L.axis[1]).cross(p - o1);
  J.col(2) = (A2 * L.axis[2]).cross(p - o2);
}

LegInverseResult legInverse(const LegChain& L, const Vec3& d, const Vec3& guess, bool clampKnee, int maxIterations,
                            double tolerance, double knownLength) {
  LegInverseResult res;
  if (L.inLine) {
    // Canonical angles by the law of cosines (see inLineFoot), then back to the joints' own signs.
    const double r = knownLength > 0 ? knownLength : d.norm();
    const double L1 = L.thigh, L2 = L.shank;
    const double qa = std::atan2(d.y(), -d.z());
    const double zp = -std::hypot(d.y(), d.z());
    const double c = (r * r - L1 * L1 - L2 * L2) / (2 * L1 * L2);
    double qk = std::acos(std::clamp(c, -1.0, 1.0));
    // The knee's branch is the guess's: knee pointing backward (canonical flexion >= 0) or forward.
    if (L.inLineSign[2] * guess[2] < 0) qk = -qk;
    if (clampKnee) {
      const double s = L.inLineSign[2];
      const double lo = std::min(s * L.lower[2], s * L.upper[2]), hi = std::max(s * L.lower[2], s * L.upper[2]);
      qk = std::clamp(qk, lo, hi);
    }
    const double alpha = std::atan2(L2 * std::sin(qk), L1 + L2 * std::cos(qk));
    const double qh = alpha - std::atan2(d.x(), -zp);
    res.q = Vec3(L.inLineSign[0] * qa, L.inLineSign[1] * qh, L.inLineSign[2] * qk);
    res.error = std::max({0.0, r - (L1 + L2), std::abs(L1 - L2) - r});
    res.converged = res.error == 0;
    return res;
  }
  Vec3 q = guess, p;
  Mat3 J;
  for (int it = 0; it < maxIterations; ++it) {
    legFootJacobian(L, q, p, J);
    const Vec3 e = d - p;
    res.error = e.norm();
    res.iterations = it;
    if (res.error <= tolerance) {
      res.converged = true;
      break;
    }
    // Damped least squares: exact Newton away from singularities, a bounded step near the straight knee.
    const Mat3 JtJ = J.transpose() * J;
    const double mu = 1e-9 * (JtJ.trace() + 1e-12);
    Vec3 dq = (JtJ + mu * Mat3::Identity()).inverse() * (J.transpose() * e);
    const double big = dq.cwiseAbs().maxCoeff();
    if (big > 0.5) dq *= 0.5 / big;
    q += dq;
    if (it + 1 == maxIterations) {
      p = legFootPosition(L, q);
      res.error = (d - p).norm();
      res.iterations = maxIterations;
      res.converged = res.error <= tolerance;
    }
  }
  if (clampKnee) q[2] = std::clamp(q[2], L.lower[2], L.upper[2]);
  res.q = q;
  return res;
}

}  // namespace gaittune
