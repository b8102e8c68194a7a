#include "gaittune/model/robot_description.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "gaittune/common/error.hpp"

namespace gaittune {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Mat3 rotationAbout(const Vec3& axis, double q) { return Eigen::AngleAxisd(q, axis).toRotationMatrix(); }

// Signed angle that turns a onto b about the unit axis k, both projected on the plane normal to k.
double angleAbout(const Vec3& k, const Vec3& a, const Vec3& b) {
  const Vec3 ap = a - k * k.dot(a), bp = b - k * k.dot(b);
  return std::atan2(k.dot(ap.cross(bp)), ap.dot(bp));
}

Vec3 perpendicular(const Vec3& k, const Vec3& v) { return v - k * k.dot(v); }

std::string vecText(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

int kneeSideFromLimits(double lo, double hi, double straight) {
  if (!(lo > -1e299 && hi < 1e299 && lo < hi)) return 0;
  const double below = straight - lo, above = hi - straight;
  if (std::min(below, above) >= 0.5 * std::max(below, above)) return 0;
  return above > below ? 1 : -1;
}

std::vector<int> findFootFrames(const Model& model) {
  std::vector<int> out;
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
    const std::string n = lower(model.frames[f].name);
    if (n.size() < 4 || n.compare(n.size() - 4, 4, "foot") != 0) continue;
    const int body = model.frames[f].body;
    auto same = std::find_if(out.begin(), out.end(), [&](int g) { return model.frames[g].body == body; });
    if (same == out.end())
      out.push_back(f);
    else if (model.frames[f].X_body.r.norm() > model.frames[*same].X_body.r.norm())
      *same = f;
  }
  return out;
}

std::array<LegDescription, 4> describeLegs(const Model& model, const std::vector<int>& feet,
                                           const LegDetectOptions& o) {
  const std::string file = o.sourceFile.empty() ? model.sourceFile : o.sourceFile;
  if (feet.size() != 4) {
    std::string names;
    for (int f : feet) names += (names.empty() ? "" : ", ") + model.frames[f].name;
    throw InputError(file, "feet",
                     "a quadruped: four foot frames (found " + std::to_string(feet.size()) +
                         (names.empty() ? "" : ": " + names) + "; foot frames are found by a name ending in 'foot')");
  }
  std::array<LegDescription, 4> legs;
  std::array<bool, 4> taken{};
  const Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY();
  for (int f : feet) {
    LegDescription L;
    L.chain = legChain(model, f);
    const LegChain& C = L.chain;
    Vec3 q0 = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      L.joint[i] = model.bodies[C.body[i]].vIndex - 6;
      if (o.standPose && o.standPose->size() == model.numJoints()) q0[i] = (*o.standPose)[L.joint[i]];
    }
    const Vec3 a = C.abadOrigin;
    if (std::abs(a.x()) < 1e-6 || std::abs(a.y()) < 1e-6)
      throw InputError(
          file, model.bodies[C.body[0]].jointName,
          "an ab/ad joint off the torso's centre lines (corner from its x and y; found " + vecText(a) + ")");
    L.front = a.x() > 0;
    L.left = a.y() > 0;
    const int corner = (L.front ? 0 : 2) + (L.left ? 0 : 1);
    static const char* kCorners[] = {"lf", "rf", "lh", "rh"};
    L.corner = kCorners[corner];
    if (taken[corner])
      throw InputError(file, model.frames[f].name, std::string("one leg per corner (two legs at ") + L.corner + ")");
    taken[corner] = true;
    L.pair = (corner == 0 || corner == 3) ? 0 : 1;

    // Axes in torso coordinates at the stand pose (or zero): ab/ad along x, hip and knee along y.
    const Mat3 A0 = C.R0[0] * rotationAbout(C.axis[0], q0[0]);
    const Mat3 A1 = A0 * C.R0[1] * rotationAbout(C.axis[1], q0[1]);
    const Vec3 axA = A0 * C.axis[0], axH = A0 * C.R0[1] * C.axis[1], axK = A1 * C.R0[2] * C.axis[2];
    auto check = [&](const Vec3& ax, const Vec3& e, int i, const char* role) {
      if (std::abs(ax.dot(e)) < 0.9)
        throw InputError(file, model.bodies[C.body[i]].jointName,
                         std::string("the ") + role + " joint of leg " + L.corner + " (foot " + model.frames[f].name +
                             ") to turn about the torso's " + (i == 0 ? "x" : "y") +
                             " axis within 25 deg (its axis is " + vecText(ax) + " in torso coordinates)");
    };
    check(axA, ex, 0, "first (ab/ad)");
    check(axH, ey, 1, "second (hip swing)");
    check(axK, ey, 2, "third (knee)");
    L.sign[0] = axA.x() > 0 ? 1 : -1;
    L.sign[1] = axH.y() > 0 ? 1 : -1;

    // Knee: straight where the shank continues the thigh; thigh and shank lengths in the hip-knee plane.
    const Vec3 kHip = C.R0[2] * C.axis[2];  // knee axis in the hip body's frame
    const Vec3 thigh = C.origin[2], shank0 = C.R0[2] * C.footInKnee;
    L.kneeStraight = angleAbout(kHip, shank0, thigh);
    L.thighLength = perpendicular(kHip, thigh).norm();
    L.shankLength = perpendicular(kHip, shank0).norm();
    L.reach = L.thighLength + L.shankLength;
    if (!(L.thighLength > 1e-3 && L.shankLength > 1e-3))
      throw InputError(file, model.bodies[C.body[2]].jointName,
                       "a knee between a thigh and a shank of some length (thigh " + std::to_string(L.thighLength) +
                           " m, shank " + std::to_string(L.shankLength) + " m in the hip plane)");
    // Which way the knee bends: the stand pose, else the user, else the joint limits, else the default (knee
    // points backward: flexion turns the shank forward, a rotation about -y).
    const double towardBackward = axK.y() > 0 ? -1 : 1;  // the coordinate's sign of a backward-pointing flexion
    const int fromLimits = kneeSideFromLimits(C.lower[2], C.upper[2], L.kneeStraight);
    const int given = o.kneeBackward[corner];
    double s = 0;
    if (o.standPose && o.standPose->size() == model.numJoints() && std::abs(q0[2] - L.kneeStraight) > 1e-3) {
      s = q0[2] > L.kneeStraight ? 1 : -1;
      L.kneeSideFrom = KneeSideFrom::Pose;
    } else if (given != 0) {
      s = towardBackward * given;
      if (fromLimits != 0 && fromLimits != s)
        throw InputError(file, model.bodies[C.body[2]].jointName,
                         std::string("a knee side its limits allow: leg ") + L.corner + " was given " +
                             (given > 0 ? "back" : "forward") + ", but the limits [" + std::to_string(C.lower[2]) +
                             ", " + std::to_string(C.upper[2]) + "] leave room on the other side only");
      L.kneeSideFrom = KneeSideFrom::Given;
    } else if (fromLimits != 0) {
      s = fromLimits;
      L.kneeSideFrom = KneeSideFrom::Limits;
    } else {
      s = towardBackward * (o.defaultKneeBackward >= 0 ? 1 : -1);
      L.kneeSideFrom = KneeSideFrom::Guess;
    }
    L.sign[2] = s;

    // Root: the foot's offset along the hip axis is constant while hip and knee move.
    const Vec3 u = axH.normalized();
    const Vec3 p = legFootPosition(C, Vec3(0, q0[1], q0[2]));
    L.root = a + Vec3(0, u.dot(p) * u.y(), 0);
    legs[corner] = L;
  }
  return legs;
}

LegInverseResult legInverseFromRoot(const LegDescription& L, const Vec3& footFromRoot, const Vec3* guess,
                                    bool clampKnee) {
  const LegChain& C = L.chain;
  Vec3 g;
  if (guess) {
    g = *guess;
  } else {
    // Hip angle that points the thigh straight down, then half the flexion the other way from the knee's bend.
    const Vec3 u = C.R0[0] * C.R0[1] * C.axis[1];
    const Vec3 thigh0 = C.R0[0] * C.R0[1] * C.origin[2];
    const double hipDown = angleAbout(u, thigh0, -Vec3::UnitZ());
    const double f = 0.8;
    const Vec3 kTorso = C.R0[0] * C.R0[1] * C.R0[2] * C.axis[2];
    // flexion rotates the shank about kTorso * sign_k: about -y (knee backward) the thigh leans back (hip > 0).
    const double flexAboutY = (kTorso.y() > 0 ? 1 : -1) * L.sign[2];
    const double hipCanon = flexAboutY < 0 ? f / 2 : -f / 2;
    g = Vec3(0, hipDown + L.sign[1] * hipCanon, L.kneeFromFlexion(f));
  }
  return legInverse(C, (L.root - C.abadOrigin) + footFromRoot, g, clampKnee);
}

}  // namespace gaittune
