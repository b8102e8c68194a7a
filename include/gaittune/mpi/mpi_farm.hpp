// Open MPI scale-out of `gaittune tune` (built with GAITTUNE_MPI; docs/throughput.md). Every rank loads the same
// problem; rank 0 alone runs the optimizer and writes the study store, and for each evaluation sends the tuned
// values and where each run goes to the other ranks (placed on the previous evaluation's measured costs, on each
// rank's threads); the results come back to rank 0 by run index, so the reduction is the serial one and the study
// is bit-identical to a single-process run's, on any number of ranks (a study can be resumed on another rank
// count). The limit-cycle score, which depends on the parameters and speed but not on a run's seed, is computed by
// one rank per speed and sent to the others.
//
// A problem with independent searches (optimizer.starts) splits the ranks into groups (useGroups: contiguous
// blocks, group 0 with rank 0), one search per group at a time: rank 0 drives every search from a thread of its own,
// sends each evaluation to its group's ranks only, and alone writes the store. A group whose search has ended gives
// its ranks to one still running, from that one's next evaluation on. Each search is the same, call for
// call, as on one process, so the study is too (but for the order of the store's ids).
//
// A stop (Ctrl-C, SIGTERM: mpirun forwards it, and kills the other ranks when one dies) cancels the evaluation in
// progress on every rank that is still alive; rank 0 then writes its outputs as a single-process run does, with
// every finished evaluation already committed, and `tune --resume` continues on any number of ranks.
//
// This header does not include <mpi.h>: the MPI types stay inside src/mpi/.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "gaittune/mpi/launch.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/run_farm.hpp"

namespace gaittune::mpi {

// MPI_Init_thread (serialized: rank 0's search threads call MPI one at a time) ... MPI_Finalize; one per process.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  int localSize() const { return localSize_; }  // ranks on this node (for the default thread count)
  // threads <= 0 (all cores): the node's cores shared among its ranks, so ranks do not oversubscribe their node.
  int threadsPerRank(int threads) const;
  // Whether this MPI gives the thread level the groups of ranks need (else the searches run one after the other).
  bool serialized() const { return serialized_; }

 private:
  int rank_ = 0, size_ = 1, localSize_ = 1;
  bool serialized_ = false;
};

// What every rank checks of itself before work starts (rank 0 compares the workers' with its own).
struct Identity {
  std::string problemHash, codeHash;
};

// Rank 0's side. The constructor waits for every worker's handshake (its problem loaded, or why not) and throws
// InputError if one failed, loaded a different problem or runs different code. useGroups throws InputError if a
// group would have more ranks than an evaluation has runs (the extra ranks would idle): the command line calls it
// before anything is written. The destructor tells the workers to stop.
class Farm : public tune::RunFarm {
 public:
  // cycle: the problem's cycle scorer (tune::CycleScorer); the farm computes each score on one rank with it.
  Farm(const Session& s, const tune::Problem& problem, const Identity& id, tune::CycleScorer cycle);
  ~Farm() override;
  void runAll(const tune::Evaluator& ev, const std::vector<double>& values, std::vector<tune::RunResult>& results,
              std::vector<std::exception_ptr>& errors, const std::atomic<bool>* cancel, int group) override;
  int useGroups(int wanted) override;
  // The finished group's ranks join the running group with the fewest (up to one rank per run).
  void searchDone(int group) override;
  // How many times a finished search's ranks joined another (for the job's last line).
  int ranksHandedOver() const;
  // The cycle scorer rank 0's evaluators must use (TuneOptions::cycle): each speed's score is computed once, by
  // one rank, and shared (the workers' evaluators use the same kind of scorer).
  tune::CycleScorer cycleScorer();

 private:
  struct State;
  const Session& s_;
  std::unique_ptr<State> state_;
  bool stopped_ = false;
  void stopWorkers();
};

// A worker's side (rank > 0): load() failed -> report it to rank 0 (why) and return 2; else serve evaluations until
// rank 0 says stop, return 0. scorerFor: the cycle scorer of the loaded problem (as rank 0's). threads: per rank
// (Session::threadsPerRank).
int serve(const Session& s, const std::function<tune::Problem()>& load,
          const std::function<tune::CycleScorer(const tune::Problem&)>& scorerFor, const std::string& codeHash,
          int threads);

}  // namespace gaittune::mpi
