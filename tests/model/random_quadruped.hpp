// Random quadruped URDFs for the robot-description tests: every joint frame rotated by a random rpy with its axis
// written in that frame so that, composed, ab/ad turns about the torso's +-x and hip and knee about +-y (so the axis
// may be the local z, or anything); random ab/ad-hip and knee offsets, feet off the shank's axis, fixed frames in
// between, knees bending forward or backward per leg. The generator keeps the ground truth (corner, signs) for the
// tests to compare with.
#pragma once

#include <array>
#include <random>
#include <string>

#include "model/urdf_spec.hpp"

namespace gaittune::testing {

struct RandomLegTruth {
  std::string corner;          // lf rf lh rh
  double sign[3] = {1, 1, 1};  // ab/ad about +x, hip about +y, knee flexion (as robot_description.hpp defines them)
  bool kneeBackward = true;
  std::string abad, hip, knee, foot;  // joint and link names
};

struct RandomQuadruped {
  TreeSpec spec;
  std::array<RandomLegTruth, 4> legs;  // lf rf lh rh
};

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// rpy (URDF: R = Rz(y) Ry(p) Rx(r)) of a rotation matrix.
inline Eigen::Vector3d rpyOf(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

inline RandomQuadruped randomQuadruped(unsigned seed, bool withOffsets = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1), small(-1, 1);
  RandomQuadruped out;
  TreeSpec& s = out.spec;
  s.name = "quad" + std::to_string(seed);
  auto link = [&](const std::string& name, double mass) {
    LinkSpec l;
    l.name = name;
    l.hasInertial = mass > 0;
    l.mass = mass;
    l.com = Eigen::Vector3d(0.01 * small(rng), 0.01 * small(rng), -0.02);
    l.I = Eigen::Vector3d(0.01, 0.012, 0.008).asDiagonal();
    l.I *= mass;
    s.links.push_back(l);
    return static_cast<int>(s.links.size()) - 1;
  };
  link("TRUNK", 20);
  static const char* kCorner[] = {"lf", "rf", "lh", "rh"};
  for (int c = 0; c < 4; ++c) {
    const bool front = c < 2, left = c % 2 == 0;
    const std::string up = std::string(kCorner[c]);
    RandomLegTruth& T = out.legs[c];
    T.corner = kCorner[c];
    // Frames accumulate: R_W_frame of the previous frame (torso = identity at zero pose).
    Eigen::Matrix3d Rprev = Eigen::Matrix3d::Identity();
    int parent = 0;
    auto joint = [&](const std::string& name, const std::string& type, int child, const Eigen::Vector3d& offsetTorso,
                     const Eigen::Vector3d& axisTorso, double lo, double hi) {
      const Eigen::Matrix3d Rnew = randomRotation(rng);  // the joint frame in torso orientation (zero pose)
      JointSpec j;
      j.name = name;
      j.type = type;
      j.parent = parent;
      j.child = child;
      j.xyz = Rprev.transpose() * offsetTorso;
      j.rpy = rpyOf(Rprev.transpose() * Rnew);
      const Eigen::Matrix3d Rj = Rprev * rpyMatrix(j.rpy);  // as written (rpy round trip)
      j.axis = Rj.transpose() * axisTorso;
      j.lower = lo;
      j.upper = hi;
      s.joints.push_back(j);
      Rprev = Rj;
      parent = child;
    };
    const double sx = front ? 1 : -1, sy = left ? 1 : -1;
    const double sa = u01(rng) < 0.5 ? 1 : -1, sh = u01(rng) < 0.5 ? 1 : -1, sk = u01(rng) < 0.5 ? 1 : -1;
    T.kneeBackward = u01(rng) < 0.5;
    // Knee flexion: backward knee = rotation about -y; q > 0 turns about sk * y.
    T.sign[0] = sa;
    T.sign[1] = sh;
    // flexion = rotation about -y (backward) or +y (forward); q turns about sk y: flexion sign = -sk or +sk.
    T.sign[2] = T.kneeBackward ? -sk : sk;
    const double w = withOffsets ? 0.04 + 0.04 * u01(rng) : 0;  // ab/ad-hip offset, outward
    const double thigh = 0.2 + 0.15 * u01(rng), shank = 0.2 + 0.15 * u01(rng);
    const int hipLink = link(up + "_HIP", 0.8);
    joint(up + "_HAA", "revolute", hipLink, Eigen::Vector3d(sx * (0.3 + 0.1 * u01(rng)), sy * 0.12, 0.02 * small(rng)),
          Eigen::Vector3d(sa, 0, 0), -0.6, 0.6);
    // A fixed frame between ab/ad and hip (as many real URDFs have).
    const int fixedLink = link(up + "_HAA_fixed", 0);
    joint(up + "_HAA_fix", "fixed", fixedLink, Eigen::Vector3d(0.01 * small(rng), sy * 0.5 * w, 0),
          Eigen::Vector3d(1, 0, 0), 0, 0);
    const int thighLink = link(up + "_THIGH", 2);
    joint(up + "_HFE", "revolute", thighLink, Eigen::Vector3d(withOffsets ? 0.02 * small(rng) : 0, sy * 0.5 * w, 0),
          Eigen::Vector3d(0, sh, 0), -2.5, 2.5);
    const int shankLink = link(up + "_SHANK", 0.5);
    // Knee limits on the flexion side (flexion = sign q).
    const double k1 = 0.1, k2 = 2.6;
    const double lo = T.sign[2] > 0 ? k1 : -k2, hi = T.sign[2] > 0 ? k2 : -k1;
    joint(up + "_KFE", "revolute", shankLink,
          Eigen::Vector3d(withOffsets ? 0.02 * small(rng) : 0, withOffsets ? sy * 0.02 * u01(rng) : 0, -thigh),
          Eigen::Vector3d(0, sk, 0), lo, hi);
    const int footLink = link(up + "_FOOT", 0.05);
    joint(up + "_FOOT_fix", "fixed", footLink,
          Eigen::Vector3d(withOffsets ? 0.02 * small(rng) : 0, withOffsets ? 0.01 * small(rng) : 0, -shank),
          Eigen::Vector3d(1, 0, 0), 0, 0);
    T.abad = up + "_HAA";
    T.hip = up + "_HFE";
    T.knee = up + "_KFE";
    T.foot = up + "_FOOT";
    (void)thighLink;
  }
  return out;
}

}  // namespace gaittune::testing
