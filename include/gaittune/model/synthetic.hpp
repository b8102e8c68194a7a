// Synthetic legged trees for scaling studies (the paper's Fig. 8 family): a floating base with `legs` legs of
// `linksPerLeg` links each (ab/ad about x, then pitch joints about y), a foot frame "leg<k>_foot" at each tip.
#pragma once

#include "gaittune/model/model.hpp"

namespace gaittune {

Model syntheticLeggedModel(int legs, int linksPerLeg);

}  // namespace gaittune
