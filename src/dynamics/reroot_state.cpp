// State conversion for a re-rooted tree; see include/gaittune/dynamics/reroot_state.hpp.
#include "gaittune/dynamics/reroot_state.hpp"

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/kinematics.hpp"

namespace gaittune {

RobotState rerootState(const Model& original, const RerootedModel& rerooted, const RobotState& state) {
  DynamicsWorkspace ws(original);
  return rerootState(original, rerooted, ws, state);
}

RobotState rerootState(const Model& original, const RerootedModel& rerooted, DynamicsWorkspace& ws,
                       const RobotState& state) {
  const Model& target = rerooted.model;
  if (state.q.size() != original.nq || state.nu.size() != original.nv)
    throw InputError(original.sourceFile, "state",
                     "q of size " + std::to_string(original.nq) + " and nu of size " + std::to_string(original.nv) +
                         " (got " + std::to_string(state.q.size()) + ", " + std::to_string(state.nu.size()) + ")");
  if (static_cast<int>(rerooted.newToOld.size()) != original.numBodies() || target.numBodies() != original.numBodies())
    throw InputError(original.sourceFile, "re-rooted model", "a re-rooting of this model");
  forwardKinematics(original, ws, state.q, state.nu);

  RobotState out = RobotState::neutral(target);
  const int k = rerooted.newToOld[0];
  // The new base frame's world transform: newX_0 = Y * kX_0.
  const Transform X0new = rerooted.newFromOld[0] * ws.X0[k];
  out.q.head<3>() = X0new.translation();
  out.setBaseOrientation(Quat(X0new.rotation()).normalized());
  // Spatial velocity in the new base coordinates; its linear part is the velocity of the new frame's origin.
  out.nu.head<6>() = rerooted.newFromOld[0].apply(ws.v[k]);

  for (int i = 1; i < target.numBodies(); ++i) {
    const Body& b = target.bodies[i];
    const Body& src = original.bodies[original.jointBody(b.jointName)];
    out.q[b.qIndex] = state.q[src.qIndex];
    out.nu[b.vIndex] = state.nu[src.vIndex];
  }
  return out;
}

}  // namespace gaittune
