#include "dilatant/engine/wall.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dilatant {

namespace {

Vec3d unit(const Vec3d& v) {
  const double n = std::sqrt(dot(v, v));
  if (!(n > 0)) throw std::invalid_argument("wall normal or edge has zero length");
  return (1.0 / n) * v;
}

Vec3d closest_on_segment(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const Vec3d ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return a + t * ab;
}

// Closest point of triangle (a, b, c) to p: the projection if it falls inside,
// otherwise the closest point of the nearest edge.
Vec3d closest_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d n = cross(b - a, c - a);
  const Vec3d q = p - (dot(p - a, n) / dot(n, n)) * n;
  const bool inside = dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 &&
                      dot(cross(a - c, q - c), n) >= 0;
  if (inside) return q;
  const Vec3d e[3] = {closest_on_segment(p, a, b), closest_on_segment(p, b, c), closest_on_segment(p, c, a)};
  const Vec3d* best = &e[0];
  for (const Vec3d& x : e)
    if (dot(p - x, p - x) < dot(p - *best, p - *best)) best = &x;
  return *best;
}

}  // namespace

Wall Wall::plane(const Vec3d& point, const Vec3d& n, int material) {
  Wall w;
  w.shape = Shape::plane;
  w.origin = point;
  w.normal = unit(n);
  w.material = material;
  return w;
}

Wall Wall::triangle(const Vec3d& a, const Vec3d& b, const Vec3d& c, int material) {
  Wall w;
  w.shape = Shape::triangle;
  w.origin = a;
  w.edge_a = b - a;
  w.edge_b = c - a;
  w.normal = unit(cross(w.edge_a, w.edge_b));
  w.material = material;
  return w;
}

Wall Wall::rectangle(const Vec3d& corner, const Vec3d& a, const Vec3d& b, int material) {
  Wall w;
  w.shape = Shape::rectangle;
  w.origin = corner;
  w.edge_a = a;
  w.edge_b = b;
  w.normal = unit(cross(a, b));
  if (std::fabs(dot(a, b)) > 1e-12 * std::sqrt(dot(a, a) * dot(b, b)))
    throw std::invalid_argument("rectangle wall edges must be perpendicular");
  w.material = material;
  return w;
}

Vec3d Wall::closest_point(const Vec3d& p) const {
  switch (shape) {
    case Shape::plane:
      return p - dot(p - origin, normal) * normal;
    case Shape::triangle:
      return closest_on_triangle(p, origin, origin + edge_a, origin + edge_b);
    case Shape::rectangle: {
      const Vec3d r = p - origin;
      const double s = std::clamp(dot(r, edge_a) / dot(edge_a, edge_a), 0.0, 1.0);
      const double t = std::clamp(dot(r, edge_b) / dot(edge_b, edge_b), 0.0, 1.0);
      return origin + s * edge_a + t * edge_b;
    }
  }
  return origin;
}

}  // namespace dilatant
