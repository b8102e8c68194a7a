// A verb of the command line registers itself here: one file per verb under src/cli/ (cmd_<verb>.cpp), e.g.
//   static const gaittune::cli::Registrar reg("simulate", "Simulate the quadruped", [](CLI::App& app) {
//     auto opts = std::make_shared<Options>();
//     app.add_option(...);
//     return [opts]() -> int { ...; return 0; };   // run: the exit code
//   });
// Exit codes (design.md): 0 success, 1 runtime failure, 2 bad input (InputError), 130 interrupted.
#pragma once

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "gaittune/common/error.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/io/strict_yaml.hpp"

namespace gaittune::cli {

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App&)>;

struct Verb {
  std::string name, description;
  Setup setup;
};

std::vector<Verb>& verbs();

struct Registrar {
  Registrar(std::string name, std::string description, Setup setup) {
    verbs().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

// A numeric option's rule: the value the user gave must be finite and satisfy `ok` (computed by the caller; a
// comparison with NaN is false, so NaN fails any range), else InputError("", option, expected) -> exit 2.
struct NumberRule {
  const char* option;
  double value;
  bool ok;
  const char* expected;
};
// --threads: 0 for all cores, or at most kMaxThreads. More are no faster anywhere this runs, and TBB aborts the whole
// process (no message, exit 134) when it cannot start the workers asked for: 100000 did here.
constexpr int kMaxThreads = 1024;
constexpr const char* kThreadsExpected = "0 (all cores) or a number of threads up to 1024";
inline NumberRule threadsRule(int threads) {
  return {"--threads", double(threads), threads >= 0 && threads <= kMaxThreads, kThreadsExpected};
}
// Checks the options the user gave (defaults are not checked), before the verb reads or writes anything.
inline void checkNumbers(const CLI::App& app, std::initializer_list<NumberRule> rules) {
  for (const NumberRule& r : rules) {
    if (app.count(r.option) == 0 || (std::isfinite(r.value) && r.ok)) continue;
    // What the user typed (100000, not the shortest form 1e+05), where CLI11 kept it.
    const CLI::Option* given = app.get_option_no_throw(r.option);
    const std::string typed = given && given->results().size() == 1 ? given->results().front() : io::shortest(r.value);
    throw InputError("", r.option, std::string(r.expected) + " (got " + typed + ")");
  }
}

// An input file named on the command line (option: "--params", or the positional's name): it must exist and be a
// regular file, else InputError(path, option, `what` and the reason) -> exit 2, before anything is read or written.
inline void requireInputFile(const std::string& path, const std::string& option, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, option, what + " (this is a directory)");
  if (!fs::exists(path, ec)) throw InputError(path, option, what + " (no such file)");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, option, what + " (not a regular file)");
  if (::access(path.c_str(), R_OK) != 0) throw InputError(path, option, what + " (not readable)");
}

// A YAML input file named on the command line: requireInputFile, then the strict checks (UTF-8, no key twice, no
// alias bomb, io/strict_yaml.hpp), so the verb's own reader sees only well-formed text.
inline void requireYamlFile(const std::string& path, const std::string& option, const std::string& what) {
  requireInputFile(path, option, what);
  io::checkYamlText(io::readFile(path), path);
}

// The first path of p's ancestry that exists (p itself, its parent, ...); "." for a relative path none of which
// exists.
inline std::filesystem::path firstExisting(std::filesystem::path p) {
  namespace fs = std::filesystem;
  std::error_code ec;
  p = fs::absolute(p, ec).lexically_normal();
  while (!p.empty() && !fs::exists(p, ec)) {
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  return p;
}

// An output folder the verb will create or write into: it is a folder, or it can be made (what of it exists is a
// writable folder, not a regular file), else InputError(dir, option, ...) -> exit 2 before any work.
inline void requireOutputFolder(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir, option, "an output folder (this path is an existing file)");
  const fs::path e = firstExisting(dir);
  if (!fs::is_directory(e, ec))
    throw InputError(dir, option, "an output folder that can be created (" + e.string() + " is a file, not a folder)");
  if (::access(e.c_str(), W_OK) != 0)
    throw InputError(dir, option, "a writable output folder (" + e.string() + " is not writable)");
}

// An output file: not a folder, and its folder can be made and written (requireOutputFolder of its parent).
inline void requireOutputFile(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, option, "an output file (this path is a folder)");
  const fs::path parent = fs::absolute(path, ec).parent_path();
  const fs::path e = firstExisting(parent);
  if (!fs::is_directory(e, ec))
    throw InputError(path, option, "an output file in a folder that can be created (" + e.string() + " is a file)");
  if (::access(e.c_str(), W_OK) != 0)
    throw InputError(path, option, "an output file in a writable folder (" + e.string() + " is not writable)");
}

// Where the project's data lives (models/, problems/, docs/): $GAITTUNE_HOME if set, else the install's
// share/gaittune beside the binary (bin/../share/gaittune), else the source tree the binary was built from.
std::string dataDir();
std::string defaultModelPath();

}  // namespace gaittune::cli
