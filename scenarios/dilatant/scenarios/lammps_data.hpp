#pragma once
// LIGGGHTS/LAMMPS data files (`read_data`) of atom_style granular (sphere): the other
// way, besides `dump custom` (lammps_dump.hpp), to hand one state to both codes.
//
//   comment line
//   N atoms
//   T atom types
//   xlo xhi xlo xhi        (and ylo yhi, zlo zhi)
//   Atoms [# granular]
//   id type diameter density x y z [ix iy iz]
//   Velocities
//   id vx vy vz omegax omegay omegaz
//
// `#` starts a comment anywhere. Radius = diameter/2 and mass = 4 pi/3 r^3 density,
// evaluated as LIGGGHTS does (bit-identical masses). Image flags are read and ignored
// (positions are taken as given). A data file does not say which axes are periodic
// (that is the input script's `boundary`): the caller decides.
#include <istream>
#include <string>

#include "dilatant/scenarios/lammps_dump.hpp"

namespace dilatant {

/// Reads a data file into a DumpFrame (step 0; domain bounds from the header,
/// periodicity left to the caller; velocities 0 without a Velocities section).
/// Throws SimulationError naming the file and line on anything it cannot understand.
DumpFrame read_data_file(const std::string& path);
/// The same from a stream; `path` names it in messages.
DumpFrame read_data_file(std::istream& in, const std::string& path);


}  // namespace dilatant
