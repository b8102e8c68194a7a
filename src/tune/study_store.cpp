#include "gaittune/tune/study_store.hpp"

#include <SQLiteCpp/SQLiteCpp.h>
#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"

namespace gaittune::tune {

namespace {
using json = nlohmann::ordered_json;

std::vector<double> decodeKey(const std::string& k) {
  std::vector<double> x(k.size() / 16);
  for (size_t i = 0; i < x.size(); ++i) {
    const std::uint64_t bits = std::stoull(k.substr(16 * i, 16), nullptr, 16);
    std::memcpy(&x[i], &bits, sizeof bits);
  }
  return x;
}

// One row's columns read as gaittune tune writes them. A damaged store (a value edited by hand, a row rewritten by
// another tool) is named by row and column and refused; before, an objective of 'abc' was read as 0 (a resumed
// search then took that point for the best) and a broken JSON column ended in the parser's message alone.
class RowReader {
 public:
  RowReader(const std::string& path, std::string row) : path_(path), row_(std::move(row)) {}
  double number(const SQLite::Column& c) const {
    if (!c.isInteger() && !c.isFloat()) damaged(c, "a number");
    return c.getDouble();
  }
  long long integer(const SQLite::Column& c) const {
    if (!c.isInteger()) damaged(c, "a whole number");
    return c.getInt64();
  }
  json object(const SQLite::Column& c) const {
    if (c.isText()) {
      json j = json::parse(c.getString(), nullptr, false);
      if (j.is_object()) return j;
    }
    damaged(c, "a JSON object");
  }
  // x_key: 16 hex digits per parameter, each the bits of a finite double.
  std::vector<double> unitKey(const SQLite::Column& c) const {
    const std::string k = c.isText() ? c.getString() : std::string();
    const bool hex = k.find_first_not_of("0123456789abcdef") == std::string::npos;
    if (!c.isText() || k.empty() || k.size() % 16 != 0 || !hex) damaged(c, "16 hex digits per parameter");
    std::vector<double> x = decodeKey(k);
    for (double v : x)
      if (!std::isfinite(v)) damaged(c, "16 hex digits per parameter, each a finite number");
    return x;
  }
  [[noreturn]] void damaged(const SQLite::Column& c, const std::string& expected) const {
    std::string got = c.isNull() ? std::string("NULL") : c.getString();
    if (got.size() > 40) got = got.substr(0, 40) + "...";
    throw InputError(path_, row_ + ", column " + c.getName(),
                     expected + ", as gaittune tune writes it (got '" + got + "'): the store is damaged");
  }

 private:
  const std::string& path_;
  std::string row_;
};

json termsJson(const Terms& t) {
  json j = json::object();
  for (int k = 0; k < kTermCount; ++k) j[termName(k)] = t[k];
  return j;
}
Terms termsFrom(const json& j) {
  Terms t{};
  for (int k = 0; k < kTermCount; ++k)
    t[k] = j.contains(termName(k)) && j[termName(k)].is_number() ? j[termName(k)].get<double>() : 0.0;
  return t;
}

void bindNullable(SQLite::Statement& s, int i, double v) {
  if (std::isfinite(v))
    s.bind(i, v);
  else
    s.bind(i);
}
}  // namespace

std::string StudyStore::key(const std::vector<double>& unit) {
  std::string k;
  char b[17];
  for (double v : unit) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(bits));
    k += b;
  }
  return k;
}

// How long a connection waits for another's lock before SQLITE_BUSY: a reader (`gaittune study`, sqlite3's shell)
// holds the store's locks for milliseconds, and the first open after a crash recovers the WAL under an exclusive
// lock; without a wait either one makes the other fail with "database is locked" (seen with kill -9 and a reader).
constexpr int kBusyTimeoutMs = 30000;

namespace {
// A store opened only to be read, leaving its folder as it was. SQLite in WAL mode creates -wal and -shm files
// even for a read-only connection and a reader cannot remove them; without a -wal file every committed page is in
// the main file (tune's last connection checkpointed it), so it is opened immutable: no locks, no side files.
// With a -wal (a tune running, or one killed) it is read the ordinary way, which sees the WAL's commits.
std::unique_ptr<SQLite::Database> openForReading(const std::string& path) {
  if (std::filesystem::exists(path + "-wal"))
    return std::make_unique<SQLite::Database>(path, SQLite::OPEN_READONLY, kBusyTimeoutMs);
  std::string uri = "file:";
  for (char c : std::filesystem::absolute(path).string()) {
    if (c == '%' || c == '?' || c == '#') {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", static_cast<unsigned char>(c));
      uri += b;
    } else {
      uri += c;
    }
  }
  return std::make_unique<SQLite::Database>(uri + "?immutable=1", SQLite::OPEN_READONLY | SQLite::OPEN_URI);
}

std::map<std::string, std::string> studyTable(SQLite::Database& db) {
  std::map<std::string, std::string> meta;
  SQLite::Statement q(db, "SELECT key, value FROM study");
  while (q.executeStep()) meta[q.getColumn(0).getString()] = q.getColumn(1).getString();
  return meta;
}

// Everything stored, for the exact-point lookups of a resumed run; every column checked (RowReader).
std::map<std::pair<int, std::string>, Evaluation> loadEvaluations(SQLite::Database& db, const std::string& path) {
  std::map<std::pair<int, std::string>, Evaluation> cache;
  SQLite::Statement q(
      db, "SELECT id, stage, x_key, params, objective, score, feasible, terms, wall_s, cut FROM evaluations");
  SQLite::Statement qr(
      db, "SELECT run, scenario_index, seed, score, terms, summary FROM runs WHERE evaluation = ? ORDER BY run");
  while (q.executeStep()) {
    const int64_t id = q.getColumn(0).getInt64();
    const RowReader row(path, "evaluations row " + std::to_string(id));
    Evaluation e;
    const int stage = static_cast<int>(row.integer(q.getColumn(1)));
    e.unit = row.unitKey(q.getColumn(2));
    const json params = row.object(q.getColumn(3));
    for (const auto& [name, v] : params.items()) {
      if (!v.is_number()) row.damaged(q.getColumn(3), "a JSON object of numbers");
      e.values.push_back(v.get<double>());
    }
    if (e.values.size() != e.unit.size()) row.damaged(q.getColumn(3), "one value per parameter of x_key");
    e.objective = row.number(q.getColumn(4));
    e.score = row.number(q.getColumn(5));
    e.feasible = row.integer(q.getColumn(6)) != 0;
    e.terms = termsFrom(row.object(q.getColumn(7)));
    e.wallSeconds = row.number(q.getColumn(8));
    e.cut = row.integer(q.getColumn(9)) != 0;
    e.cached = true;
    qr.bind(1, id);
    while (qr.executeStep()) {
      const RowReader run(path, "runs row (evaluation " + std::to_string(id) + ", run " +
                                    std::to_string(qr.getColumn(0).getInt64()) + ")");
      RunResult r;
      r.spec.scenario = static_cast<int>(run.integer(qr.getColumn(1)));
      r.spec.seed = static_cast<std::uint64_t>(run.integer(qr.getColumn(2)));
      r.score = run.number(qr.getColumn(3));
      r.terms = termsFrom(run.object(qr.getColumn(4)));
      r.summaryJson = run.object(qr.getColumn(5));
      e.runs.push_back(std::move(r));
    }
    qr.reset();
    cache[{stage, q.getColumn(2).getString()}] = std::move(e);
  }
  return cache;
}

// A file SQLite finds damaged, or no database at all, is bad input (exit 2); anything else (a full disk, an I/O
// error) is not.
[[noreturn]] void throwStoreError(const std::string& path, const SQLite::Exception& e) {
  const int code = e.getErrorCode() & 0xff;
  if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB)
    throw InputError(path, "study", std::string("a study store written by gaittune tune (") + e.what() + ")");
  throw std::runtime_error("the study store " + path + ": " + e.what());
}
}  // namespace

StudyStore::StudyStore(const std::string& path, const std::map<std::string, std::string>& meta) try : path_(path) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  db_ = std::make_unique<SQLite::Database>(path, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE, kBusyTimeoutMs);
  db_->exec("PRAGMA journal_mode=WAL");
  db_->exec("PRAGMA synchronous=FULL");  // a commit is on disk before the next evaluation begins
  db_->exec("PRAGMA foreign_keys=ON");
  db_->exec(
      "CREATE TABLE IF NOT EXISTS study(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE IF NOT EXISTS evaluations(id INTEGER PRIMARY KEY, stage INTEGER NOT NULL, speed_m_s REAL,"
      " x_key TEXT NOT NULL, x_unit TEXT NOT NULL, params TEXT NOT NULL, objective REAL NOT NULL, score REAL NOT NULL,"
      " feasible INTEGER NOT NULL, terms TEXT NOT NULL, wall_s REAL NOT NULL, finished_utc TEXT NOT NULL,"
      " cut INTEGER NOT NULL DEFAULT 0, UNIQUE(stage, x_key));"
      "CREATE TABLE IF NOT EXISTS runs(evaluation INTEGER NOT NULL REFERENCES evaluations(id), run INTEGER NOT NULL,"
      " scenario_index INTEGER NOT NULL, scenario TEXT NOT NULL, seed INTEGER NOT NULL, fell INTEGER NOT NULL,"
      " fall_reason TEXT NOT NULL, score REAL NOT NULL, terms TEXT NOT NULL, summary TEXT NOT NULL,"
      " PRIMARY KEY(evaluation, run));"
      "CREATE TABLE IF NOT EXISTS metrics(evaluation INTEGER NOT NULL REFERENCES evaluations(id), run INTEGER NOT NULL,"
      " name TEXT NOT NULL, value REAL, PRIMARY KEY(evaluation, run, name));");
  // Meta: written once; a store of another problem, or made by other code (or by a gaittune before 1.0, which
  // recorded no code hash), is refused.
  const std::string stored = this->meta("problem_hash");
  for (const char* guarded : {"problem_hash", "code_hash"}) {
    const auto it = meta.find(guarded);
    const std::string was = this->meta(guarded);
    if (stored.empty() || it == meta.end() || it->second.empty() || was == it->second) continue;
    throw InputError(path, guarded,
                     std::string(guarded) == "problem_hash"
                         ? "a study of the same problem (the store has " + was +
                               ", the problem file with its robot and base_params files now hashes to " + it->second +
                               "; --fresh moves it aside and starts a new study)"
                         : "a study made by this build's code (the store has " +
                               (was.empty() ? std::string("none: a gaittune before 1.0 made it") : was) +
                               ", this build is " + it->second +
                               ": its evaluations may differ now; --fresh moves it aside and starts a new study)");
  }
  if (stored.empty()) {
    SQLite::Transaction tr(*db_);
    SQLite::Statement ins(*db_, "INSERT OR REPLACE INTO study(key, value) VALUES(?, ?)");
    for (const auto& [k, v] : meta) {
      ins.bind(1, k);
      ins.bind(2, v);
      ins.exec();
      ins.reset();
    }
    ins.bind(1, std::string("schema_version"));
    ins.bind(2, std::string("1"));
    ins.exec();
    ins.reset();
    ins.bind(1, std::string("created_utc"));
    ins.bind(2, io::utcNow());
    ins.exec();
    tr.commit();
  }
  cache_ = loadEvaluations(*db_, path);
} catch (const SQLite::Exception& e) {
  throwStoreError(path, e);
}

StudyStore::~StudyStore() = default;

std::map<std::string, std::string> StudyStore::check(const std::string& path) try {
  const auto db = openForReading(path);
  std::map<std::string, std::string> meta = studyTable(*db);
  loadEvaluations(*db, path);
  return meta;
} catch (const SQLite::Exception& e) {
  throwStoreError(path, e);
}

namespace {

// Tries the lock on an open descriptor: true if taken, false if another process holds it.
bool tryLock(int fd, const std::string& path) {
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return true;
  const int err = errno;
  if (err != EWOULDBLOCK) throw std::runtime_error("cannot lock " + path + ": " + std::strerror(err));
  return false;
}

[[noreturn]] void inUse(int fd, const std::string& storePath, const std::string& path) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  ::close(fd);
  std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string();
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  throw InputError(storePath, "--out",
                   "a study no other tune is using (it is in use: another gaittune tune" +
                       (pid.empty() ? "" : " (pid " + pid + ")") + " holds " + path +
                       "; wait for it to finish, or use another --out)");
}

}  // namespace

StudyLock::StudyLock(const std::string& storePath) {
  const std::string path = lockPath(storePath);
  io::ensureDirectory(std::filesystem::path(path).parent_path().string());
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open the study lock " + path + ": " + std::strerror(errno));
  if (!tryLock(fd_, path)) {
    const int fd = fd_;
    fd_ = -1;
    inUse(fd, storePath, path);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t w = ::pwrite(fd_, pid.data(), pid.size(), 0);
  }
}

void StudyLock::refuseIfInUse(const std::string& storePath) {
  const std::string path = lockPath(storePath);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;  // no lock file: nobody has ever tuned here
  if (!tryLock(fd, path)) inUse(fd, storePath, path);
  ::close(fd);  // it was free (closing releases the probe's lock)
}

StudyLock::~StudyLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

std::map<std::string, std::string> StudyStore::metaTable() const { return studyTable(*db_); }

std::string StudyStore::meta(const std::string& k) const {
  SQLite::Statement q(*db_, "SELECT value FROM study WHERE key = ?");
  q.bind(1, k);
  return q.executeStep() ? q.getColumn(0).getString() : std::string();
}

void StudyStore::setMeta(const std::string& k, const std::string& v) {
  SQLite::Statement ins(*db_, "INSERT OR REPLACE INTO study(key, value) VALUES(?, ?)");
  ins.bind(1, k);
  ins.bind(2, v);
  ins.exec();
}

std::map<std::string, std::string> StudyStore::readMeta(const std::string& path) {
  try {
    return studyTable(*openForReading(path));
  } catch (const std::exception&) {
    return {};  // not a store (the tuner's own open, or check(), reports that)
  }
}

std::vector<StudyRow> topEvaluations(const std::string& path, int top) {
  std::vector<StudyRow> rows;
  try {
    const auto dbp = openForReading(path);
    SQLite::Database& db = *dbp;
    // The same order as the tuner's "better": a feasible point beats any infeasible one.
    SQLite::Statement q(db, std::string("SELECT id, stage, speed_m_s, objective, score, feasible, params, terms, cut") +
                                " FROM evaluations ORDER BY feasible DESC, objective ASC, id ASC" +
                                std::string(top > 0 ? " LIMIT " + std::to_string(top) : ""));
    while (q.executeStep()) {
      StudyRow r;
      r.id = q.getColumn(0).getInt64();
      const RowReader row(path, "evaluations row " + std::to_string(r.id));
      r.stage = static_cast<int>(row.integer(q.getColumn(1)));
      r.speed = q.getColumn(2).isNull() ? NAN : row.number(q.getColumn(2));
      r.objective = row.number(q.getColumn(3));
      r.score = row.number(q.getColumn(4));
      r.feasible = row.integer(q.getColumn(5)) != 0;
      r.cut = row.integer(q.getColumn(8)) != 0;
      // Parsed into named values first: items() of a temporary would outlive it.
      const json params = row.object(q.getColumn(6)), terms = row.object(q.getColumn(7));
      for (const auto& [k, v] : params.items()) r.params.emplace_back(k, v.is_number() ? v.get<double>() : NAN);
      for (const auto& [k, v] : terms.items()) r.terms.emplace_back(k, v.is_number() ? v.get<double>() : NAN);
      rows.push_back(std::move(r));
    }
  } catch (const SQLite::Exception& e) {
    throw InputError(path, "study", std::string("a study store written by gaittune tune (") + e.what() + ")");
  } catch (const json::exception& e) {
    throw InputError(path, "evaluations", std::string("the JSON columns gaittune tune writes (") + e.what() + ")");
  }
  return rows;
}

nlohmann::ordered_json studyRowJson(const StudyRow& r, int rank) {
  nlohmann::ordered_json e;
  e["rank"] = rank;
  e["evaluation"] = r.id;
  e["stage"] = r.stage;
  e["speed_m_s"] = std::isfinite(r.speed) ? nlohmann::ordered_json(r.speed) : nlohmann::ordered_json(nullptr);
  e["objective"] = r.objective;
  e["score"] = r.score;
  e["feasible"] = r.feasible;
  e["cut"] = r.cut;  // raced: objective is a lower bound
  for (const auto& [n, v] : r.params) e["params"][n] = v;
  for (const auto& [n, v] : r.terms)
    e["terms"][n] = std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  return e;
}

long long StudyStore::count() const { return static_cast<long long>(cache_.size()); }

std::optional<Evaluation> StudyStore::find(int stage, const std::vector<double>& unit) const {
  const auto it = cache_.find({stage, key(unit)});
  if (it == cache_.end()) return std::nullopt;
  return it->second;
}

long long StudyStore::add(int stage, double speed, const Evaluation& e, const std::vector<std::string>& names,
                          const std::vector<Scenario>& scenarios) try {
  const std::string k = key(e.unit);
  if (cache_.count({stage, k})) return -1;
  json params = json::object(), unit = json::array();
  for (size_t i = 0; i < e.values.size(); ++i) params[names.at(i)] = e.values[i];
  for (double u : e.unit) unit.push_back(u);
  SQLite::Transaction tr(*db_);
  SQLite::Statement ins(*db_,
                        "INSERT INTO evaluations(stage, speed_m_s, x_key, x_unit, params, objective, score, feasible,"
                        " terms, wall_s, finished_utc, cut) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  ins.bind(1, stage);
  bindNullable(ins, 2, speed);
  ins.bind(3, k);
  ins.bind(4, unit.dump());
  ins.bind(5, params.dump());
  ins.bind(6, e.objective);
  ins.bind(7, e.score);
  ins.bind(8, e.feasible ? 1 : 0);
  ins.bind(9, termsJson(e.terms).dump());
  ins.bind(10, e.wallSeconds);
  ins.bind(11, io::utcNow());
  ins.bind(12, e.cut ? 1 : 0);
  ins.exec();
  const int64_t id = db_->getLastInsertRowid();
  SQLite::Statement run(*db_,
                        "INSERT INTO runs(evaluation, run, scenario_index, scenario, seed, fell, fall_reason, score,"
                        " terms, summary) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  SQLite::Statement met(*db_, "INSERT INTO metrics(evaluation, run, name, value) VALUES(?, ?, ?, ?)");
  auto metric = [&](int r, const std::string& name, double v) {
    met.bind(1, id);
    met.bind(2, r);
    met.bind(3, name);
    bindNullable(met, 4, v);
    met.exec();
    met.reset();
  };
  for (size_t r = 0; r < e.runs.size(); ++r) {
    const RunResult& x = e.runs[r];
    run.bind(1, id);
    run.bind(2, static_cast<int>(r));
    run.bind(3, x.spec.scenario);
    run.bind(4, scenarios.at(x.spec.scenario).name);
    run.bind(5, static_cast<int64_t>(x.spec.seed));
    run.bind(6, x.fell() ? 1 : 0);
    run.bind(7, x.summaryJson.value("fall_reason", std::string()));
    run.bind(8, x.score);
    run.bind(9, termsJson(x.terms).dump());
    run.bind(10, x.summaryJson.dump());
    run.exec();
    run.reset();
    for (const auto& [name, v] : x.summaryJson.items()) {
      if (v.is_number())
        metric(static_cast<int>(r), name, v.get<double>());
      else if (v.is_boolean())
        metric(static_cast<int>(r), name, v.get<bool>() ? 1 : 0);
      else if (v.is_null())
        metric(static_cast<int>(r), name, NAN);
    }
    for (int t = 0; t < kTermCount; ++t) metric(static_cast<int>(r), std::string("term.") + termName(t), x.terms[t]);
    metric(static_cast<int>(r), "score", x.score);
  }
  metric(-1, "objective", e.objective);
  metric(-1, "score", e.score);
  metric(-1, "feasible", e.feasible ? 1 : 0);
  metric(-1, "cut", e.cut ? 1 : 0);
  for (int t = 0; t < kTermCount; ++t) metric(-1, std::string("term.") + termName(t), e.terms[t]);
  tr.commit();
  Evaluation c = e;
  c.cached = true;
  cache_[{stage, k}] = std::move(c);
  return id;
} catch (const SQLite::Exception& x) {
  throw std::runtime_error("the study store " + path_ + ": " + x.what());
}

void StudyStore::remove(int stage, const std::vector<double>& unit) try {
  const std::string k = key(unit);
  SQLite::Transaction tr(*db_);
  SQLite::Statement id(*db_, "SELECT id FROM evaluations WHERE stage = ? AND x_key = ?");
  id.bind(1, stage);
  id.bind(2, k);
  while (id.executeStep()) {
    const int64_t e = id.getColumn(0).getInt64();
    for (const char* sql : {"DELETE FROM metrics WHERE evaluation = ?", "DELETE FROM runs WHERE evaluation = ?",
                            "DELETE FROM evaluations WHERE id = ?"}) {
      SQLite::Statement d(*db_, sql);
      d.bind(1, e);
      d.exec();
    }
  }
  tr.commit();
  cache_.erase({stage, k});
} catch (const SQLite::Exception& x) {
  throw std::runtime_error("the study store " + path_ + ": " + x.what());
}

}  // namespace gaittune::tune
