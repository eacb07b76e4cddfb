#pragma once
// The study's pseudo-2D hopper (docs/study.md, geometry (d)): two inclined planar walls of the
// particle material meeting an outlet of width W at z = 0 (origin at the outlet
// centre), periodic in y (8 mm) and periodic in z, so particles leaving the outlet
// fall through the space below it and re-enter at the top: the study's recycling.
// Defaults (ours; the paper gives neither): W = 6.4 mm (8 d), walls 5 degrees from
// the vertical, 200 mm tall; 53125 particles then fill it to about 160 mm.
#include <memory>

#include "dilatant/scenarios/scenario.hpp"

namespace dilatant {

std::unique_ptr<Scenario> make_hopper();

}  // namespace dilatant
