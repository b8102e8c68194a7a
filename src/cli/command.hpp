// A verb of the command line registers itself here: one file per verb under src/cli/ (cmd_<verb>.cpp), e.g.
//   static const gaittune::cli::Registrar reg("simulate", "Simulate the quadruped", [](CLI::App& app) {
//     auto opts = std::make_shared<Options>();
//     app.add_option(...);
//     return [opts]() -> int { ...; return 0; };   // run: the exit code
//   });
// Exit codes (design.md): 0 success, 1 runtime failure, 2 bad input (InputError), 130 interrupted.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "gaittune/common/error.hpp"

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
// Checks the options the user gave (defaults are not checked), before the verb reads or writes anything.
inline void checkNumbers(const CLI::App& app, std::initializer_list<NumberRule> rules) {
  for (const NumberRule& r : rules) {
    if (app.count(r.option) == 0 || (std::isfinite(r.value) && r.ok)) continue;
    std::ostringstream got;
    got.precision(17);
    got << r.value;
    throw InputError("", r.option, std::string(r.expected) + " (got " + got.str() + ")");
  }
}

// Where the project's files live (models/, problems/): the source tree the binary was built from.
std::string sourceDir();
std::string defaultModelPath();

}  // namespace gaittune::cli
