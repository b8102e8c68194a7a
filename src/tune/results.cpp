#include "gaittune/tune/results.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/io/strict_yaml.hpp"
#include "gaittune/sim/run_output.hpp"

namespace gaittune::tune {

namespace {
using json = nlohmann::ordered_json;

// YAML numbers: the shortest exact text (io/number_format.hpp); people's numbers: 4 significant digits.
std::string num(double v) { return io::yamlNumber(v); }
std::string sig(double v) { return io::significant(v); }
std::string quoted(const std::string& s) { return json(s).dump(); }  // JSON escapes are YAML double-quoted escapes

// A JSON value as block YAML at the given indentation (numbers exact, strings double-quoted).
void emit(std::ostringstream& o, const json& j, int indent) {
  const std::string pad(indent, ' ');
  for (const auto& [k, v] : j.items()) {
    o << pad << k << ":";
    if (v.is_object()) {
      o << "\n";
      emit(o, v, indent + 2);
    } else if (v.is_null()) {
      o << " null\n";
    } else if (v.is_boolean()) {
      o << (v.get<bool>() ? " true\n" : " false\n");
    } else if (v.is_number_integer()) {
      o << " " << v.dump() << "\n";
    } else if (v.is_number()) {
      o << " " << num(v.get<double>()) << "\n";
    } else {
      o << " " << quoted(v.get<std::string>()) << "\n";
    }
  }
}

json yamlToJson(const YAML::Node& n) {
  if (n.IsMap()) {
    json j = json::object();
    for (const auto& kv : n) j[kv.first.as<std::string>()] = yamlToJson(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    json j = json::array();
    for (const auto& x : n) j.push_back(yamlToJson(x));
    return j;
  }
  if (n.IsNull()) return nullptr;
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return s;  // a quoted scalar: a string
  if (s == "true") return true;
  if (s == "false") return false;
  if (s == "null" || s == "~") return nullptr;
  char* end = nullptr;
  const long long i = std::strtoll(s.c_str(), &end, 10);
  if (end && *end == 0 && !s.empty()) return i;
  const double d = std::strtod(s.c_str(), &end);
  if (end && *end == 0 && !s.empty()) return d;
  return s;
}

double metric(const json& s, const char* key) {
  return s.contains(key) && s[key].is_number() ? s[key].get<double>() : NAN;
}

std::string paramsYaml(const ControllerParams& p, int indent) {
  // Grouped like the parameter files, every parameter, exact.
  std::ostringstream o;
  const std::string pad(indent, ' ');
  std::string group;
  for (const auto& s : ControllerParams::specs()) {
    const std::string name = s.name;
    const std::string g = name.substr(0, name.find('.'));
    if (g != group) {
      o << pad << g << ":\n";
      group = g;
    }
    o << pad << "  " << name.substr(name.find('.') + 1) << ": " << p.yamlValue(s) << "\n";
  }
  return o.str();
}
}  // namespace

std::string stageDirName(const BestFile& b, int s) {
  if (b.stages.size() <= 1 && std::isnan(b.stages.at(s).speed)) return "best_replay";
  char buf[96];
  const BestStage& st = b.stages[s];
  if (st.onGrid)
    std::snprintf(buf, sizeof buf, "best_replay_%gmps_%gmps_%gradps", st.speed, st.lateral, st.yawRate);
  else
    std::snprintf(buf, sizeof buf, "best_replay_%gmps", st.speed);
  return buf;
}

bool isTimingKey(const std::string& k) {
  return k == "wall_s" || k == "real_time_factor" || k == "bullet_us_per_step" || k == "controller_us_per_step";
}

BestFile makeBest(const Problem& problem, const TuneSummary& summary, const std::string& version) {
  BestFile b;
  b.problemName = problem.name;
  b.problemFile = problem.file;
  b.problemText = problem.text;
  b.problemHash = problemHash(problem);
  b.projectVersion = version;
  b.controller = problem.controller;
  for (const auto& a : problem.optimizer.algorithms) b.algorithm += (b.algorithm.empty() ? "" : " > ") + a;
  b.created = io::utcNow();
  b.seed = problem.optimizer.seed;
  for (const StageResult& st : summary.stages) {
    if (!st.hasBest) continue;
    BestStage s;
    s.speed = st.speed;
    s.onGrid = st.onGrid;
    s.lateral = st.lateral;
    s.yawRate = st.yawRate;
    s.objective = st.best.objective;
    s.score = st.best.score;
    s.feasible = st.best.feasible;
    s.call = st.bestCall;
    s.calls = st.calls;
    for (const auto& t : problem.params) s.names.push_back(t.name);
    s.values = st.best.values;
    s.params = problem.paramsAt(s.values);
    s.terms = st.best.terms;
    s.runs = st.best.runs;
    b.stages.push_back(std::move(s));
  }
  return b;
}

std::string bestToYaml(const BestFile& b) {
  std::ostringstream o;
  o << "# gaittune tune result: the best parameters found, their metrics and provenance (src/tune/results.hpp).\n";
  o << "schema: " << b.schema << "\n";
  o << "problem: " << quoted(b.problemName) << "\n";
  o << "problem_file: " << quoted(b.problemFile) << "\n";
  o << "problem_hash: " << quoted(b.problemHash) << "\n";
  o << "project_version: " << quoted(b.projectVersion) << "\n";
  o << "seed: " << b.seed << "\n";
  o << "controller: " << quoted(b.controller) << "\n";
  o << "algorithm: " << quoted(b.algorithm) << "\n";
  o << "created_utc: " << quoted(b.created) << "\n";
  o << "stages:\n";
  for (const BestStage& s : b.stages) {
    o << "  - speed_m_s: " << (std::isnan(s.speed) ? std::string("null") : num(s.speed)) << "\n";
    if (s.onGrid) o << "    lateral_m_s: " << num(s.lateral) << "\n    yaw_rate_rad_s: " << num(s.yawRate) << "\n";
    o << "    objective: " << num(s.objective) << "\n";
    o << "    score: " << num(s.score) << "\n";
    o << "    feasible: " << (s.feasible ? "true" : "false") << "\n";
    o << "    call: " << s.call << "\n";
    o << "    calls: " << s.calls << "\n";
    o << "    tuned:\n";
    for (size_t i = 0; i < s.names.size(); ++i) o << "      " << s.names[i] << ": " << num(s.values[i]) << "\n";
    o << "    params:\n" << paramsYaml(s.params, 6);
    o << "    terms:\n";
    for (int k = 0; k < kTermCount; ++k) o << "      " << termName(k) << ": " << num(s.terms[k]) << "\n";
    o << "    runs:\n";
    for (const RunResult& r : s.runs) {
      o << "      - scenario: " << r.spec.scenario << "\n";
      o << "        seed: " << r.spec.seed << "\n";
      o << "        score: " << num(r.score) << "\n";
      o << "        terms:\n";
      for (int k = 0; k < kTermCount; ++k) o << "          " << termName(k) << ": " << num(r.terms[k]) << "\n";
      o << "        summary:\n";
      emit(o, r.summaryJson, 10);
    }
  }
  o << "problem_text: " << quoted(b.problemText) << "\n";
  return o.str();
}

BestFile loadBest(const std::string& path) {
  // UTF-8, no key twice, no alias bomb, YAML syntax: InputError naming the line or the field.
  const YAML::Node root = io::loadYamlFile(path);
  auto req = [&](const YAML::Node& n, const std::string& field) {
    if (!n) throw InputError(path, field, "present (a best.yaml written by gaittune tune)");
    return n;
  };
  // A number the tuner wrote is finite: NaN, an infinity or text in its place is a damaged or edited file.
  auto finite = [&](const YAML::Node& n, const std::string& field) {
    double v = NAN;
    try {
      v = req(n, field).as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(path, field,
                       "a number (got '" + (n.IsScalar() ? n.Scalar() : std::string("not a scalar")) + "')");
    }
    if (!std::isfinite(v)) throw InputError(path, field, "a finite number (got '" + n.Scalar() + "')");
    return v;
  };
  auto count = [&](const YAML::Node& n, const std::string& field, int lo) {
    int v = 0;
    try {
      v = req(n, field).as<int>();
    } catch (const YAML::Exception&) {
      throw InputError(path, field,
                       "a whole number (got '" + (n.IsScalar() ? n.Scalar() : std::string("not a scalar")) + "')");
    }
    if (v < lo) throw InputError(path, field, "at least " + std::to_string(lo) + " (got " + std::to_string(v) + ")");
    return v;
  };
  BestFile b;
  try {
    if (!root.IsMap()) throw InputError(path, "", "a best.yaml written by gaittune tune");
    b.schema = req(root["schema"], "schema").as<int>();
    if (b.schema != 1) throw InputError(path, "schema", "1 (got " + std::to_string(b.schema) + ")");
    b.problemName = req(root["problem"], "problem").as<std::string>();
    b.problemFile = req(root["problem_file"], "problem_file").as<std::string>();
    b.problemHash = req(root["problem_hash"], "problem_hash").as<std::string>();
    b.projectVersion = req(root["project_version"], "project_version").as<std::string>();
    b.seed = req(root["seed"], "seed").as<std::uint64_t>();
    b.controller = req(root["controller"], "controller").as<std::string>();
    if (b.controller != "osc-closed" && b.controller != "osc-open" && b.controller != "hip-torque")
      throw InputError(path, "controller", "osc-closed, osc-open or hip-torque (got '" + b.controller + "')");
    b.algorithm = root["algorithm"] ? root["algorithm"].as<std::string>() : "";
    b.created = root["created_utc"] ? root["created_utc"].as<std::string>() : "";
    b.problemText = req(root["problem_text"], "problem_text").as<std::string>();
    // The embedded problem is read again by replay, cycle and export: its text must be strict YAML too.
    try {
      io::checkYamlText(b.problemText, "problem_text");
    } catch (const InputError& e) {
      throw InputError(path, "problem_text", std::string("the problem's text as tune wrote it: ") + e.what());
    }
    const YAML::Node stages = req(root["stages"], "stages");
    if (!stages.IsSequence() || stages.size() == 0) throw InputError(path, "stages", "a non-empty list");
    for (size_t i = 0; i < stages.size(); ++i) {
      const YAML::Node n = stages[i];
      const std::string f = "stages[" + std::to_string(i) + "]";
      BestStage s;
      const YAML::Node sp = req(n["speed_m_s"], f + ".speed_m_s");
      s.speed = sp.IsNull() ? NAN : finite(sp, f + ".speed_m_s");
      if (n["lateral_m_s"] || n["yaw_rate_rad_s"]) {
        s.onGrid = true;
        s.lateral = finite(req(n["lateral_m_s"], f + ".lateral_m_s"), f + ".lateral_m_s");
        s.yawRate = finite(req(n["yaw_rate_rad_s"], f + ".yaw_rate_rad_s"), f + ".yaw_rate_rad_s");
      }
      s.objective = finite(n["objective"], f + ".objective");
      s.score = finite(n["score"], f + ".score");
      s.feasible = req(n["feasible"], f + ".feasible").as<bool>();
      s.calls = count(n["calls"], f + ".calls", 0);
      s.call = count(n["call"], f + ".call", 0);  // 1-based, 0 before the first
      if (s.call > s.calls)
        throw InputError(path, f + ".call",
                         "at most calls (" + std::to_string(s.calls) + "), got " + std::to_string(s.call));
      const YAML::Node tuned = req(n["tuned"], f + ".tuned");
      if (!tuned.IsMap()) throw InputError(path, f + ".tuned", "a map of parameter names to values");
      for (const auto& kv : tuned) {
        s.names.push_back(kv.first.as<std::string>());
        s.values.push_back(finite(kv.second, f + ".tuned." + s.names.back()));
      }
      YAML::Emitter em;
      em << req(n["params"], f + ".params");
      s.params = ControllerParams::fromYamlString(em.c_str(), path + " (" + f + ".params)");
      if (const YAML::Node t = n["terms"])
        for (int k = 0; k < kTermCount; ++k)
          if (t[termName(k)]) s.terms[k] = finite(t[termName(k)], f + ".terms." + termName(k));
      if (const YAML::Node runs = n["runs"])
        for (const auto& r : runs) {
          RunResult rr;
          rr.spec.scenario = r["scenario"].as<int>();
          rr.spec.seed = r["seed"].as<std::uint64_t>();
          rr.score = finite(r["score"], f + ".runs[" + std::to_string(s.runs.size()) + "].score");
          for (int k = 0; k < kTermCount; ++k)
            if (r["terms"][termName(k)]) rr.terms[k] = r["terms"][termName(k)].as<double>();
          rr.summaryJson = yamlToJson(r["summary"]);
          s.runs.push_back(std::move(rr));
        }
      b.stages.push_back(std::move(s));
    }
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("a best.yaml written by gaittune tune (") + e.what() + ")");
  }
  return b;
}

namespace {

// convergence.csv and .png: every call in order, the best so far per stage.
void writeConvergence(const Problem& problem, const TuneSummary& sum, const std::string& out) {
  // The speed column only for a gain schedule: without one every stage is the problem's own scenarios (which may
  // have several speeds), and a column of NaN tells nobody anything. Then each tuned parameter, by its name.
  const bool schedule = problem.schedule(), grid = !problem.envelope.empty();
  std::vector<std::string> header{"evaluation", "stage"};
  if (schedule) header.push_back("speed_m_s");
  if (grid) header.insert(header.end(), {"lateral_m_s", "yaw_rate_rad_s"});
  // start: which independent search made the call (only with optimizer.starts).
  const bool starts = problem.optimizer.starts > 1;
  if (starts) header.push_back("start");
  // cut: raced (the objective is the lower bound that proved the call worse than the search's current point).
  for (const char* c : {"call", "objective", "best_so_far", "feasible", "cached", "cut", "wall_s"}) header.push_back(c);
  for (const auto& t : problem.params) header.push_back(t.name);
  io::CsvWriter w(out + "/convergence.csv", header);
  int k = 0;
  std::vector<double> row;
  for (const StageResult& st : sum.stages)
    for (const CallRecord& c : st.log) {
      row = {static_cast<double>(++k), static_cast<double>(st.stage)};
      if (schedule) row.push_back(st.speed);
      if (grid) row.insert(row.end(), {st.lateral, st.yawRate});
      if (starts) row.push_back(c.start + 1);
      for (double v : {static_cast<double>(c.call), c.objective, c.bestSoFar, c.feasible ? 1.0 : 0.0,
                       c.cached ? 1.0 : 0.0, c.cut ? 1.0 : 0.0, c.wallSeconds})
        row.push_back(v);
      for (size_t i = 0; i < problem.params.size(); ++i) row.push_back(i < c.values.size() ? c.values[i] : NAN);
      w.row(row);
    }
  w.close();
  io::PlotPanel p;
  p.title = "convergence: " + problem.name;
  p.xlabel = "evaluation";
  p.ylabel = "objective (log)";
  p.logy = true;
  io::PlotSeries a, b;
  a.csvPath = b.csvPath = out + "/convergence.csv";
  a.xColumn = b.xColumn = "evaluation";
  a.yColumn = "objective", a.title = "objective", a.style = "points", a.extra = "pt 7 ps 0.5";
  b.yColumn = "best_so_far", b.title = "best so far", b.style = "steps", b.extra = "lw 2";
  p.series = {a, b};
  io::renderPlot(out + "/convergence.png", {p}, 900, 500);
}

// The best's replay: the first run of each stage recorded, with the gait plots; the score must reproduce. Returns a
// line per stage saying whether it did.
std::vector<std::string> replayBest(const Problem& problem, const BestFile& best, const std::string& out,
                                    const CycleScorer& cycle) {
  std::vector<std::string> replayNotes;
  for (size_t s = 0; s < best.stages.size(); ++s) {
    ReplayOptions ro;
    ro.stage = static_cast<int>(s);
    ro.outDir = out + "/" + stageDirName(best, static_cast<int>(s));
    ro.threads = 1;
    // Only the recorded run is re-simulated here (the whole stage was just simulated by the search).
    ro.overrides.duration = -1;
    const BestStage& bs = best.stages[s];
    const Evaluator ev(problem, static_cast<int>(s) < problem.stageCount() ? static_cast<int>(s) : 0, 1, cycle);
    sim::Trajectory traj;
    const RunResult r = ev.runOne(bs.params, ev.runs().at(0), &traj);
    io::ensureDirectory(ro.outDir);
    sim::writeTrajectoryCsv(ro.outDir + "/trajectory.csv", traj);
    json j;
    j["problem"] = problem.name;
    j["controller"] = problem.controller;
    j["scenario"] = ev.scenarios()[r.spec.scenario].name;
    j["perturb_seed"] = r.spec.seed;
    j["duration_s"] = r.context.duration;
    for (const auto& [k, v] : r.summaryJson.items()) j[k] = v;
    io::writeFileAtomic(ro.outDir + "/summary.json", j.dump(2) + "\n");
    sim::writeGaitPlots(ro.outDir, traj, r.context.commandedSpeed);
    const bool same = !bs.runs.empty() && r.score == bs.runs[0].score;
    replayNotes.push_back(ro.outDir + ": run 0 score " + (same ? sig(r.score) : io::shortest(r.score)) +
                          (same ? " (reproduced bit for bit)"
                                : " (DIFFERS from the search: " +
                                      (bs.runs.empty() ? std::string("?") : io::shortest(bs.runs[0].score)) + ")"));
  }

  return replayNotes;
}

// summary.md's opening: the problem, the search and what it spent.
void summaryHeader(std::ostringstream& m, const Problem& problem, const TuneSummary& sum, const BestFile& best) {
  m << "# Tuning " << problem.name << "\n\n";
  m << "- problem: `" << problem.file << "` (hash " << problemHash(problem) << "), controller `" << problem.controller
    << "`\n";
  m << "- algorithm: " << best.algorithm << ", budget " << problem.optimizer.maxEvaluations << " evaluations per stage"
    << (problem.straightBudget > 1 ? " (" + std::to_string(problem.stageBudget(0)) + " per straight point)" : "")
    << ", seed " << problem.optimizer.seed << ", restarts " << problem.optimizer.restarts << "\n";
  m << "- " << sum.calls << " calls: " << sum.simulated << " simulated, " << sum.cached
    << " from the study store; wall " << sig(sum.wallSeconds) << " s";
  if (sum.interrupted) m << "; **interrupted** (resume with `gaittune tune --resume`)";
  if (!sum.error.empty()) m << "; **stopped by an error**: " << sum.error;
  if (sum.timeLimited) m << "; cut by max_time_s";
  if (!sum.untunedSpeeds.empty()) {
    m << "\n- **not tuned**: " << sum.untunedText() << " (stop_at_infeasible: the climb ended at stage "
      << sum.stages.back().stage << ", infeasible)";
  }
  int cut = 0;
  for (const StageResult& st : sum.stages) cut += st.cut;
  if (cut > 0)
    m << "\n- " << cut
      << " calls raced: stopped once the cycle score and the first runs proved the call worse than the "
      << "search's current point (optimizer.race; their objective in convergence.csv is that lower bound, cut = 1)";
  m << "\n- runs per evaluation: ";
  int runs = 0;
  for (const auto& sc : problem.scenarios) runs += static_cast<int>(sc.seeds.size());
  m << runs << " (" << problem.scenarios.size() << " scenarios x their perturbation seeds), aggregation "
    << (problem.aggregation == Aggregation::Mean ? "mean" : "worst") << "\n\n";
}

// Which of the independent searches won, and how far each got from its own first point.
void startsTable(std::ostringstream& m, const Problem& problem, const StageResult& st) {
  m << "\n| search | calls | first objective | best objective | feasible | at stage call "
       "|\n|---|---|---|---|---|---|\n";
  for (int k = 0; k < problem.optimizer.starts; ++k) {
    const CallRecord* first = nullptr;
    const CallRecord* best = nullptr;
    int calls = 0;
    for (const CallRecord& c : st.log) {
      if (c.start != k) continue;
      ++calls;
      if (!first) first = &c;
      if (!best || better(c, *best)) best = &c;
    }
    m << "| " << k + 1 << " | " << calls << " | " << (first ? sig(first->objective) : "-") << " | "
      << (best ? sig(best->objective) : "-") << " | " << (best ? (best->feasible ? "yes" : "no") : "-") << " | "
      << (best ? std::to_string(best->call) : "-") << " |\n";
  }
}

// One stage of summary.md: the initial point against the best, per term, per run and per parameter.
void stageSection(std::ostringstream& m, const Problem& problem, const StageResult& st, const CycleScorer& cycle) {
  m << "## Stage " << st.stage;
  if (std::isfinite(st.speed)) m << ": " << stageCommandText(st);
  m << "\n\n";
  for (const auto& a : st.algorithmResults) m << "- " << a << "\n";
  if (problem.optimizer.starts > 1) startsTable(m, problem, st);
  if (!st.hasBest) {
    m << "\nno evaluation finished\n\n";
    return;
  }
  m << "\n| | initial | best (call " << st.bestCall << " of " << st.calls << ") |\n|---|---|---|\n";
  m << "| objective | " << sig(st.initial.objective) << " | " << sig(st.best.objective) << " |\n";
  m << "| feasible (no run fell) | " << (st.initial.feasible ? "yes" : "no") << " | "
    << (st.best.feasible ? "yes" : "no") << " |\n";
  for (int k = 0; k < kTermCount; ++k)
    if (termWeight(problem.weights, k) != 0)
      m << "| term " << termName(k) << " (weight " << sig(termWeight(problem.weights, k)) << ") | "
        << sig(st.initial.terms[k]) << " | " << sig(st.best.terms[k]) << " |\n";
  m << "\nPer run (scenario / seed): survived s, steps, mean v_x m/s, stance roll / pitch error RMS deg, TOF height "
       "m\n\n";
  m << "| run | initial | best |\n|---|---|---|\n";
  auto cell = [](const RunResult& r) {
    const json& s = r.summaryJson;
    return sig(metric(s, "survived_s")) + (s.value("fell", false) ? " (fell)" : "") + ", " +
           std::to_string(static_cast<int>(metric(s, "steps"))) + ", " + sig(metric(s, "mean_speed_x")) + ", " +
           sig(metric(s, "stance_roll_err_rms_deg")) + " / " + sig(metric(s, "stance_pitch_err_rms_deg")) + ", " +
           sig(metric(s, "tof_height_mean_m"));
  };
  const Evaluator ev(problem, st.stage, 1, cycle);
  for (size_t r = 0; r < st.best.runs.size(); ++r) {
    const RunSpec& sp = st.best.runs[r].spec;
    m << "| " << ev.scenarios()[sp.scenario].name << " / " << sp.seed << " | "
      << (r < st.initial.runs.size() ? cell(st.initial.runs[r]) : "") << " | " << cell(st.best.runs[r]) << " |\n";
  }
  m << "\n| parameter | unit | initial | best | bounds | scale |\n|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < problem.params.size(); ++i) {
    const TunedParam& t = problem.params[i];
    m << "| " << t.name << " | " << ControllerParams::spec(t.name).unit << " | " << sig(st.initialValues[i]) << " | "
      << sig(st.best.values[i]) << " | [" << sig(t.lo) << ", " << sig(t.hi) << "] | "
      << (t.scale == Scale::Log ? "log" : "linear") << " |\n";
  }
  m << "\n";
}

}  // namespace

void writeTuneOutputs(const Problem& problem, const TuneSummary& sum, const BestFile& best, const std::string& out,
                      const CycleScorer& cycle) {
  io::ensureDirectory(out);
  if (!best.stages.empty()) io::writeFileAtomic(out + "/best.yaml", bestToYaml(best));
  writeConvergence(problem, sum, out);
  const std::vector<std::string> replayNotes = replayBest(problem, best, out, cycle);
  std::ostringstream m;
  summaryHeader(m, problem, sum, best);
  for (const StageResult& st : sum.stages) stageSection(m, problem, st, cycle);
  m << "## Replay of the best\n\n";
  for (const auto& n : replayNotes) m << "- " << n << "\n";
  m << "\nFiles: best.yaml, convergence.csv/.png, study.sqlite, best_replay*/ (trajectory.csv, summary.json, gait.png, "
       "fig9.png, fig11.png).\n";
  io::writeFileAtomic(out + "/summary.md", m.str());
}

int chooseStage(const BestFile& best, int stage, double speed, const std::string& path) {
  if (stage < 0) {
    stage = 0;
    if (!std::isnan(speed))
      for (size_t s = 1; s < best.stages.size(); ++s)
        if (std::abs(best.stages[s].speed - speed) < std::abs(best.stages[stage].speed - speed))
          stage = static_cast<int>(s);
  }
  if (stage >= static_cast<int>(best.stages.size()))
    throw InputError(
        path, "stages",
        "a stage " + std::to_string(stage) + " (--stage; this file has " + std::to_string(best.stages.size()) + ")");
  return stage;
}

ReplayResult replayBest(const BestFile& best, const Problem& problem, const std::string& bestPath,
                        const ReplayOptions& o) {
  ReplayResult res;
  const int stage = chooseStage(best, o.stage, o.overrides.speed, bestPath);
  res.stage = stage;
  const BestStage& bs = best.stages[stage];
  res.storedObjective = bs.objective;
  const Evaluator ev(problem, stage < problem.stageCount() ? stage : 0, o.threads, o.cycle);
  if (o.run < 0 || o.run >= static_cast<int>(ev.runs().size()))
    throw InputError("", "--run", "a run index in [0, " + std::to_string(ev.runs().size() - 1) + "]");
  RunOverrides ov = o.overrides;
  // A speed equal to the stage's own is no override.
  if (!std::isnan(ov.speed) && ov.speed == ev.scenarios()[ev.runs()[o.run].scenario].speed) ov.speed = NAN;
  const bool overridden = ov.duration > 0 || !std::isnan(ov.speed) || ov.seed >= 0 || ov.commands;
  std::ostringstream rep;
  if (!overridden) {
    // Reproduce: every run of the stage, the objective compared bit for bit, each metric compared.
    const Evaluation e = ev.evaluateParams(bs.params);
    res.checked = true;
    res.objective = e.objective;
    if (e.runs.size() != bs.runs.size()) res.mismatches.push_back("number of runs differs");
    for (size_t r = 0; r < std::min(e.runs.size(), bs.runs.size()); ++r)
      for (const auto& [k, v] : bs.runs[r].summaryJson.items()) {
        if (isTimingKey(k)) continue;
        const json now = e.runs[r].summaryJson.contains(k) ? e.runs[r].summaryJson[k] : json();
        const bool same = (v.is_number() && now.is_number()) ? v.get<double>() == now.get<double>() : v == now;
        if (!same)
          res.mismatches.push_back("run " + std::to_string(r) + " " + k + ": stored " + v.dump() + ", now " +
                                   now.dump());
      }
    res.reproduced = e.objective == bs.objective && res.mismatches.empty();
    // Equal: 4 digits say enough; different: both exact, so the reader sees where they part.
    rep << "replay: stage " << stage << ", " << e.runs.size() << " runs, objective "
        << (res.reproduced ? sig(e.objective) + " = stored (bit for bit)"
                           : io::shortest(e.objective) + " != stored " + io::shortest(bs.objective));
    for (const auto& mm : res.mismatches) rep << "\n  mismatch: " << mm;
  }
  sim::Trajectory traj;
  res.recorded = ev.runOne(bs.params, ev.runs()[o.run], &traj, ov);
  const json& s = res.recorded.summaryJson;
  if (!o.outDir.empty()) {
    io::ensureDirectory(o.outDir);
    sim::writeTrajectoryCsv(o.outDir + "/trajectory.csv", traj);
    json j;
    j["best"] = bestPath;
    j["problem"] = problem.name;
    j["controller"] = problem.controller;
    j["stage"] = stage;
    j["scenario"] = ev.scenarios()[res.recorded.spec.scenario].name;
    j["perturb_seed"] = res.recorded.spec.seed;
    j["duration_s"] = res.recorded.context.duration;
    j["objective_stored"] = bs.objective;
    if (res.checked) {
      j["objective_replayed"] = res.objective;
      j["reproduced"] = res.reproduced;
    }
    j["run_score"] = res.recorded.score;
    for (const auto& [k, v] : s.items()) j[k] = v;
    io::writeFileAtomic(o.outDir + "/summary.json", j.dump(2) + "\n");
    if (o.plots) sim::writeGaitPlots(o.outDir, traj, res.recorded.context.commandedSpeed);
    if (o.plots && ov.commands) sim::writeCoursePlots(o.outDir, traj);
  }
  if (res.checked) rep << "\n";
  rep << "replay run: scenario " << ev.scenarios()[res.recorded.spec.scenario].name << ", seed "
      << res.recorded.spec.seed << ", " << sig(res.recorded.context.duration) << " s at "
      << sig(res.recorded.context.commandedSpeed) << " m/s: survived " << sig(metric(s, "survived_s")) << " s"
      << (s.value("fell", false) ? " (fell: " + s.value("fall_reason", std::string()) + ")" : "") << ", mean v_x "
      << sig(metric(s, "mean_speed_x")) << " m/s, roll/pitch err RMS " << sig(metric(s, "stance_roll_err_rms_deg"))
      << "/" << sig(metric(s, "stance_pitch_err_rms_deg")) << " deg, steps " << static_cast<int>(metric(s, "steps"));
  res.report = rep.str();
  return res;
}

}  // namespace gaittune::tune
