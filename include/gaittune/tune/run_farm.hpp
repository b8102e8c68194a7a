// Where the runs of one evaluation execute. By default an Evaluator runs them on its own threads; a RunFarm given
// to it (TuneOptions::farm) takes over, e.g. the MPI farm (src/mpi/) that spreads them over the ranks of an
// mpirun job. Whatever the farm, each result lands at its run's index, so Evaluator::combine reduces in the serial
// order and the evaluation is bit-identical to a single-process one (each run is deterministic for its seed). A farm
// may be split into groups, each evaluating for one of a stage's independent searches at the same time.
#pragma once

#include <atomic>
#include <exception>
#include <vector>

#include "gaittune/tune/evaluate.hpp"

namespace gaittune::tune {

class RunFarm {
 public:
  virtual ~RunFarm() = default;
  // Every run of ev (ev.runs()) at the tuned values (physical units, as Evaluator::evaluate takes them): results[i]
  // or errors[i] for run i (both sized ev.runs().size() by the caller). cancel (may be null): stop early; the
  // stopped runs' errors are Interrupted.
  virtual void runAll(const Evaluator& ev, const std::vector<double>& values, std::vector<RunResult>& results,
                      std::vector<std::exception_ptr>& errors, const std::atomic<bool>* cancel, int group) = 0;
  // Independent searches (optimizer.starts): splits the farm into at most `wanted` groups that evaluate at once,
  // one search each, and returns how many it made (1: one group, the whole farm). Called before each stage's
  // searches (the same answer each time); runAll's group is then in [0, that count), and calls for different groups
  // may come from different threads.
  virtual int useGroups(int wanted) {
    (void)wanted;
    return 1;
  }
  // Group `group` has no search left in this stage: its workers may join a group whose search still runs (where
  // runs go never changes a value).
  virtual void searchDone(int group) { (void)group; }
};

}  // namespace gaittune::tune
