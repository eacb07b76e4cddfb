#pragma once
// A surface made of triangles (a LIGGGHTS mesh wall): every triangle is a Wall,
// contacted at its closest point, and the mesh decides which edges and corners are
// features. An edge shared by two coplanar triangles, and a corner inside a flat
// region, are inside the surface: they make no contact of their own, so a sphere on
// a flat mesh feels one contact, as on a plane. An edge or corner shared at an angle
// makes contacts in the first triangle that has it only (the idea of LIGGGHTS's active
// edges and corners; its exact rules were not checked). Tangential history is per
// triangle: a contact sliding onto the next triangle starts a new one.
#include <array>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/wall.hpp"

namespace dilatant {

/// The walls of a mesh of triangles (corners a, b, c each). Vertices are shared when
/// their coordinates are equal. Triangles whose normals differ by less than
/// `coplanar_degrees` count as coplanar. `mesh` tags the walls (>= 0, one value per mesh).
std::vector<Wall> triangle_mesh(const std::vector<std::array<Vec3d, 3>>& triangles, int mesh, int material = 0,
                                double coplanar_degrees = 0.01);

}  // namespace dilatant
