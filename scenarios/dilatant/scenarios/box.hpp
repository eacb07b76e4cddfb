#pragma once
// The generic box: periodic or walled per axis, a list of planar walls, gravity, and
// particles either inserted at random or imported from a LIGGGHTS/LAMMPS
// `dump custom` file; the final state is exported as the same kind of dump at full
// precision, so one state can be run in LIGGGHTS and in dilatant and compared.
// Dump types map to materials (type t -> material t-1, all with [material]'s
// values); particles of a type other than box.import_free_type are kinematic.
#include <memory>

#include "dilatant/scenarios/scenario.hpp"

namespace dilatant {

std::unique_ptr<Scenario> make_box();

}  // namespace dilatant
