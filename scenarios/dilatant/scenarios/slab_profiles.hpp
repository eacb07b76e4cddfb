#pragma once
// Per-slab profiles for the time series: the solid volume fraction and the mean
// velocity in equal slabs along z. Instantaneous (one snapshot per series row): the
// campaign judges steady state on the profiles, not only on bulk numbers
// (reproduction/README.md). The analysis stage, not this, measures the fields.
#include <cstddef>
#include <string>
#include <vector>

#include "dilatant/engine/particle_store.hpp"

namespace dilatant {

struct SlabLayout {
  std::size_t slabs = 0;   // 0: no profile columns
  double z_lo = 0, z_hi = 0;
  // Particles whose centres lie in x_lo <= x < x_hi count (the whole periodic x by default).
  double x_lo = -1e308, x_hi = 1e308;
  double area = 0;         // the slabs' cross-section in x-y [m^2]
  int velocity_axis = 0;   // 0: vx, 2: vz
};

/// "phi_slab_0".."phi_slab_{N-1}", then "vx_slab_0".. (or "vz_slab_"), bottom first.
std::vector<std::string> slab_columns(std::size_t slabs, int velocity_axis);

/// phi per slab: the exact volume of every particle (free or wall) between the slab's
/// planes over the slab's volume; velocity per slab: the mass-weighted mean of the
/// free particles whose centres are in it (0 for an empty slab). Appended to `row`.
void append_slab_profiles(const ParticleStore& s, const SlabLayout& layout, std::vector<double>& row);

/// The volume of a sphere (centre z_c, radius r) between the planes z = a and z = b.
double sphere_slab_volume(double z_c, double r, double a, double b);

}  // namespace dilatant
