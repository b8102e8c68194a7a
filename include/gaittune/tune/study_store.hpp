// The study store: every finished evaluation committed to SQLite (outputs/<problem>/study.sqlite) before the
// next one begins, so a killed run (kill -9 included) loses at most the evaluation in progress, and a resumed
// run finds each point it already paid for by its exact unit-box vector (the simulation is deterministic).
//
// Schema (version 1; problems/README.md repeats it):
//   study(key TEXT PRIMARY KEY, value TEXT)            schema_version, problem_name, problem_file, problem_hash,
//                                                      project_version, code_hash, seed, created_utc,
//                                                      max_evaluations (the budget per stage in force: --budget)
//                                                      starts (independent searches per stage: --starts),
//                                                      start_spread (their first points: --start-spread)
//   evaluations(id INTEGER PRIMARY KEY,                1, 2, ... in the order evaluations finished
//               stage INTEGER, speed_m_s REAL,         gain-schedule stage and its speed (NULL: no schedule)
//               x_key TEXT,                            the unit-box point, bit-exact: hex of the IEEE-754 doubles
//               x_unit TEXT, params TEXT,              JSON: the unit point; {name: value} in physical units
//               objective REAL, score REAL, feasible INTEGER, terms TEXT (JSON {term: mean over runs}),
//               wall_s REAL, finished_utc TEXT,
//               cut INTEGER,                           1: raced (Evaluation::cut): runs holds the prefix that
//                                                      decided it, objective a lower bound; added to older stores
//                                                      as 0 when they are opened for writing
//               UNIQUE(stage, x_key))
//   runs(evaluation, run, scenario TEXT, seed INTEGER, fell INTEGER, fall_reason TEXT, score REAL,
//        terms TEXT, summary TEXT)                     one row per run; summary = simulate's summary.json keys
//   metrics(evaluation, run, name TEXT, value REAL)    every numeric metric, run = -1 for the aggregates
//                                                      (objective, score, feasible, term.*); NULL for NaN
#pragma once

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaittune/tune/evaluate.hpp"

namespace SQLite {
class Database;
}

namespace gaittune::tune {

// An advisory lock (flock(2)) on <store>.lock beside the store, held while one tune uses the study: a second tune
// on the same study is refused (InputError, exit 2) before it reads, moves or writes anything, instead of
// interleaving its commits with the first's. The kernel drops the lock with the descriptor, so it is released
// however the holder ends (kill -9 included) and a stale lock file never blocks anyone. The file keeps the
// holder's pid for the message; it is left in place (removing it could race with a new holder).
class StudyLock {
 public:
  explicit StudyLock(const std::string& storePath);  // creates the folder and <store>.lock if needed
  ~StudyLock();
  StudyLock(const StudyLock&) = delete;
  StudyLock& operator=(const StudyLock&) = delete;
  static std::string lockPath(const std::string& storePath) { return storePath + ".lock"; }
  // Throws the same InputError when another process holds the lock, creating nothing (for the checks that come
  // before the lock is taken and must write nothing when they refuse).
  static void refuseIfInUse(const std::string& storePath);

 private:
  int fd_ = -1;
};

// One stored evaluation as `gaittune study` lists it.
struct StudyRow {
  long long id = 0;    // evaluations.id: 1, 2, ... in the order they finished
  int stage = 0;       // gain-schedule stage
  double speed = NAN;  // the stage's speed, NaN without a schedule
  double objective = 0, score = 0;
  bool feasible = false;
  bool cut = false;                                    // raced: objective is a lower bound (Evaluation::cut)
  std::vector<std::pair<std::string, double>> params;  // tuned parameters, problem order, physical units
  std::vector<std::pair<std::string, double>> terms;   // objective terms (mean over runs), NaN for null
};

// The best `top` evaluations of a store (all if top <= 0), opened read-only: feasible before infeasible, then by
// objective, then by id. InputError(path, "study", ...) when the file is not a study store.
std::vector<StudyRow> topEvaluations(const std::string& path, int top);
// A row as `gaittune study --json` (and the Python module's Study.top) lists it, rank 1 the best: rank,
// evaluation, stage, speed_m_s, objective, score, feasible, cut, params, terms (NaN as null).
nlohmann::ordered_json studyRowJson(const StudyRow& row, int rank);

class StudyStore {
 public:
  // Opens (creating if needed) the database. meta: key/values written on creation; an existing store whose
  // problem_hash or code_hash differs from meta's is refused (InputError): its points belong to another problem
  // or were computed by other code (a store without a code_hash, from a gaittune before 1.0, too). A damaged store is
  // refused as check() refuses it.
  StudyStore(const std::string& path, const std::map<std::string, std::string>& meta);
  ~StudyStore();
  StudyStore(const StudyStore&) = delete;
  StudyStore& operator=(const StudyStore&) = delete;

  static std::string key(const std::vector<double>& unit);  // bit-exact hex key

  // The stored evaluation at exactly this point, if any (marked cached).
  std::optional<Evaluation> find(int stage, const std::vector<double>& unit) const;
  // Commits one evaluation (a transaction); returns its id. Points already stored are not stored twice.
  long long add(int stage, double speed, const Evaluation& e, const std::vector<std::string>& paramNames,
                const std::vector<Scenario>& scenarios);
  // Deletes the evaluation at this point (a cut one about to be re-run in full); nothing if none is stored.
  void remove(int stage, const std::vector<double>& unit);
  long long count() const;
  std::string meta(const std::string& key) const;
  std::map<std::string, std::string> metaTable() const;            // the whole study table
  void setMeta(const std::string& key, const std::string& value);  // committed at once
  // The study table of an existing store, opened read-only (nothing written, no lock taken); {} if unreadable.
  static std::map<std::string, std::string> readMeta(const std::string& path);
  // Reads an existing store as a resumed tune will, opened read-only (nothing written, no lock taken), for the
  // checks that come before the lock, and returns its study table. InputError: a file that is not a study store,
  // or the row and column of a damaged one (a value that is not what tune writes there).
  static std::map<std::string, std::string> check(const std::string& path);

 private:
  std::string path_;  // for errors
  std::unique_ptr<SQLite::Database> db_;
  std::map<std::pair<int, std::string>, Evaluation> cache_;  // everything stored, loaded at open
};

}  // namespace gaittune::tune
