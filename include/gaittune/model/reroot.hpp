// Re-rooting a kinematic tree at another body (paper Sec. 4.3, Fig. 4): the same mechanism renumbered so that
// the chosen body is Body 1, the floating base, and the operational-space algorithms control it.
//
// Legend (old = the input model, new = the re-rooted one; k = the new root, old index):
//   path          the bodies from the old root to k; their joints are reversed
//   Y_b           newFromOld[b]: constant motion transform from body b's old frame to its new frame
//                 (identity off the path; the new root keeps the frame of its own link)
//   reversed body for URDF-tree joint P -> C (axis a, tree transform Xtree_C), the new parent is C and the
//                 new child P: P's new frame is C's old joint frame J_C, Y_P = Xtree_C, axis' = -a, so that
//                 J_C X_C = rot(a, -q) = rot(-a, q) = XJ'(q') with q' = q.
// Joint variables keep their values, signs, names and limits (q' = q, qd' = qd); a positive joint torque is the
// same physical torque. Bodies are again in depth-first preorder, siblings ordered by the first frame in their
// subtree (for a loaded model: URDF declaration order, the reversed old parent first); frames keep their indices.
#pragma once

#include <string>
#include <vector>

#include "gaittune/model/model.hpp"

namespace gaittune {

struct RerootedModel {
  Model model;
  std::vector<int> newToOld;  // new body index -> old body index
  std::vector<int> oldToNew;  // old body index -> new body index
  // Y per new body index: motion from the body's old frame to its new frame (new X old), constant.
  std::vector<Transform> newFromOld;
};

// Re-roots model at body newRootBody (0 <= newRootBody < N_B). Re-rooting the result at the old root gives back
// the original model (same numbering, frames and joints, up to rounding). Throws InputError for a bad index.
RerootedModel reroot(const Model& model, int newRootBody);
// The same by link name (Model::bodyIndex).
RerootedModel reroot(const Model& model, const std::string& newRootLink);

}  // namespace gaittune
