// URDF <collision> geometry (box, sphere, cylinder; meshes skipped) attached to a loaded Model as
// Body::collisions, through the model's frames (one per URDF link, merged fixed links included).
#pragma once

#include <string>

#include "gaittune/model/model.hpp"

namespace gaittune {

// Replaces every body's collisions with those of the URDF at path (the file the model was loaded from).
// Links the model has no frame for are skipped. Throws InputError when the file cannot be read or parsed.
void attachUrdfCollisions(Model& model, const std::string& path);

}  // namespace gaittune
