// Each foot's contact sphere from the URDF's collision geometry, wherever the URDF puts it: a sphere offset inside
// the foot link's frame (the frame at the sole, the centre above it), a sphere at the end of the last link when
// there is no foot link, a capsule's or cylinder's end, the end of a mesh's bounding box; never a box guessed
// for a missing mesh. The sphere's centre becomes a frame of the model (the contact frame), so that every user
// of a foot (leg kinematics, the dynamics' contact sets, the simulation's colliders and contact readings, the
// controllers' sole height) sees the same point: the centre, with the sole a radius below it along the ground's
// normal.
//
// Legend (coordinates of the foot's body: the knee body, whose origin is on the knee axis):
//   c        the sphere's centre
//   d        c / |c|, the shank's direction from the knee joint to the centre
#pragma once

#include <string>
#include <vector>

#include "gaittune/model/model.hpp"

namespace gaittune {

struct FootSphere {
  int frame = -1;              // the link frame the sphere is given in: the foot link, or the leg's last link
  Vec3 centre = Vec3::Zero();  // the sphere's centre in that frame's coordinates (m)
  double radius = 0;           // m; 0: no geometry gives one
  std::string from;            // what gave it, for people: "sphere", "capsule end", ...; empty when nothing did
};

// The frames that end the legs: those findFootFrames (robot_description.hpp) finds by name, else the link frame of
// each moving body three joints below the torso with no moving child (a leg without a foot link).
std::vector<int> findLegEnds(const Model& model);

// The contact sphere at a leg end, from the collisions of its body (fixed children merged): the sphere nearest a
// foot frame (within max(3 r, 5 cm)) or, on a last link, the sphere farthest from the knee; else a capsule's end
// (its cap), a cylinder's end (the sphere of its radius inside the end), a mesh box's end (the sphere of its
// smaller cross-section half-width inside the end face): on a last link the end farthest from the knee, at a foot
// frame the end nearest it if that sphere reaches within 5 mm of the frame.
FootSphere footSphere(const Model& model, int frame);

// A frame at `centre` (coordinates of `frame`) fixed to frame's body, named after it with "_contact"; `frame`
// itself when the centre is its origin. A frame of that name already at that place is reused, so loading a robot
// twice into one model adds nothing.
int addContactFrame(Model& model, int frame, const Vec3& centre);

// Cuts back every collider of each foot's body that could reach below the foot's sole (the sphere of `radius` at
// the contact frame) while the shank tilts up to 60 degrees from the vertical: each ends at a plane normal to the
// shank behind the sphere's centre, as far behind as its points stand off the shank's axis call for (boxes,
// cylinders and capsules shortened along their axis nearest the shank's; spheres and shapes across the shank
// dropped). So an inertia box for a missing shank mesh, or a cylinder whose rim would touch first on a tilted
// shank, never reaches below the foot. The sphere centred on the contact frame is kept. Returns one line per shape
// changed (body, what was done).
std::vector<std::string> trimCollidersAtFeet(Model& model, const std::vector<int>& contactFrames, double radius);

}  // namespace gaittune
