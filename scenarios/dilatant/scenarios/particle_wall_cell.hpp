#pragma once
// The study's three cells between particle walls (docs/study.md, geometries (a)-(c)), periodic in x and y:
//   shear_cell          top wall slides at Vw in x and floats in z under Pw; no gravity
//   shear_cell_gravity  the same with gravity along -z (Pw 200 Pa, Vw 4 m/s)
//   chute               both walls fixed; gravity along x, parallel to them. Before the
//                       run the bed flows under that gravity with the top wall floating
//                       under 0.8 x the shear stress each wall must carry, and the wall
//                       is then frozen: the fixed walls hold a flowing packing (a bed
//                       frozen as settled is too dense to flow between fixed walls).
// Walls are dense layers of the particles themselves, frozen (kinematic) after the
// packing settled (sheared_bed.hpp).
//
// Top-wall control law (shear cells): FloatingWall (floating_wall.hpp), the top layer
// as one rigid body of mass M (default: the mass of its particles) moving at (Vw, 0, w)
// under the pressure Pw. The damping (time tau, default 1 ms) stops the bed sloshing
// between the walls; it vanishes on average once the height is steady, so then
// F_z = Pw A on average. What tells the three cells apart: cell_parameters.hpp.
#include <memory>

#include "dilatant/scenarios/scenario.hpp"

namespace dilatant {

enum class CellKind { shear_cell, shear_cell_gravity, chute };

std::unique_ptr<Scenario> make_particle_wall_cell(CellKind kind);

}  // namespace dilatant
