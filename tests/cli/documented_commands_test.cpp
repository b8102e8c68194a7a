// Every command line the README's and docs/commands.md's command tables show is run, so that a documented command
// cannot silently break: each is read from the documents (the first column of a table row, `gaittune ...` or
// `mpirun ...`), its optional parts ([...]) dropped and the first of its alternatives (a|b) taken, its placeholders
// (P.yaml, outputs/P, URDF, R.yaml, V, F, S.json, K, DIR, FILE, ...) replaced by the files of a short study made
// here, and run in a fresh folder: it must end with exit code 0, or 3 where the verb's verdict may be negative (a
// short study's trot need not be a stable cycle). A command with a placeholder this test does not know fails the
// test: it has to be given a value here, and with it a run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "gaittune/io/files.hpp"
#include "support/cli.hpp"

namespace gaittune {
namespace {

namespace fs = std::filesystem;
using testing::freshTempDir;
using testing::runCli;

const std::string kSrc = GAITTUNE_SOURCE_DIR;

// Every command a document shows: the first column of a table row that is one code span starting with gaittune or
// mpirun (the README), and a bold code span starting a paragraph (docs/commands.md; it may wrap over lines).
std::vector<std::string> documentedCommands(const std::string& file) {
  std::vector<std::string> out;
  std::istringstream in(io::readFile(file));
  const std::regex row(R"(^\| `((gaittune|mpirun) [^`]*)` \|)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) out.push_back(m[1]);
  }
  std::string text = io::readFile(file);
  for (char& c : text)
    if (c == '\n') c = ' ';
  const std::regex bold(R"(\*\*`((gaittune|mpirun) [^`]*)`\*\*)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), bold); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

// Optional parts dropped, the first alternative of each a\|b (escaped in a table) or a | b taken.
std::string concrete(std::string c) {
  std::string s;
  int depth = 0;
  for (char ch : c) {
    if (ch == '[') ++depth;
    if (depth == 0) s += ch;
    if (ch == ']') --depth;
  }
  if (const auto at = s.find(" \\| "); at != std::string::npos) s = s.substr(0, at);  // verb-level alternatives
  if (const auto at = s.find(" | "); at != std::string::npos) s = s.substr(0, at);
  std::string t;
  std::istringstream words(s);
  for (std::string w; words >> w;) {
    if (const auto bar = w.find("\\|"); bar != std::string::npos) w = w.substr(0, bar);
    t += (t.empty() ? "" : " ") + w;
  }
  return t;
}

struct Study {
  std::string dir, problem, best, robotYaml, state;
};

// A short study of the tiny problem, and the files the documented commands name.
const Study& study() {
  static const Study s = [] {
    Study r;
    r.dir = freshTempDir("documented");
    std::string text = io::readFile(kSrc + "/problems/tiny.yaml");
    text = std::regex_replace(text, std::regex("model: .*"), "model: " + kSrc + "/models/quadruped.urdf");
    text =
        std::regex_replace(text, std::regex("base_params: .*"), "base_params: " + kSrc + "/problems/params/hand.yaml");
    r.problem = r.dir + "/P.yaml";
    std::ofstream(r.problem) << text;
    const auto t = runCli("tune " + r.problem + " --budget 2 --quiet --out " + r.dir + "/study");
    EXPECT_EQ(t.code, 0) << t.out;
    r.best = r.dir + "/study/best.yaml";
    r.robotYaml = kSrc + "/models/quadruped.yaml";
    const auto v = runCli("verify --out " + r.dir + "/verify");
    EXPECT_EQ(v.code, 0) << v.out;
    r.state = r.dir + "/verify/mid_stance_state.json";
    return r;
  }();
  return s;
}

// The placeholders of the documents and their values; a verb's shortening, where its full run is long.
std::string runnable(const std::string& documented, const std::string& out, std::string& unknown) {
  const Study& s = study();
  const std::map<std::string, std::string> values{{"P.yaml", s.problem},
                                                  {"problems/P.yaml", s.problem},
                                                  {"outputs/P", s.dir + "/study"},
                                                  {"outputs/P/best.yaml", s.best},
                                                  {"URDF", kSrc + "/models/quadruped.urdf"},
                                                  {"R.yaml", s.robotYaml},
                                                  {"V", "1.0"},
                                                  {"C.yaml", kSrc + "/problems/courses/lateral-shift.yaml"},
                                                  {"F", kSrc + "/problems/params/hand.yaml"},
                                                  {"FILE", kSrc + "/problems/params/hand.yaml"},
                                                  {"S.json", s.state},
                                                  {"K", "2"},
                                                  {"DIR", out},
                                                  {"S", "2"},
                                                  {"M", kSrc + "/models/quadruped.urdf"},
                                                  {"N", "2"},
                                                  {"LINK", "lf_shank_link"},
                                                  {"KG", "1e8"},
                                                  {"...", "lf_foot,rh_foot"},
                                                  {"lf_foot,rh_foot", "lf_foot,rh_foot"}};
  std::istringstream words(concrete(documented));
  std::string cmd, prev;
  for (std::string w; words >> w; prev = w) {
    if (w == "...") {  // the contacts of --contacts, else "more options"
      if (prev == "--contacts") cmd += " lf_foot,rh_foot";
      continue;
    }
    if (values.count(w)) {
      w = values.at(w);
    } else if (std::regex_match(w, std::regex("[A-Z][A-Z.]*")) || w.find("/P") != std::string::npos) {
      unknown = w;
    }
    cmd += (cmd.empty() ? "" : " ") + w;
  }
  // Outputs into the fresh folder; the long verbs shortened.
  const std::string verb = std::regex_replace(cmd, std::regex("^(mpirun [^g]*)?gaittune ([a-z]+)( [a-z]+)?.*"), "$2$3");
  std::string extra;
  if (verb == "tune") extra = " --budget 2 --fresh --quiet --out " + out;
  if (verb == "robot init") {
    cmd = std::regex_replace(cmd, std::regex(" -o \\S+"), "");
    extra = " -o " + out + "/r.yaml";
  }
  if (verb == "problem init") extra = " -o " + out + "/p.yaml";
  if (verb == "robustness") extra = " --kinds heavier --duration 1 --tolerance 0.5 --no-plots --out " + out;
  if (verb == "bench") extra = " --seconds 0.002 --no-family --out " + out;
  if (verb == "verify") extra = " --out " + out;
  if (verb == "simulate" && cmd.find("--out") == std::string::npos) extra = " --duration 2 --out " + out;
  if (verb == "figures") extra = " --duration 3 --out " + out;
  if (verb == "replay" || verb == "cycle") extra = " --out " + out;
  if (verb == "report") extra = " --out " + out + "/report.html";
  if (verb == "export") extra = " -o " + out + "/gains";
  if (cmd.rfind("mpirun", 0) == 0) cmd = "mpirun --allow-run-as-root --oversubscribe" + cmd.substr(6);
  return cmd + extra;
}

TEST(DocumentedCommands, EveryCommandOfTheReadmeAndTheCommandsTableRuns) {
  std::set<std::string> all;
  for (const char* f : {"README.md", "docs/commands.md"})
    for (const std::string& c : documentedCommands(kSrc + "/" + f)) all.insert(c);
  ASSERT_GE(all.size(), 30u) << "the command tables were not found";
  // Open MPI's own allocations are reported as leaks under AddressSanitizer, so the sanitizer build runs the
  // mpirun commands nowhere (ctest mpi_identity covers them in the normal build).
#if defined(__SANITIZE_ADDRESS__)
  const bool mpi = false;
#else
  const bool mpi = std::system("command -v mpirun >/dev/null 2>&1") == 0;
#endif
  int k = 0;
  for (const std::string& documented : all) {
    SCOPED_TRACE(documented);
    const std::string out = study().dir + "/run" + std::to_string(++k);
    fs::create_directories(out);
    std::string unknown;
    std::string cmd = runnable(documented, out, unknown);
    ASSERT_TRUE(unknown.empty()) << "the placeholder '" << unknown << "' has no value in this test: give it one";
    if (cmd.rfind("mpirun", 0) == 0 && !mpi) continue;  // a build without Open MPI, or a sanitizer build
    // The binary of this build, wherever the command names gaittune.
    cmd = std::regex_replace(cmd, std::regex("(^|\\s)gaittune\\s"), std::string("$1") + GAITTUNE_BINARY + " ");
    // From the source tree, as the documents' relative paths are written; every output goes to `out`.
    const std::string full = "cd " + kSrc + " && " + cmd + " > " + out + "/log 2>&1";
    const int status = std::system(full.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    const bool verdict = cmd.find(" cycle ") != std::string::npos || cmd.find(" robustness ") != std::string::npos ||
                         cmd.find(" figures ") != std::string::npos || cmd.find(" check ") != std::string::npos;
    EXPECT_TRUE(code == 0 || (verdict && code == 3)) << cmd << "\nexit " << code << "\n" << io::readFile(out + "/log");
  }
}

}  // namespace
}  // namespace gaittune
