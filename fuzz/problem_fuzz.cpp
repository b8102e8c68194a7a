// Fuzz target: a tuning problem file (problems/*.yaml), read as `tune` reads one: relative paths resolve against
// the project's problems/ folder, so a fuzzed file can name the real model and parameter files.
#include "fuzz_target.hpp"
#include "gaittune/io/strict_yaml.hpp"
#include "gaittune/tune/problem.hpp"

namespace {
void readProblem(const std::string& text) {
  const std::string path =
      std::string(GAITTUNE_SOURCE_DIR) + "/problems/fuzz.yaml";  // never written: only its folder is used
  gaittune::io::checkYamlText(text, path);
  gaittune::tune::parseProblem(text, path);
}
}  // namespace

GAITTUNE_FUZZ_TARGET(readProblem)
