#pragma once
// Rigid walls: infinite planes and bounded planar patches (triangles, rectangles).
// A patch is contacted at its closest point, so its edges and corners act as
// LIGGGHTS mesh walls do.
#include <cstdint>
#include <string>

#include "dilatant/engine/particle_store.hpp"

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

  static Wall plane(const Vec3d& point, const Vec3d& normal, int material = 0);
  static Wall triangle(const Vec3d& a, const Vec3d& b, const Vec3d& c, int material = 0);
  static Wall rectangle(const Vec3d& corner, const Vec3d& a, const Vec3d& b, int material = 0);

  /// Closest point of the wall to p.
  Vec3d closest_point(const Vec3d& p) const;
};

}  // namespace dilatant
