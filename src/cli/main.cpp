// gaittune: the command line. Each verb lives in its own cmd_<verb>.cpp and registers itself (command.hpp).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#include "command.hpp"
#include "gaittune/common/error.hpp"

namespace gaittune::cli {

std::vector<Verb>& verbs() {
  static std::vector<Verb> v;
  return v;
}

std::string dataDir() {
  if (const char* env = std::getenv("GAITTUNE_HOME")) return env;
  // An installed binary: its data is at a fixed place relative to itself, wherever the prefix was put. The
  // build-tree binary has no such folder beside it and falls through to the source tree.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = (exe.parent_path() / GAITTUNE_DATA_FROM_BINDIR).lexically_normal();
    if (std::filesystem::is_directory(installed / "models", ec)) return installed.string();
  }
  return GAITTUNE_SOURCE_DIR;
}

std::string defaultModelPath() { return dataDir() + "/models/quadruped.urdf"; }

}  // namespace gaittune::cli

int main(int argc, char** argv) {
  using namespace gaittune;
  CLI::App app{"gaittune: operational-space trot control and gait tuning for legged robots"};
  app.set_version_flag("--version", std::string(GAITTUNE_VERSION));
  app.require_subcommand(1);
  auto& vs = cli::verbs();
  std::sort(vs.begin(), vs.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, cli::Runner> runners;
  for (auto& v : vs) {
    CLI::App* sub = app.add_subcommand(v.name, v.description);
    runners[sub] = v.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const InputError& e) {
    std::cerr << "gaittune: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gaittune: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
