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

// Closest point of segment a-b to p, and where it lies: 0 at a, 1 at b, else inside.
Vec3d closest_on_segment(const Vec3d& p, const Vec3d& a, const Vec3d& b, double& t) {
  const Vec3d ab = b - a;
  t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return a + t * ab;
}

// Feature codes of a triangle's closest point: -1 the face, 0-2 edge k, 3-5 corner k.
constexpr int face = -1;

// Closest point of triangle (a, b, c) to p: the projection if it falls inside,
// otherwise the closest point of the nearest edge (or its end, a corner).
Vec3d closest_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c, int& feature) {
  const Vec3d n = cross(b - a, c - a);
  const Vec3d q = p - (dot(p - a, n) / dot(n, n)) * n;
  const bool inside = dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 &&
                      dot(cross(a - c, q - c), n) >= 0;
  feature = face;
  if (inside) return q;
  double t[3];
  const Vec3d e[3] = {closest_on_segment(p, a, b, t[0]), closest_on_segment(p, b, c, t[1]),
                      closest_on_segment(p, c, a, t[2])};
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (dot(p - e[k], p - e[k]) < dot(p - e[best], p - e[best])) best = k;
  // Edge k runs from corner k to corner (k + 1) % 3.
  feature = t[best] == 0.0 ? 3 + best : t[best] == 1.0 ? 3 + (best + 1) % 3 : best;
  return e[best];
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

Wall::Closest Wall::closest(const Vec3d& p) const {
  switch (shape) {
    case Shape::plane:
      return {p - dot(p - origin, normal) * normal, true};
    case Shape::triangle: {
      int feature = face;
      const Vec3d q = closest_on_triangle(p, origin, origin + edge_a, origin + edge_b, feature);
      return {q, feature == face || !(inactive & (1u << feature))};
    }
    case Shape::rectangle: {
      const Vec3d r = p - origin;
      const double s = std::clamp(dot(r, edge_a) / dot(edge_a, edge_a), 0.0, 1.0);
      const double t = std::clamp(dot(r, edge_b) / dot(edge_b, edge_b), 0.0, 1.0);
      return {origin + s * edge_a + t * edge_b, true};
    }
  }
  return {origin, true};
}

}  // namespace dilatant
