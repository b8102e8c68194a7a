// Fuzz target: a state file (JSON, include/gaittune/io/state_file.hpp) for the built-in quadruped.
#include "fuzz_target.hpp"
#include "gaittune/io/state_file.hpp"
#include "gaittune/model/urdf.hpp"

namespace {
void readState(const std::string& text) {
  static const gaittune::Model model = gaittune::loadUrdf(std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.urdf");
  gaittune::io::parseStateJson(text, "fuzz.json", model);
}
}  // namespace

GAITTUNE_FUZZ_TARGET(readState)
