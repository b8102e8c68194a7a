// Fuzz target: a URDF (XML through urdfdom, then our conversion to a Model, collision shapes included).
#include "fuzz_target.hpp"
#include "gaittune/model/urdf.hpp"

namespace {
void readUrdf(const std::string& text) { gaittune::loadUrdfString(text, "fuzz.urdf"); }
}  // namespace

GAITTUNE_FUZZ_TARGET(readUrdf)
