#include "dilatant/scenarios/slab_profiles.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/particle_store.hpp"

namespace dilatant {

std::vector<std::string> slab_columns(std::size_t slabs, int velocity_axis) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < slabs; ++k) out.push_back("phi_slab_" + std::to_string(k));
  const std::string v = velocity_axis == 2 ? "vz_slab_" : "vx_slab_";
  for (std::size_t k = 0; k < slabs; ++k) out.push_back(v + std::to_string(k));
  return out;
}

double sphere_slab_volume(double z_c, double r, double a, double b) {
  // Integral of the disc area pi (r^2 - t^2) over t = z - z_c in [a, b] clipped to [-r, r].
  const double lo = std::max(a - z_c, -r), hi = std::min(b - z_c, r);
  if (!(hi > lo)) return 0.0;
  const auto primitive = [r](double t) { return r * r * t - t * t * t / 3; };
  return pi * (primitive(hi) - primitive(lo));
}

void append_slab_profiles(const ParticleStore& s, const SlabLayout& layout, std::vector<double>& row) {
  const std::size_t n = layout.slabs;
  if (n == 0) return;
  const double h = (layout.z_hi - layout.z_lo) / static_cast<double>(n);
  std::vector<double> volume(n, 0.0), momentum(n, 0.0), mass(n, 0.0);
  const AlignedVector<double>& v = layout.velocity_axis == 2 ? s.vz : s.vx;
  if (h > 0) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!(s.x[i] >= layout.x_lo && s.x[i] < layout.x_hi)) continue;
      const double z = s.z[i], r = s.radius[i];
      // The slabs this sphere reaches, clipped to the profile.
      const auto first = static_cast<long>(std::floor((z - r - layout.z_lo) / h));
      const auto last = static_cast<long>(std::floor((z + r - layout.z_lo) / h));
      for (long k = std::max(0L, first); k <= std::min(static_cast<long>(n) - 1, last); ++k) {
        const double a = layout.z_lo + static_cast<double>(k) * h;
        volume[static_cast<std::size_t>(k)] += sphere_slab_volume(z, r, a, a + h);
      }
      const auto own = static_cast<long>(std::floor((z - layout.z_lo) / h));
      if (s.is_free(i) && own >= 0 && own < static_cast<long>(n)) {
        momentum[static_cast<std::size_t>(own)] += s.mass[i] * v[i];
        mass[static_cast<std::size_t>(own)] += s.mass[i];
      }
    }
  }
  const double slab_volume = h * layout.area;
  for (std::size_t k = 0; k < n; ++k) row.push_back(slab_volume > 0 ? volume[k] / slab_volume : 0.0);
  for (std::size_t k = 0; k < n; ++k) row.push_back(mass[k] > 0 ? momentum[k] / mass[k] : 0.0);
}

}  // namespace dilatant
