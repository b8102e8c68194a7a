// URDF -> Model: the kinematic tree of paper Sec. 2.1 (Fig. 1 numbering) read from a URDF file with urdfdom.
//
// What the loader produces (see model.hpp for the fields):
//   bodies      depth-first preorder from the URDF root link (the floating base, body 0); children in the
//               order their joints are declared in the file
//   joints      revolute, continuous (revolute without position limits) and prismatic; the joint frame is the
//               child link's frame: Xtree = Transform::fromPose(R_parent_child, xyz) of <joint><origin>
//   axis        <axis xyz> normalised, in the joint (= child link) frame
//   inertia     <inertial> (origin xyz/rpy, full tensor) as an Inertia about the body frame origin
//   fixed       a link behind a fixed joint is merged into its parent: its inertia is added with the composed
//               transform, it stays as a named Frame, and its moving descendants hang off the parent body
//               with the composed joint origin as their Xtree
//   frames      one per URDF link, moving or merged; a moving body's own link frame has X_body = identity
//   limits      <limit lower upper effort velocity>, as written (continuous joints: no position limits)
//   placeholders the merging accepts, as published URDFs have them: a dummy root without <inertial> whose mass
//               is in a fixed child, massless fixed frames, and fixed (or root) links with a tensor that is not
//               positive semi-definite (e.g. mass 1e-6, every entry +-1e-6): its negative principal moments
//               are set to 0, with one warning line on standard error; the merged body is checked as below
// Errors are InputErrors naming the file and the element: missing file, XML or URDF syntax (urdfdom's own
// message, its console output captured), planar/floating joints inside the tree, a moving body with no
// positive mass or a non-positive-definite inertia, a link with negative mass, a zero joint axis.
#pragma once

#include <string>

#include "gaittune/model/model.hpp"

namespace gaittune {

// Reads and converts a URDF file; the model's sourceFile is the path.
Model loadUrdf(const std::string& path);
// The same from a string; sourceName stands for the file in error messages and in Model::sourceFile.
Model loadUrdfString(const std::string& xml, const std::string& sourceName);

}  // namespace gaittune
