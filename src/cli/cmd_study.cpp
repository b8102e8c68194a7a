// gaittune study: the top evaluations of a tuning study (<out>/study.sqlite) with their parameters, as a table for
// people (4 significant digits), or exact as JSON / CSV for tools, without writing any SQL.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/tune/study_store.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string study;
  int top = 10;
  bool json = false, csv = false;
};

// A Markdown table, every column as wide as its widest cell (readable in a terminal too).
std::string table(const std::vector<std::vector<std::string>>& cells) {
  std::vector<size_t> w;
  for (const auto& r : cells)
    for (size_t i = 0; i < r.size(); ++i) {
      if (w.size() <= i) w.push_back(0);
      w[i] = std::max(w[i], r[i].size());
    }
  std::ostringstream o;
  for (size_t k = 0; k < cells.size(); ++k) {
    o << "|";
    for (size_t i = 0; i < cells[k].size(); ++i)
      o << " " << cells[k][i] << std::string(w[i] - cells[k][i].size(), ' ') << " |";
    o << "\n";
    if (k == 0) {
      o << "|";
      for (size_t i = 0; i < w.size(); ++i) o << std::string(w[i] + 2, '-') << "|";
      o << "\n";
    }
  }
  return o.str();
}

int run(const Options& o) {
  namespace fs = std::filesystem;
  if (o.top < 1) throw InputError("", "--top", "at least 1 evaluation (got " + std::to_string(o.top) + ")");
  if (o.json && o.csv) throw InputError("", "--csv", "either --json or --csv, not both");
  // The folder tune wrote, or the store itself.
  std::error_code ec;
  const std::string store = fs::is_directory(o.study, ec) ? (fs::path(o.study) / "study.sqlite").string() : o.study;
  requireInputFile(store, "study", "a tune output folder with its study.sqlite (gaittune tune writes one)");
  const auto meta = tune::StudyStore::readMeta(store);
  if (meta.empty()) throw InputError(store, "study", "a study store written by gaittune tune");
  const std::vector<tune::StudyRow> rows = tune::topEvaluations(store, o.top);
  bool schedule = false;
  for (const auto& r : rows) schedule |= std::isfinite(r.speed);

  if (o.json) {
    nlohmann::ordered_json j;
    j["study"] = store;
    j["problem"] = meta.count("problem_name") ? meta.at("problem_name") : "";
    j["evaluations"] = nlohmann::ordered_json::array();
    for (size_t k = 0; k < rows.size(); ++k)
      j["evaluations"].push_back(tune::studyRowJson(rows[k], static_cast<int>(k) + 1));
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  if (o.csv) {
    std::cout << "rank,evaluation,stage" << (schedule ? ",speed_m_s" : "") << ",objective,score,feasible,cut";
    if (!rows.empty())
      for (const auto& [n, v] : rows[0].params) std::cout << "," << n;
    std::cout << "\n";
    for (size_t k = 0; k < rows.size(); ++k) {
      const auto& r = rows[k];
      std::cout << k + 1 << "," << r.id << "," << r.stage;
      if (schedule) std::cout << "," << io::shortest(r.speed);
      std::cout << "," << io::shortest(r.objective) << "," << io::shortest(r.score) << "," << (r.feasible ? 1 : 0)
                << "," << (r.cut ? 1 : 0);
      for (const auto& [n, v] : r.params) std::cout << "," << io::shortest(v);
      std::cout << "\n";
    }
    return 0;
  }
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> head{"rank", "evaluation", "stage"};
  if (schedule) head.push_back("speed m/s");
  for (const char* h : {"objective", "feasible"}) head.push_back(h);
  if (!rows.empty())
    for (const auto& [n, v] : rows[0].params) head.push_back(n);
  cells.push_back(head);
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    std::vector<std::string> c{std::to_string(k + 1), std::to_string(r.id), std::to_string(r.stage)};
    if (schedule) c.push_back(io::significant(r.speed));
    c.push_back((r.cut ? "> " : "") + io::significant(r.objective));  // raced: a lower bound
    c.push_back(r.feasible ? "yes" : r.cut ? "no (raced)" : "no");
    for (const auto& [n, v] : r.params) c.push_back(io::significant(v));
    cells.push_back(c);
  }
  const long long total = static_cast<long long>(tune::topEvaluations(store, 0).size());
  std::cout << "study " << store << " (problem " << (meta.count("problem_name") ? meta.at("problem_name") : "?")
            << "): top " << rows.size() << " of " << total << " evaluations, feasible first, by objective\n\n"
            << table(cells);
  return 0;
}

const Registrar reg(
    "study", "List the top evaluations of a tuning study with their parameters (table, --json, --csv)",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("study", o->study, "a tune output folder (outputs/<problem>) or its study.sqlite")->required();
      app.add_option("--top", o->top, "how many evaluations, best first")->capture_default_str();
      app.add_flag("--json", o->json, "JSON (exact numbers) instead of the table");
      app.add_flag("--csv", o->csv, "CSV (exact numbers) instead of the table");
      return [o]() { return run(*o); };
    });

}  // namespace

}  // namespace gaittune::cli
