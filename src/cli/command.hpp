// A verb of the command line registers itself here: one file per verb under src/cli/ (cmd_<verb>.cpp), e.g.
//   static const gaittune::cli::Registrar reg("simulate", "Simulate the quadruped", [](CLI::App& app) {
//     auto opts = std::make_shared<Options>();
//     app.add_option(...);
//     return [opts]() -> int { ...; return 0; };   // run: the exit code
//   });
// Exit codes (design.md): 0 success, 1 runtime failure, 2 bad input (InputError), 130 interrupted.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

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

// Where the project's files live (models/, problems/): the source tree the binary was built from.
std::string sourceDir();
std::string defaultModelPath();

}  // namespace gaittune::cli
