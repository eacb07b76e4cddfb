#pragma once
// The simulation box: periodic or bounded per axis.
#include <array>
#include <cmath>

#include "dilatant/common/vec3.hpp"
#include "dilatant/kernels/minimum_image.hpp"

namespace dilatant {

struct Domain {
  Vec3d lo{0, 0, 0};  // m
  Vec3d hi{0, 0, 0};  // m
  std::array<bool, 3> periodic{false, false, false};

  double lo_of(int a) const { return a == 0 ? lo.x : a == 1 ? lo.y : lo.z; }
  double hi_of(int a) const { return a == 0 ? hi.x : a == 1 ? hi.y : hi.z; }
  double length(int a) const { return hi_of(a) - lo_of(a); }

  MinimumImage minimum_image() const {
    MinimumImage m{};
    for (int a = 0; a < 3; ++a) {
      m.length[a] = length(a);
      m.inverse[a] = periodic[a] ? 1.0 / length(a) : 0.0;
    }
    return m;
  }

  /// The shortest vector from b to a, through periodic images where the axis is periodic.
  Vec3d minimum_image(const Vec3d& a, const Vec3d& b) const {
    const MinimumImage m = minimum_image();
    Vec3d d = a - b;
    d.x -= m.length[0] * std::nearbyint(d.x * m.inverse[0]);
    d.y -= m.length[1] * std::nearbyint(d.y * m.inverse[1]);
    d.z -= m.length[2] * std::nearbyint(d.z * m.inverse[2]);
    return d;
  }

  /// Maps a coordinate on a periodic axis back into [lo, hi).
  double wrap(int a, double v) const {
    if (!periodic[a]) return v;
    const double l = length(a);
    v -= l * std::floor((v - lo_of(a)) / l);
    return v >= hi_of(a) ? v - l : v;
  }
};

}  // namespace dilatant
