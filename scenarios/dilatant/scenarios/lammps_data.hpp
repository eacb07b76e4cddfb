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
/// Throws InputError naming the file and line on anything it cannot understand.
DumpFrame read_data_file(const std::string& path);
/// The same from a stream; `path` names it in messages.
DumpFrame read_data_file(std::istream& in, const std::string& path);

/// Writes a frame as an atom_style granular data file that LIGGGHTS's read_data
/// reads: ids and types as given (ids must be >= 1: see number_ids_from_one), the
/// number of atom types the largest type, diameter 2r (exact), and per particle the
/// density whose LIGGGHTS mass 4 pi/3 r^3 rho is the frame's mass bit for bit
/// (density_for_mass), then the Velocities section. Every value at %.17g.
void write_data_file(const std::string& path, const DumpFrame& frame, const std::string& title);

/// The density rho with 4 pi/3 r^3 rho == mass exactly as LAMMPS evaluates it (the
/// quotient, or one of its neighbouring doubles), so a data file gives back the mass.
double density_for_mass(double radius, double mass);


}  // namespace dilatant
