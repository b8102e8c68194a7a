// Random kinematic trees and states for property tests, built without the URDF loader so the dynamics are
// checked on shapes no hand-written model has (rotated joint frames, off-diagonal inertias, prismatic joints).
#pragma once

#include <random>

#include "gaittune/model/model.hpp"
#include "gaittune/model/state.hpp"

namespace gaittune::testing {

inline Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Quat q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

inline Inertia randomInertia(std::mt19937& rng, double mass) {
  std::uniform_real_distribution<double> u(0.2, 1.0), c(-0.1, 0.1);
  const Mat3 R = randomRotation(rng);
  const Vec3 d(u(rng), u(rng), u(rng));
  // principal moments satisfying the triangle inequality
  Vec3 moments(d.y() + d.z(), d.x() + d.z(), d.x() + d.y());
  moments *= 0.01 * mass;
  const Mat3 Icm = R * moments.asDiagonal() * R.transpose();
  return Inertia::fromMassComInertia(mass, Vec3(c(rng), c(rng), c(rng)), Icm);
}

// parents: parent of bodies 1..N-1 (body 0 is the floating base); must be in preorder.
inline Model randomTree(const std::vector<int>& parents, unsigned seed, bool withPrismatic = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-0.3, 0.3), mass(0.5, 3.0);
  Model m;
  m.name = "random";
  m.sourceFile = "<random tree>";
  Body base;
  base.name = "base";
  base.inertia = randomInertia(rng, 10.0);
  m.bodies.push_back(base);
  m.frames.push_back({"base", 0, Transform{}});
  for (size_t i = 0; i < parents.size(); ++i) {
    Body b;
    b.name = "body" + std::to_string(i + 1);
    b.jointName = "joint" + std::to_string(i + 1);
    b.parent = parents[i];
    b.jointType = (withPrismatic && i % 5 == 3) ? JointType::Prismatic : JointType::Revolute;
    std::normal_distribution<double> n(0, 1);
    b.axis = Vec3(n(rng), n(rng), n(rng)).normalized();
    b.Xtree = Transform::fromPose(randomRotation(rng), Vec3(pos(rng), pos(rng), pos(rng)));
    b.inertia = randomInertia(rng, mass(rng));
    m.bodies.push_back(b);
    m.frames.push_back({b.name, static_cast<int>(i + 1), Transform{}});
  }
  m.finalize();
  // A tip frame on every leaf, offset from the body origin.
  for (int i = 1; i < m.numBodies(); ++i)
    if (m.bodies[i].subtreeSize == 1)
      m.frames.push_back({"tip" + std::to_string(i), i, Transform::fromPose(Mat3::Identity(), Vec3(0.05, -0.1, 0.2))});
  return m;
}

// A floating base with `legs` legs of `links` links each, shaped like real legs (ab/ad about x, then
// pitch joints about y, links hanging down) with small random tilts, so stances are well conditioned.
inline Model legged(int legs, int links, unsigned seed) {
  std::vector<int> parents;
  int next = 1;
  for (int l = 0; l < legs; ++l)
    for (int k = 0; k < links; ++k) {
      parents.push_back(k == 0 ? 0 : next - 1);
      ++next;
    }
  Model m = randomTree(parents, seed, false);
  std::mt19937 rng(seed + 1000);
  std::uniform_real_distribution<double> tilt(-0.1, 0.1);
  const double pi = 3.141592653589793;
  for (int i = 1; i < m.numBodies(); ++i) {
    Body& b = m.bodies[i];
    const int k = (i - 1) % links, l = (i - 1) / links;
    b.axis = (k == 0 ? Vec3::UnitX() : Vec3::UnitY()) + Vec3(tilt(rng), tilt(rng), tilt(rng));
    b.axis.normalize();
    const double ang = 2 * pi * l / legs;
    const Vec3 hip(0.5 * std::cos(ang), 0.3 * std::sin(ang), 0);
    const Mat3 R = Eigen::AngleAxisd(tilt(rng), Vec3::UnitZ()).toRotationMatrix();
    b.Xtree = Transform::fromPose(R, k == 0 ? hip : Vec3(tilt(rng), tilt(rng), k == 1 ? -0.05 : -0.3));
  }
  m.finalize();
  for (auto& f : m.frames)
    if (f.name.rfind("tip", 0) == 0) f.X_body = Transform::fromPose(Mat3::Identity(), Vec3(0.02, 0, -0.3));
  return m;
}

inline RobotState randomState(const Model& model, std::mt19937& rng, double velScale = 1.0) {
  std::uniform_real_distribution<double> u(-1, 1);
  RobotState s = RobotState::neutral(model);
  s.q.head<3>() = Vec3(u(rng), u(rng), u(rng));
  s.setBaseOrientation(Quat(randomRotation(rng)));
  for (int i = 7; i < model.nq; ++i) s.q[i] = u(rng);
  for (int i = 0; i < model.nv; ++i) s.nu[i] = velScale * u(rng);
  return s;
}

inline double relErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).norm() / std::max(ref.norm(), 1e-300);
}

}  // namespace gaittune::testing
