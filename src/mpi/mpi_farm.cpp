#include "gaittune/mpi/mpi_farm.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <map>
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

// Message tags. Commands (rank 0 -> worker) are arrays of doubles: {kStop} or {kEval, sequence, stage, values...};
// a cancel carries the sequence number of the evaluation it stops, so a late one never stops the next.
enum Tag : int { kHello = 1, kCommand = 2, kResult = 3, kCancel = 4 };
constexpr double kStop = 0, kEval = 1;
// After a stop, how long rank 0 waits for the workers' answers before it gives up on them and writes its outputs:
// a live worker answers within a simulation step of the cancel, a dead one never (mpirun is then tearing the job
// down, and gives rank 0 odls_base_sigkill_timeout seconds after its SIGTERM: docs/throughput.md).
constexpr double kCancelGraceSeconds = 3;

// A worker's SIGTERM/SIGINT (mpirun sends SIGTERM to every rank when one dies or it is stopped): cancel the runs in
// progress, answer rank 0 and wait for its stop, instead of dying and leaving rank 0 to wait out the grace period.
std::atomic<bool> gWorkerSignal{false};
extern "C" void onWorkerSignal(int) { gWorkerSignal.store(true); }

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
  check(MPI_Send(b.data(), static_cast<int>(b.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD), "send");
}

json recvJson(int source, int tag, const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::vector<std::uint8_t> b(count);
  check(MPI_Recv(b.data(), count, MPI_BYTE, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receive");
  return json::from_msgpack(b);
}

// A blocking probe that sleeps: Open MPI's own blocking calls spin on a core, which a waiting worker would take
// from the ranks that simulate when the job shares (or oversubscribes) the cores. 1 ms is nothing next to a run.
MPI_Status waitFor(int source, int tag) {
  MPI_Status st;
  for (int flag = 0;;) {
    check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &st), "probe");
    if (flag) return st;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

json recvJson(int source, int tag) { return recvJson(source, tag, waitFor(source, tag)); }

std::vector<int> share(int runs, int rank, int ranks) {
  std::vector<int> idx;
  for (int i = rank; i < runs; i += ranks) idx.push_back(i);
  return idx;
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
  // Funneled: the simulation threads never call MPI, only the main thread does.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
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

void checkRankCount(const tune::Problem& problem, int ranks) {
  const int most = maxRuns(problem);
  if (ranks > most)
    throw InputError(problem.file, "mpirun -np",
                     "at most " + std::to_string(most) + " ranks: an evaluation has " + std::to_string(most) +
                         " runs (scenarios x seeds), and rank i gets runs i, i+K, ...; " + std::to_string(ranks) +
                         " ranks would leave " + std::to_string(ranks - most) + " idle");
}

Farm::Farm(const Session& s, const tune::Problem& problem, const Identity& id) : s_(s) {
  // The workers make the same check and stop after their handshake, which is then never read.
  checkRankCount(problem, s.size());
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

void Farm::stopWorkers() {
  if (stopped_) return;
  stopped_ = true;
  const double stop = kStop;
  for (int w = 1; w < s_.size(); ++w) MPI_Send(&stop, 1, MPI_DOUBLE, w, kCommand, MPI_COMM_WORLD);
}

void Farm::runAll(const tune::Evaluator& ev, const std::vector<double>& values, std::vector<tune::RunResult>& results,
                  std::vector<std::exception_ptr>& errors, const std::atomic<bool>* cancel) {
  static std::uint64_t sequence = 0;
  const double seq = static_cast<double>(++sequence);
  const int ranks = s_.size();
  const int n = static_cast<int>(ev.runs().size());
  std::vector<double> cmd{kEval, seq, static_cast<double>(ev.stage())};
  cmd.insert(cmd.end(), values.begin(), values.end());
  for (int w = 1; w < ranks; ++w)
    check(MPI_Send(cmd.data(), static_cast<int>(cmd.size()), MPI_DOUBLE, w, kCommand, MPI_COMM_WORLD),
          "send an evaluation");
  // Rank 0's own share while the others work on theirs.
  ev.runSubset(ev.problem().paramsAt(values), share(n, 0, ranks), results, errors, cancel);

  std::vector<bool> pending(ranks, true);
  pending[0] = false;
  int left = ranks - 1;
  bool cancelled = false;
  Clock::time_point giveUp;
  while (left > 0) {
    for (int w = 1; w < ranks; ++w) {
      if (!pending[w]) continue;
      int flag = 0;
      MPI_Status st;
      check(MPI_Iprobe(w, kResult, MPI_COMM_WORLD, &flag, &st), "probe for results");
      if (!flag) continue;
      readResults(recvJson(w, kResult, st), results, errors);
      pending[w] = false;
      --left;
    }
    if (left == 0) break;
    if (!cancelled && cancel && cancel->load()) {
      cancelled = true;
      giveUp = Clock::now() +
               std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kCancelGraceSeconds));
      for (int w = 1; w < ranks; ++w)
        if (pending[w]) MPI_Send(&seq, 1, MPI_DOUBLE, w, kCancel, MPI_COMM_WORLD);  // a dead one: ignored
    }
    if (cancelled && Clock::now() > giveUp) break;
    // Polling, not a blocking receive, so that a stop is seen while the workers simulate; 1 ms costs nothing.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  for (int w = 1; w < ranks; ++w)
    if (pending[w])
      for (int i : share(n, w, ranks)) errors[i] = std::make_exception_ptr(tune::Interrupted());
}

int serve(const Session& s, const std::function<tune::Problem()>& load, const std::string& codeHash, int threads) {
  std::optional<tune::Problem> problem;
  json hello;
  try {
    problem = load();
    checkRankCount(*problem, s.size());
    hello = {{"ok", true}, {"problem_hash", tune::problemHash(*problem)}, {"code_hash", codeHash}};
  } catch (const std::exception& e) {
    hello = {{"ok", false}, {"error", e.what()}};
  }
  sendJson(0, kHello, hello);
  // Rank 0 reports the error (it meets the same one, or hears of it in the handshake).
  if (!problem || !hello.at("ok").get<bool>()) return 2;

  std::signal(SIGTERM, onWorkerSignal);
  std::signal(SIGINT, onWorkerSignal);
  std::map<int, std::unique_ptr<tune::Evaluator>> evaluators;  // by stage, built on first use
  for (;;) {
    const MPI_Status st = waitFor(0, kCommand);
    int count = 0;
    MPI_Get_count(&st, MPI_DOUBLE, &count);
    std::vector<double> cmd(count);
    check(MPI_Recv(cmd.data(), count, MPI_DOUBLE, 0, kCommand, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receive");
    if (cmd.empty() || cmd[0] == kStop) return 0;
    const double seq = cmd[1];
    const int stage = static_cast<int>(cmd[2]);
    const std::vector<double> values(cmd.begin() + 3, cmd.end());
    auto& ev = evaluators[stage];
    if (!ev) ev = std::make_unique<tune::Evaluator>(*problem, stage, threads);
    const int n = static_cast<int>(ev->runs().size());
    const std::vector<int> idx = share(n, s.rank(), s.size());
    std::vector<tune::RunResult> results(n);
    std::vector<std::exception_ptr> errors(n);
    std::atomic<bool> cancel{false}, done{false};
    std::thread t([&] {
      try {
        ev->runSubset(problem->paramsAt(values), idx, results, errors, &cancel);
      } catch (...) {
        for (int i : idx)
          if (!errors[i]) errors[i] = std::current_exception();
      }
      done.store(true);
    });
    while (!done.load()) {
      int flag = 0;
      MPI_Status cs;
      MPI_Iprobe(0, kCancel, MPI_COMM_WORLD, &flag, &cs);
      if (flag) {
        double which = 0;
        MPI_Recv(&which, 1, MPI_DOUBLE, 0, kCancel, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (which == seq) cancel.store(true);
      }
      if (gWorkerSignal.load()) cancel.store(true);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    t.join();
    sendJson(0, kResult, resultJson(idx, results, errors));
  }
}

}  // namespace gaittune::mpi
