// The cycle scorer the verbs that evaluate a problem hand to the tune layer (tune, replay, the MPI workers).
#pragma once

#include "gaittune/control/trot_controller.hpp"
#include "gaittune/cycle/quick_scorer.hpp"
#include "gaittune/tune/evaluate.hpp"
#include "gaittune/tune/problem.hpp"

namespace gaittune::cli {

// Empty when the problem scores no cycle (objective.limit_cycle 0 and no constraints.max_multiplier).
inline tune::CycleScorer cycleScorerFor(const tune::Problem& p) {
  if (!tune::wantsCycle(p)) return {};
  return cycle::QuickCycleScorer(p.robot, TrotController::modeFromName(p.controller));
}

}  // namespace gaittune::cli
