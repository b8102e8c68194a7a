// State conversion for a re-rooted tree (paper Sec. 4.3): the same physical state in the new numbering.
//
// Legend: k = the new root (an old body), Y = rerooted.newFromOld[0] (its old frame -> new frame), X0[k], v[k]
// from forwardKinematics of the old model.
//   new base pose   world <- new base = (Y * X0[k])^-1, i.e. R = (Y X0[k]).rotation(), p = (Y X0[k]).translation()
//   new base twist  Y v[k]: [omega; v of the frame origin] in the new base's own coordinates
//   joints          q' and qd' copied by joint name (a reversed joint keeps its value and sign)
#pragma once

#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/model/reroot.hpp"
#include "gaittune/model/state.hpp"

namespace gaittune {

// state is a state of `original`; rerooted = reroot(original, k). Throws InputError if the sizes do not
// match or a joint of the re-rooted model is missing from the original.
RobotState rerootState(const Model& original, const RerootedModel& rerooted, const RobotState& state);
// The same with a caller's workspace of `original` (no workspace allocation).
RobotState rerootState(const Model& original, const RerootedModel& rerooted, DynamicsWorkspace& ws,
                       const RobotState& state);

}  // namespace gaittune
