#pragma once
// Rigid walls: infinite planes and bounded planar patches (triangles, rectangles).
// A patch is contacted at its closest point, so its edges and corners act as
// LIGGGHTS mesh walls do.
#include <string>

#include "dilatant/common/vec3.hpp"

namespace dilatant {

struct Wall {
  enum class Shape { plane, triangle, rectangle };
  Shape shape = Shape::plane;
  Vec3d origin{0, 0, 0};    // m; a point of the plane, or the patch's first corner
  Vec3d normal{0, 0, 1};    // plane: unit normal (either side contacts)
  Vec3d edge_a{0, 0, 0};    // patch: corners origin, origin+a, origin+b (triangle)
  Vec3d edge_b{0, 0, 0};    //        or origin + s a + t b, s,t in [0,1] (rectangle)
  Vec3d velocity{0, 0, 0};  // m/s: surface velocity seen by contacts
  bool translates = false;  // move the geometry by velocity*dt each step (a sliding
                            // plane, LIGGGHTS `shear`, has translates = false)
  int material = 0;
  std::string name;
  // Triangles of one mesh (triangle_mesh.hpp): the mesh they belong to (-1: none) and
  // the features that do not make contacts, bit k for edge k (0: a-b, 1: b-c, 2: c-a)
  // and bit 3 + k for corner k (a, b, c). An edge shared by two coplanar triangles,
  // or a corner inside a flat region, is part of the surface, not a feature; an edge
  // or corner shared otherwise makes contacts in one triangle only.
  int mesh = -1;
  unsigned inactive = 0;

  static Wall plane(const Vec3d& point, const Vec3d& normal, int material = 0);
  static Wall triangle(const Vec3d& a, const Vec3d& b, const Vec3d& c, int material = 0);
  static Wall rectangle(const Vec3d& corner, const Vec3d& a, const Vec3d& b, int material = 0);

  /// The wall's closest point to p, and whether it may make a contact (false on an
  /// inactive edge or corner of a mesh triangle).
  struct Closest {
    Vec3d point;
    bool active;
  };
  Closest closest(const Vec3d& p) const;
};

}  // namespace dilatant
