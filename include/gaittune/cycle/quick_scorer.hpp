// The cycle score a tuning problem asks for (objective limit_cycle, constraint max_multiplier; docs/cycle.md "As
// a tuning objective"): the quick analysis of the trot at a held command (forward speed, and the lateral speed and
// yaw rate of a steady sideways trot or turn: the stride map in the heading frame) on the nominal robot, 8 s of
// settling trot, then 30 strides of the stride map from the settled top-of-flight point (cycle_score.hpp): the local
// max |lambda| at the last stride when the strides converge, else a value > 1 that grows with their stride-to-stride
// band, NaN when the trot falls or a stride fails. No Ceres solve.
//
// Why not max |lambda| alone: many trots are not period-1 cycles but wander chaotically in a band; at a point of the
// band the local Jacobian's max |lambda| is erratic, sometimes < 1 by chance: noise as an objective, and a
// max_multiplier constraint could accept a chaotic trot. Why not "periodic" alone: a stable cycle need not have
// converged after the settling run, whose control grid is not synchronised with top of flight; iterated by the map
// it contracts. The non-converging score cannot pass max_multiplier <= 1 and ranks smaller bands better, a slope
// for the optimiser.
//
// Whoever runs an evaluation passes the scorer in (tune::TuneOptions::cycle, the Evaluator): the tune layer does
// not know the cycle layer. The value does not depend on a run's perturbation seed, so the runs of one evaluation
// share it: the first asking computes it, concurrent askers wait for that result. The cache keeps the latest
// `capacity` (parameters, command) pairs; copies of a scorer share it.
#pragma once

#include <cstddef>
#include <memory>

#include "gaittune/control/controller_params.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/model/robot.hpp"

namespace gaittune::cycle {

class QuickCycleScorer {
 public:
  QuickCycleScorer(RobotPtr robot, StanceMode mode, std::size_t capacity = 64);
  double operator()(const ControllerParams& params, const CommandPoint& command) const;
  // The analysis without the cache.
  static double uncached(const Robot& robot, StanceMode mode, const ControllerParams& params,
                         const CommandPoint& command);
  std::size_t cached() const;  // entries held now (tests)

 private:
  struct Cache;
  RobotPtr robot_;
  StanceMode mode_;
  std::shared_ptr<Cache> cache_;
};

}  // namespace gaittune::cycle
