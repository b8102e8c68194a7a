// URDF <collision> geometry attached to a loaded Model as Body::collisions, through the model's frames (one per
// URDF link, merged fixed links included): boxes, spheres and cylinders as written; a <mesh> becomes a box so a
// Bullet world can use it without the mesh's triangles.
//
// A mesh (package://PKG/path, file://, absolute or relative to the URDF; see mesh_bounds.hpp) becomes
//   1. its axis-aligned bounding box in the mesh's own frame, times the mesh's scale, centred where the box's
//      centre lies in the <collision> frame, when the file can be read; else
//   2. the box of the link's own mass and inertia: the uniform solid box with the same mass and principal
//      moments (edges a_k = sqrt(6 (I_1 + I_2 + I_3 - 2 I_k) / m), so I_1 = m (a_2^2 + a_3^2) / 12 etc.), at the
//      link's centre of mass, its edges along the principal axes; else (no mass, or moments that no box has)
//   3. nothing.
// Each mesh costs one warning line (link, file, which of the three), never an exception: published URDFs often
// name meshes that are not shipped with them.
#pragma once

#include <iostream>
#include <string>
#include <vector>

#include "gaittune/model/model.hpp"

namespace gaittune {

// Replaces every body's collisions with those of the URDF at path (the file the model was loaded from). Links
// the model has no frame for are skipped. Returns the warning lines (one per mesh) and writes each, newline
// terminated, to *warnings (standard error unless told otherwise; null: nowhere); to standard error only the
// first time this process meets the line (common/warn_once.hpp), so a run that loads its robot many times says it
// once. Throws InputError when the URDF
// cannot be read or parsed.
std::vector<std::string> attachUrdfCollisions(Model& model, const std::string& path,
                                              std::ostream* warnings = &std::cerr);

// The uniform solid box with the mass and principal moments of a link's <inertial>: its edges in X_link
// (E = box_R_link, r = box centre in link coordinates). False when m <= 0 or no box has these moments (a
// principal moment at least the sum of the other two).
bool inertiaBox(double mass, const Mat3& I_com_link, const Vec3& com_link, Vec3& edges, Transform& X_link);

}  // namespace gaittune
