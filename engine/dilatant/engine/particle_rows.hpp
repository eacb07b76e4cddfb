#pragma once
// The particle fields the pair kernels gather for a pair's j, copied into one row
// per particle: (x, y, z, r) in 32 bytes and (v, omega, two unused) in 64. A pair's
// j is any particle near i, so its fields are gathered by index: from the store's
// arrays, one per field, a gather touches a cache line per field (ten for a
// contact), from the rows one per row (two). In a bed larger than the caches that
// traffic is what a step waits for.
//
// The rows are a copy: they must equal the store whenever forces are computed.
// Simulation copies all of them when a run starts and after each neighbour rebuild
// (positions wrapped, particles reordered), and a block's rows where the block
// drifts, in the same pass over the block.
#include <cstddef>
#include <vector>

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"

namespace dilatant {

class ParticleRows {
 public:
  static constexpr std::size_t position_stride = 4;  // x, y, z, radius
  static constexpr std::size_t motion_stride = 8;    // vx, vy, vz, wx, wy, wz, unused, unused

  /// Sizes the rows for p and copies every particle's.
  void copy_all(const ParticleStore& p, Scheduler& sched);
  /// Copies the rows of particles [begin, end) (sized by copy_all).
  void copy(const ParticleStore& p, std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n) copy_one(p, n);
  }
  /// Copies the rows of the given particles.
  void copy(const ParticleStore& p, const std::vector<std::size_t>& particles) {
    for (std::size_t n : particles) copy_one(p, n);
  }

  const double* positions() const { return positions_.data(); }
  const double* motions() const { return motions_.data(); }

 private:
  void copy_one(const ParticleStore& p, std::size_t n) {
    double* a = positions_.data() + position_stride * n;
    a[0] = p.x[n], a[1] = p.y[n], a[2] = p.z[n], a[3] = p.radius[n];
    double* b = motions_.data() + motion_stride * n;
    b[0] = p.vx[n], b[1] = p.vy[n], b[2] = p.vz[n], b[3] = p.wx[n], b[4] = p.wy[n], b[5] = p.wz[n];
  }

  AlignedVector<double> positions_, motions_;
};

}  // namespace dilatant
