// Fuzz target: a controller parameter file (problems/params/*.yaml), read as the command line reads one.
#include "fuzz_target.hpp"
#include "gaittune/control/controller_params.hpp"
#include "gaittune/io/strict_yaml.hpp"

namespace {
void readParams(const std::string& text) {
  gaittune::io::checkYamlText(text, "fuzz.yaml");
  gaittune::ControllerParams::fromYamlString(text, "fuzz.yaml");
}
}  // namespace

GAITTUNE_FUZZ_TARGET(readParams)
