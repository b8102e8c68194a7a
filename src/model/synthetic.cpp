#include "gaittune/model/synthetic.hpp"

#include <cmath>
#include <string>

namespace gaittune {

Model syntheticLeggedModel(int legs, int linksPerLeg) {
  Model m;
  m.name = "legged_" + std::to_string(legs) + "x" + std::to_string(linksPerLeg);
  m.sourceFile = "<synthetic " + m.name + ">";
  Body base;
  base.name = "torso";
  base.inertia = Inertia::fromMassComInertia(56, Vec3::Zero(), Vec3(0.68, 6.83, 7.29).asDiagonal());
  m.bodies.push_back(base);
  m.frames.push_back({"torso", 0, Transform{}});
  const double linkLength = 0.64 / std::max(1, linksPerLeg - 1);
  for (int l = 0; l < legs; ++l) {
    // hips spread along the torso in pairs, left and right
    const double x = legs > 1 ? 0.5 - 1.0 * (l / 2) / std::max(1, (legs - 1) / 2) : 0.0;
    const double y = (l % 2 == 0) ? 0.225 : -0.225;
    int parent = 0;
    for (int k = 0; k < linksPerLeg; ++k) {
      Body b;
      b.name = "leg" + std::to_string(l) + "_link" + std::to_string(k);
      b.jointName = "leg" + std::to_string(l) + "_joint" + std::to_string(k);
      b.parent = parent;
      b.jointType = JointType::Revolute;
      b.axis = k == 0 ? Vec3::UnitX() : Vec3::UnitY();
      const Vec3 offset = k == 0 ? Vec3(x, y, 0) : Vec3(0, 0, k == 1 ? 0.0 : -linkLength);
      b.Xtree = Transform::fromPose(Mat3::Identity(), offset);
      const double mass = k == 0 ? 1.0 : 4.0 / linksPerLeg;
      const double len = k == 0 ? 0.05 : linkLength;
      b.inertia = Inertia::fromMassComInertia(
          mass, Vec3(0, 0, -0.5 * len),
          Vec3(mass * len * len / 12 + 1e-4, mass * len * len / 12 + 1e-4, 1e-4).asDiagonal());
      m.bodies.push_back(b);
      parent = static_cast<int>(m.bodies.size()) - 1;
      m.frames.push_back({b.name, parent, Transform{}});
    }
    m.frames.push_back(
        {"leg" + std::to_string(l) + "_foot", parent, Transform::fromPose(Mat3::Identity(), Vec3(0, 0, -linkLength))});
  }
  m.finalize();
  return m;
}

}  // namespace gaittune
