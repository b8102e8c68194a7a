#include "gaittune/mpi/mpi_farm.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <future>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "gaittune/common/error.hpp"
#include "gaittune/tune/tuner.hpp"

namespace gaittune::mpi {

namespace {

using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// Message tags. Commands (rank 0 -> worker) are arrays of doubles: {kStop} or {kEval, sequence, stage, N, N values,
// G, G cycle owners, n, n run owners, m, m member ranks}; a cancel carries the sequence number of the evaluation it
// stops, so a late one never stops the next; a cycle score is {sequence, group, value, ok}, sent to the members.
enum Tag : int { kHello = 1, kCommand = 2, kResult = 3, kCancel = 4, kCycle = 5 };
constexpr double kStop = 0, kEval = 1;
// After a stop, how long rank 0 waits for the workers' answers before it gives up on them and writes its outputs:
// a live worker answers within a simulation step of the cancel, a dead one never (mpirun is then tearing the job
// down, and gives rank 0 odls_base_sigkill_timeout seconds after its SIGTERM: docs/throughput.md).
constexpr double kCancelGraceSeconds = 3;

// A worker's SIGTERM/SIGINT (mpirun sends SIGTERM to every rank when one dies or it is stopped): cancel the runs in
// progress, answer rank 0 and wait for its stop, instead of dying and leaving rank 0 to wait out the grace period.
std::atomic<bool> gWorkerSignal{false};
extern "C" void onWorkerSignal(int) { gWorkerSignal.store(true); }

// Rank 0's searches (optimizer.starts on groups of ranks) call MPI from their own threads, one call at a time
// (MPI_THREAD_SERIALIZED): every MPI call of this file holds this lock.
std::mutex gMpi;
#define GAITTUNE_MPI_LOCKED std::lock_guard<std::mutex> mpiLock(gMpi)

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char msg[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, msg, &len);
  throw std::runtime_error(std::string("MPI ") + what + ": " + std::string(msg, len));
}

// Binary MessagePack keeps every double bit for bit (JSON text would too, but costs more to print and parse).
void sendJson(int dest, int tag, const json& j) {
  const std::vector<std::uint8_t> b = json::to_msgpack(j);
  GAITTUNE_MPI_LOCKED;
  check(MPI_Send(b.data(), static_cast<int>(b.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD), "send");
}

json recvJson(int source, int tag, const MPI_Status& probed) {
  int count = 0;
  std::vector<std::uint8_t> b;
  {
    GAITTUNE_MPI_LOCKED;
    MPI_Get_count(&probed, MPI_BYTE, &count);
    b.resize(count);
    check(MPI_Recv(b.data(), count, MPI_BYTE, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receive");
  }
  return json::from_msgpack(b);
}

// A blocking probe that sleeps: Open MPI's own blocking calls spin on a core, which a waiting worker would take
// from the ranks that simulate when the job shares (or oversubscribes) the cores. 1 ms is nothing next to a run.
MPI_Status waitFor(int source, int tag) {
  MPI_Status st;
  for (int flag = 0;;) {
    {
      GAITTUNE_MPI_LOCKED;
      check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &st), "probe");
    }
    if (flag) return st;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

json recvJson(int source, int tag) { return recvJson(source, tag, waitFor(source, tag)); }

std::vector<int> mine(const std::vector<int>& owner, int rank) {
  std::vector<int> idx;
  for (int i = 0; i < static_cast<int>(owner.size()); ++i)
    if (owner[i] == rank) idx.push_back(i);
  return idx;
}

// The cycle score depends on the parameters and the held command only, not on a run's seed (the cycle scorer,
// cycle/quick_scorer.hpp, computes it once per process for all runs that share them). Spread over ranks, every rank
// would compute it again, and in trot-2 it costs as much as five runs: so each distinct command of an evaluation is
// a "cycle group" computed by one rank, which sends the value to the others; their runs add it to their terms when
// it comes (Evaluator::runSubset).
std::vector<CommandPoint> cycleGroups(const tune::Evaluator& ev) {
  std::vector<CommandPoint> commands;
  for (int s : ev.cycleGroups()) commands.push_back(ev.scenarios()[s].heldCommand());
  return commands;
}

// Greedy longest-first placement on the estimated costs (cycle groups first, then the runs): each item to the
// least-loaded rank. Where work goes never changes a value (each is deterministic, and rank 0 reduces in run order),
// so the placement may follow measured times.
void place(int ranks, int groups, int runs, double cycleCost, double runCost, std::vector<int>& groupOwner,
           std::vector<int>& runOwner) {
  std::vector<double> load(ranks, 0.0);
  auto least = [&] { return static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin()); };
  groupOwner.assign(groups, 0);
  runOwner.assign(runs, 0);
  for (int g = 0; g < groups; ++g) load[groupOwner[g] = least()] += cycleCost;
  for (int i = 0; i < runs; ++i) load[runOwner[i] = least()] += runCost;
}

// One process's side of the cycle groups of the evaluation in progress. The run threads call scorer(); the main
// thread (the only one that calls MPI) calls pump() while they run.
class CycleShare {
 public:
  CycleShare(int rank, tune::CycleScorer inner) : rank_(rank), inner_(std::move(inner)) {}
  ~CycleShare() { finish(); }

  tune::CycleScorer scorer() {
    return [this](const ControllerParams& params, const CommandPoint& command) { return value(params, command); };
  }

  // Main thread, before the runs start: the owned groups are computed on their own threads at once. members: the
  // ranks of this evaluation (the scores go to them).
  void begin(double seq, const ControllerParams& params, const std::vector<CommandPoint>& commands,
             const std::vector<int>& owner, const std::vector<int>& members) {
    finish();
    std::lock_guard<std::mutex> lock(mutex_);
    seq_ = seq;
    members_ = members;
    aborted_.store(false);
    computeSeconds_ = 0;
    groups_.clear();
    groups_.resize(commands.size());
    for (size_t g = 0; g < commands.size(); ++g) {
      Group& gr = groups_[g];
      gr.command = commands[g];
      gr.owner = owner[g];
      gr.future = gr.promise.get_future().share();
    }
    active_ = !commands.empty();
    for (size_t g = 0; g < commands.size(); ++g) {
      if (owner[g] != rank_) continue;
      const CommandPoint command = commands[g];
      threads_.emplace_back([this, g, command, params] {
        const auto t0 = Clock::now();
        double v = NAN;
        bool ok = true;
        std::exception_ptr err;
        try {
          v = inner_(params, command);
        } catch (...) {
          ok = false;
          err = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mutex_);
        computeSeconds_ = std::max(computeSeconds_, std::chrono::duration<double>(Clock::now() - t0).count());
        Group& gr = groups_[g];
        if (ok)
          gr.promise.set_value(v);
        else
          gr.promise.set_exception(err);
        outbox_.push_back({static_cast<double>(g), v, ok ? 1.0 : 0.0});
      });
    }
  }

  // Main thread: sends the scores this rank computed to the evaluation's other members, takes in theirs.
  void pump() {
    std::vector<std::array<double, 3>> out;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      out.swap(outbox_);
    }
    for (const auto& o : out) {
      const double msg[4] = {seq_, o[0], o[1], o[2]};
      for (int w : members_)
        if (w != rank_) {
          GAITTUNE_MPI_LOCKED;
          MPI_Send(msg, 4, MPI_DOUBLE, w, kCycle, MPI_COMM_WORLD);
        }
    }
    for (int flag = 1; flag;) {
      MPI_Status st;
      double msg[4];
      {
        GAITTUNE_MPI_LOCKED;
        MPI_Iprobe(MPI_ANY_SOURCE, kCycle, MPI_COMM_WORLD, &flag, &st);
        if (flag) MPI_Recv(msg, 4, MPI_DOUBLE, st.MPI_SOURCE, kCycle, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      }
      if (!flag) break;
      std::lock_guard<std::mutex> lock(mutex_);
      const size_t g = static_cast<size_t>(msg[1]);
      if (msg[0] != seq_ || g >= groups_.size() || groups_[g].owner == rank_ || groups_[g].received) continue;
      groups_[g].received = true;
      if (msg[3] != 0)
        groups_[g].promise.set_value(msg[2]);
      else
        groups_[g].promise.set_exception(std::make_exception_ptr(
            std::runtime_error("the cycle score failed on rank " + std::to_string(st.MPI_SOURCE))));
    }
  }

  void abort() { aborted_.store(true); }  // a stop: the runs waiting for a score give up (Interrupted)

  // Main thread, after the runs: waits for the owned computations and sends their scores; the longest one's seconds.
  double finish() {
    for (auto& t : threads_) t.join();
    threads_.clear();
    if (active_) pump();
    active_ = false;
    return computeSeconds_;
  }

 private:
  struct Group {
    CommandPoint command;
    int owner = 0;
    bool received = false;
    std::promise<double> promise;
    std::shared_future<double> future;
  };

  double value(const ControllerParams& params, const CommandPoint& command) {
    std::shared_future<double> f;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const Group& g : groups_)
        if (active_ && g.command == command) f = g.future;
    }
    if (!f.valid()) return inner_(params, command);  // not an evaluation of the farm (cannot happen in tune)
    while (f.wait_for(std::chrono::milliseconds(5)) != std::future_status::ready)
      if (aborted_.load()) throw tune::Interrupted();
    return f.get();
  }

  const int rank_;
  std::vector<int> members_;
  tune::CycleScorer inner_;
  std::mutex mutex_;
  double seq_ = 0;
  bool active_ = false;
  std::atomic<bool> aborted_{false};
  double computeSeconds_ = 0;
  std::vector<Group> groups_;
  std::vector<std::array<double, 3>> outbox_;
  std::vector<std::thread> threads_;
};

// The command of one evaluation, and its parts as a worker reads them.
struct Command {
  double seq = 0;
  int stage = 0;
  std::vector<double> values;
  std::vector<CommandPoint> cycleCommands;  // the cycle groups, recomputed by the worker from its evaluator
  std::vector<int> groupOwner, runOwner;
  std::vector<int> members;  // the ranks that evaluate it (a group of the farm's, RunFarm::useGroups)
};

std::vector<double> encode(const Command& c) {
  std::vector<double> m{kEval, c.seq, static_cast<double>(c.stage), static_cast<double>(c.values.size())};
  m.insert(m.end(), c.values.begin(), c.values.end());
  m.push_back(static_cast<double>(c.groupOwner.size()));
  for (int o : c.groupOwner) m.push_back(o);
  m.push_back(static_cast<double>(c.runOwner.size()));
  for (int o : c.runOwner) m.push_back(o);
  m.push_back(static_cast<double>(c.members.size()));
  for (int o : c.members) m.push_back(o);
  return m;
}

Command decode(const std::vector<double>& m) {
  Command c;
  size_t k = 1;
  c.seq = m.at(k++);
  c.stage = static_cast<int>(m.at(k++));
  const size_t nv = static_cast<size_t>(m.at(k++));
  c.values.assign(m.begin() + k, m.begin() + k + nv);
  k += nv;
  const size_t ng = static_cast<size_t>(m.at(k++));
  for (size_t g = 0; g < ng; ++g) c.groupOwner.push_back(static_cast<int>(m.at(k++)));
  const size_t nr = static_cast<size_t>(m.at(k++));
  for (size_t i = 0; i < nr; ++i) c.runOwner.push_back(static_cast<int>(m.at(k++)));
  const size_t nm = static_cast<size_t>(m.at(k++));
  for (size_t i = 0; i < nm; ++i) c.members.push_back(static_cast<int>(m.at(k++)));
  return c;
}

json resultJson(const std::vector<int>& idx, const std::vector<tune::RunResult>& results,
                const std::vector<std::exception_ptr>& errors) {
  json runs = json::array();
  for (int i : idx) {
    json r;
    r["i"] = i;
    if (errors[i]) {
      try {
        std::rethrow_exception(errors[i]);
      } catch (const tune::Interrupted&) {
        r["interrupted"] = true;
      } catch (const std::exception& e) {
        r["error"] = e.what();
      } catch (...) {
        r["error"] = "unknown exception";
      }
    } else {
      const tune::RunResult& x = results[i];
      r["scenario"] = x.spec.scenario;
      r["seed"] = x.spec.seed;
      r["score"] = x.score;
      r["terms"] = x.terms;
      const tune::RunContext& c = x.context;
      r["context"] = {c.duration, c.commandedSpeed, c.tofTarget, c.controlRate, c.limitCycle};
      r["summary"] = x.summaryJson;
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

void readResults(const json& runs, std::vector<tune::RunResult>& results, std::vector<std::exception_ptr>& errors) {
  for (const json& r : runs) {
    const int i = r.at("i").get<int>();
    if (r.contains("interrupted")) {
      errors.at(i) = std::make_exception_ptr(tune::Interrupted());
    } else if (r.contains("error")) {
      errors.at(i) = std::make_exception_ptr(std::runtime_error(r["error"].get<std::string>()));
    } else {
      tune::RunResult& x = results.at(i);
      x.spec.scenario = r.at("scenario").get<int>();
      x.spec.seed = r.at("seed").get<std::uint64_t>();
      x.score = r.at("score").get<double>();
      x.terms = r.at("terms").get<tune::Terms>();
      const json& c = r.at("context");
      x.context = {c[0].get<double>(), c[1].get<double>(), c[2].get<double>(), c[3].get<double>(), c[4].get<double>()};
      x.summaryJson = r.at("summary");
    }
  }
}

int maxRuns(const tune::Problem& p) {
  int most = 0;
  for (int s = 0; s < p.stageCount(); ++s) {
    int n = 0;
    for (const tune::Scenario& sc : p.stageScenarios(s)) n += static_cast<int>(sc.seeds.size());
    most = std::max(most, n);
  }
  return most;
}

}  // namespace

Session::Session() {
  int provided = 0;
  // Serialized: the simulation threads never call MPI; rank 0's searches on groups of ranks do, one at a time (gMpi).
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  serialized_ = provided >= MPI_THREAD_SERIALIZED;
  // Errors come back as codes (then exceptions) instead of aborting this rank mid-commit.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &localSize_);
  MPI_Comm_free(&node);
}

Session::~Session() { MPI_Finalize(); }

int Session::threadsPerRank(int threads) const {
  if (threads > 0) return threads;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, localSize_));
}

void checkRankCount(const std::string& file, int most, int ranks, int groups) {
  if ((ranks + groups - 1) / groups <= most) return;  // the largest group has at most one rank per run
  const std::string runs = "an evaluation has " + std::to_string(most) + " runs (scenarios x seeds)";
  if (groups == 1)
    throw InputError(file, "mpirun -np",
                     "at most " + std::to_string(most) + " ranks: " + runs + ", and rank i gets runs i, i+K, ...; " +
                         std::to_string(ranks) + " ranks would leave " + std::to_string(ranks - most) + " idle");
  throw InputError(file, "mpirun -np",
                   "at most " + std::to_string(most * groups) + " ranks: " + runs + " and " + std::to_string(groups) +
                       " independent searches run at once, one per group of ranks; " + std::to_string(ranks) +
                       " ranks would leave some idle");
}

struct Farm::State {
  std::string problemFile;
  int mostRuns = 0;   // runs per evaluation (the largest stage's): the rank-count check of useGroups
  CycleShare cycles;  // rank 0's share of the cycle scores: group 0's evaluations (the group with rank 0)
  struct Group {
    std::vector<int> members;           // ranks (group 0 begins with rank 0); read at each evaluation's start
    double runCost = 1, cycleCost = 1;  // seconds, measured on its previous evaluation (a first guess before)
    bool done = false;                  // its search has ended (searchDone): its ranks went to another group
  };
  std::mutex groupsMutex;  // members and done: searchDone and the start of runAll come from the searches' threads
  std::vector<Group> groups;
  int handedOver = 0;
  std::atomic<std::uint64_t> sequence{0};
  State(int rank, int ranks, tune::CycleScorer cycle) : cycles(rank, std::move(cycle)) {
    groups.resize(1);
    for (int r = 0; r < ranks; ++r) groups[0].members.push_back(r);
  }
};

Farm::Farm(const Session& s, const tune::Problem& problem, const Identity& id, tune::CycleScorer cycle)
    : s_(s), state_(std::make_unique<State>(s.rank(), s.size(), std::move(cycle))) {
  state_->problemFile = problem.file;
  state_->mostRuns = maxRuns(problem);
  std::string failed;
  for (int w = 1; w < s.size(); ++w) {
    const json h = recvJson(w, kHello);
    std::string why;
    if (!h.at("ok").get<bool>())
      why = h.at("error").get<std::string>();
    else if (h.at("problem_hash") != id.problemHash)
      why = "it loaded a different problem (hash " + h.at("problem_hash").get<std::string>() + ", rank 0 " +
            id.problemHash + "): every rank must see the same problem and parameter files";
    else if (h.at("code_hash") != id.codeHash)
      why = "it runs other code (code hash " + h.at("code_hash").get<std::string>() + ", rank 0 " + id.codeHash +
            "): every rank must run the same gaittune build";
    if (!why.empty() && failed.empty()) failed = "rank " + std::to_string(w) + ": " + why;
  }
  if (!failed.empty()) {
    stopWorkers();  // the ones that are waiting for work; the failed ones have returned
    throw InputError(problem.file, "mpirun", "every rank ready (" + failed + ")");
  }
}

Farm::~Farm() {
  try {
    stopWorkers();
  } catch (...) {  // a dead worker: nothing left to tell it
  }
}

tune::CycleScorer Farm::cycleScorer() { return state_->cycles.scorer(); }

int Farm::useGroups(int wanted) {
  // Contiguous blocks of ranks, as even as they go: on a cluster a group then tends to share a node.
  const int ranks = s_.size();
  const int g = s_.serialized() ? std::clamp(wanted, 1, ranks) : 1;
  // More ranks than a group can use would idle: refused (the command line asks before anything is written).
  checkRankCount(state_->problemFile, state_->mostRuns, ranks, g);
  std::lock_guard<std::mutex> lock(state_->groupsMutex);
  state_->groups.assign(g, {});
  for (int k = 0; k < g; ++k)
    for (int r = k * ranks / g; r < (k + 1) * ranks / g; ++r) state_->groups[k].members.push_back(r);
  return g;
}

void Farm::searchDone(int group) {
  State& st = *state_;
  std::lock_guard<std::mutex> lock(st.groupsMutex);
  st.groups.at(group).done = true;
  int target = -1;
  for (int k = 0; k < static_cast<int>(st.groups.size()); ++k)
    if (!st.groups[k].done && (target < 0 || st.groups[k].members.size() < st.groups[target].members.size()))
      target = k;
  if (target < 0) return;
  std::vector<int>& from = st.groups[group].members;
  std::vector<int>& to = st.groups[target].members;
  // At most one rank per run: more would idle in every evaluation.
  bool moved = false;
  while (!from.empty() && static_cast<int>(to.size()) < st.mostRuns) {
    to.push_back(from.front());
    from.erase(from.begin());
    moved = true;
  }
  st.handedOver += moved;
}

int Farm::ranksHandedOver() const {
  std::lock_guard<std::mutex> lock(state_->groupsMutex);
  return state_->handedOver;
}

void Farm::stopWorkers() {
  if (stopped_) return;
  stopped_ = true;
  const double stop = kStop;
  GAITTUNE_MPI_LOCKED;
  for (int w = 1; w < s_.size(); ++w) MPI_Send(&stop, 1, MPI_DOUBLE, w, kCommand, MPI_COMM_WORLD);
}

namespace {

// One evaluation's command to a group: its runs and cycle scores placed on the members by the costs measured on
// the group's previous evaluation.
Command evaluationCommand(const tune::Evaluator& ev, const std::vector<double>& values, const std::vector<int>& members,
                          double seq, double cycleCost, double runCost) {
  Command c;
  c.seq = seq;
  c.stage = ev.stage();
  c.values = values;
  c.cycleCommands = cycleGroups(ev);
  c.members = members;
  place(static_cast<int>(members.size()), static_cast<int>(c.cycleCommands.size()), static_cast<int>(ev.runs().size()),
        cycleCost, runCost, c.groupOwner, c.runOwner);
  for (int& o : c.groupOwner) o = members[o];
  for (int& o : c.runOwner) o = members[o];
  return c;
}

void sendCommand(const Command& c) {
  const std::vector<double> cmd = encode(c);
  for (int w : c.members)
    if (w != 0) {
      GAITTUNE_MPI_LOCKED;
      check(MPI_Send(cmd.data(), static_cast<int>(cmd.size()), MPI_DOUBLE, w, kCommand, MPI_COMM_WORLD),
            "send an evaluation");
    }
}

// The workers' answers to one evaluation, polled (not a blocking receive, so that a stop is seen while the workers
// simulate) while rank 0's own share runs on its thread and rank 0 serves the group's cycle scores.
class ResultCollector {
 public:
  ResultCollector(const Command& c, CycleShare* cycles, std::vector<tune::RunResult>& results,
                  std::vector<std::exception_ptr>& errors)
      : c_(c), cycles_(cycles), results_(results), errors_(errors), pending_(c.members.size(), true) {
    for (size_t m = 0; m < c.members.size(); ++m)
      if (c.members[m] == 0)
        pending_[m] = false;
      else
        ++left_;
  }

  // Until every worker answered and rank 0's share is done; cancelled, until rank 0's share is done and the
  // workers had their grace period.
  void run(const std::atomic<bool>& ownDone, const std::atomic<bool>* cancel) {
    bool cancelled = false;
    Clock::time_point giveUp;
    while (left_ > 0 || !ownDone.load()) {
      if (cycles_) cycles_->pump();
      receiveAnswers();
      if (left_ == 0 && ownDone.load()) break;
      if (!cancelled && cancel && cancel->load()) {
        cancelled = true;
        if (cycles_) cycles_->abort();
        giveUp = Clock::now() +
                 std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kCancelGraceSeconds));
        cancelPending();
      }
      if (cancelled && ownDone.load() && Clock::now() > giveUp) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // 1 ms of polling costs nothing
    }
  }

  double cycleSeconds() const { return cycleSeconds_; }

  // A worker that never answered: its runs were interrupted.
  void markUnanswered() {
    for (size_t m = 0; m < pending_.size(); ++m)
      if (pending_[m])
        for (int i : mine(c_.runOwner, c_.members[m])) errors_[i] = std::make_exception_ptr(tune::Interrupted());
  }

 private:
  void receiveAnswers() {
    for (size_t m = 0; m < pending_.size(); ++m) {
      if (!pending_[m]) continue;
      const int w = c_.members[m];
      int flag = 0;
      MPI_Status ps;
      {
        GAITTUNE_MPI_LOCKED;
        check(MPI_Iprobe(w, kResult, MPI_COMM_WORLD, &flag, &ps), "probe for results");
      }
      if (!flag) continue;
      const json r = recvJson(w, kResult, ps);
      readResults(r.at("runs"), results_, errors_);
      cycleSeconds_ = std::max(cycleSeconds_, r.at("cycle_s").get<double>());
      pending_[m] = false;
      --left_;
    }
  }

  void cancelPending() {
    for (size_t m = 0; m < pending_.size(); ++m)
      if (pending_[m]) {
        GAITTUNE_MPI_LOCKED;
        MPI_Send(&c_.seq, 1, MPI_DOUBLE, c_.members[m], kCancel, MPI_COMM_WORLD);  // a dead one: ignored
      }
  }

  const Command& c_;
  CycleShare* cycles_;  // rank 0's share of the cycle scores, when rank 0 is in the group
  std::vector<tune::RunResult>& results_;
  std::vector<std::exception_ptr>& errors_;
  std::vector<bool> pending_;
  int left_ = 0;
  double cycleSeconds_ = 0;
};

// The next placement's costs: the mean simulated run and the longest cycle score of this evaluation.
void measureCosts(const std::vector<tune::RunResult>& results, const std::vector<std::exception_ptr>& errors, int n,
                  double cycleSeconds, double& runCost, double& cycleCost) {
  double sum = 0;
  int count = 0;
  for (int i = 0; i < n; ++i)
    if (!errors[i] && results[i].summaryJson.contains("wall_s")) {
      sum += results[i].summaryJson["wall_s"].get<double>();
      ++count;
    }
  if (count > 0 && sum > 0) runCost = sum / count;
  if (cycleSeconds > 0) cycleCost = cycleSeconds;
}

}  // namespace

void Farm::runAll(const tune::Evaluator& ev, const std::vector<double>& values, std::vector<tune::RunResult>& results,
                  std::vector<std::exception_ptr>& errors, const std::atomic<bool>* cancel, int group) {
  State& st = *state_;
  State::Group& gr = st.groups.at(group);
  std::vector<int> members;
  {
    std::lock_guard<std::mutex> lock(st.groupsMutex);
    members = gr.members;  // a finished group's ranks join from an evaluation's start only
  }
  // Rank 0 simulates and shares cycle scores only in the group that holds it (group 0, or the one group 0's ranks
  // went to once its search ended): the other groups are evaluated by their ranks alone.
  const bool withRoot = std::find(members.begin(), members.end(), 0) != members.end();
  const Command c = evaluationCommand(ev, values, members, static_cast<double>(st.sequence.fetch_add(1) + 1),
                                      gr.cycleCost, gr.runCost);
  sendCommand(c);
  const ControllerParams params = ev.problem().paramsAt(values);
  if (withRoot) st.cycles.begin(c.seq, params, c.cycleCommands, c.groupOwner, members);
  // Declared before rank 0's thread starts: that thread must be joined whatever happens below (a joinable
  // std::thread destroyed by an exception ends the process).
  ResultCollector collector(c, withRoot ? &st.cycles : nullptr, results, errors);
  // Rank 0's own share on a thread, so that this one can answer the workers (cycle scores) while it runs.
  std::atomic<bool> ownDone{!withRoot};
  std::thread own;
  if (withRoot)
    own = std::thread([&] {
      ev.runSubset(params, mine(c.runOwner, 0), results, errors, cancel);
      ownDone.store(true);
    });
  auto joinOwn = [&] {
    if (own.joinable()) own.join();
  };
  try {
    collector.run(ownDone, cancel);
  } catch (...) {
    if (withRoot) st.cycles.abort();
    joinOwn();
    throw;
  }
  joinOwn();
  double cycleSeconds = collector.cycleSeconds();
  if (withRoot) cycleSeconds = std::max(cycleSeconds, st.cycles.finish());
  collector.markUnanswered();
  measureCosts(results, errors, static_cast<int>(ev.runs().size()), cycleSeconds, gr.runCost, gr.cycleCost);
}

int serve(const Session& s, const std::function<tune::Problem()>& load,
          const std::function<tune::CycleScorer(const tune::Problem&)>& scorerFor, const std::string& codeHash,
          int threads) {
  std::optional<tune::Problem> problem;
  json hello;
  try {
    problem = load();
    hello = {{"ok", true}, {"problem_hash", tune::problemHash(*problem)}, {"code_hash", codeHash}};
  } catch (const std::exception& e) {
    hello = {{"ok", false}, {"error", e.what()}};
  }
  sendJson(0, kHello, hello);
  // Rank 0 reports the error (it meets the same one, or hears of it in the handshake) and exits 2. This rank exits
  // 0: mpirun kills every rank when the first one exits non-zero, and that could be this one, before rank 0 has
  // printed why.
  if (!problem || !hello.at("ok").get<bool>()) return 0;

  std::signal(SIGTERM, onWorkerSignal);
  std::signal(SIGINT, onWorkerSignal);
  CycleShare cycles(s.rank(), problem && scorerFor ? scorerFor(*problem) : tune::CycleScorer{});
  std::map<int, std::unique_ptr<tune::Evaluator>> evaluators;  // by stage, built on first use
  for (;;) {
    const MPI_Status st = waitFor(0, kCommand);
    int count = 0;
    MPI_Get_count(&st, MPI_DOUBLE, &count);
    std::vector<double> msg(count);
    check(MPI_Recv(msg.data(), count, MPI_DOUBLE, 0, kCommand, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receive");
    if (msg.empty() || msg[0] == kStop) return 0;
    const Command c = decode(msg);
    auto& ev = evaluators[c.stage];
    if (!ev) ev = std::make_unique<tune::Evaluator>(*problem, c.stage, threads, cycles.scorer());
    const int n = static_cast<int>(ev->runs().size());
    if (static_cast<int>(c.runOwner.size()) != n)
      throw std::runtime_error("MPI: rank 0 sent " + std::to_string(c.runOwner.size()) + " runs for stage " +
                               std::to_string(c.stage) + ", this rank has " + std::to_string(n));
    const std::vector<int> idx = mine(c.runOwner, s.rank());
    std::vector<tune::RunResult> results(n);
    std::vector<std::exception_ptr> errors(n);
    std::atomic<bool> cancel{false}, done{false};
    const ControllerParams params = problem->paramsAt(c.values);
    cycles.begin(c.seq, params, cycleGroups(*ev), c.groupOwner, c.members);
    std::thread t([&] {
      try {
        ev->runSubset(params, idx, results, errors, &cancel);
      } catch (...) {
        for (int i : idx)
          if (!errors[i]) errors[i] = std::current_exception();
      }
      done.store(true);
    });
    while (!done.load()) {
      cycles.pump();
      int flag = 0;
      MPI_Status cs;
      MPI_Iprobe(0, kCancel, MPI_COMM_WORLD, &flag, &cs);
      if (flag) {
        double which = 0;
        MPI_Recv(&which, 1, MPI_DOUBLE, 0, kCancel, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (which == c.seq) cancel.store(true);
      }
      if (gWorkerSignal.load()) cancel.store(true);
      if (cancel.load()) cycles.abort();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    t.join();
    const double cycleSeconds = cycles.finish();
    sendJson(0, kResult, json{{"runs", resultJson(idx, results, errors)}, {"cycle_s", cycleSeconds}});
  }
}

}  // namespace gaittune::mpi
