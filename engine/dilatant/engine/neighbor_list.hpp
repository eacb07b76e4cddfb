#pragma once
// Verlet pair list with a skin, built from a cell grid. Each unordered pair is
// stored once (i < j in the current index order), grouped by i (rows); a transposed
// index lists, per particle, the pairs where it is j. Pairs of two kinematic
// particles are left out: they never exert forces that matter.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"

namespace dilatant {

class NeighborList {
 public:
  /// Particles per build task; fixed so that the list is the same for any thread count.
  static constexpr std::size_t chunk = 512;

  /// Builds the list for the particles as binned in `grid` (pair if |x_ij| <= r_i + r_j + skin).
  void build(const ParticleStore& p, const Domain& domain, const CellGrid& grid, double skin, Scheduler& s);

  /// True when some particle has moved more than skin/2 since the last build.
  bool needs_rebuild(const ParticleStore& p, Scheduler& s) const;

  std::size_t pair_count() const { return i.size(); }
  std::size_t builds() const { return builds_; }

  AlignedVector<int64_t> i, j;
  std::vector<int64_t> row_start;    // pairs of particle n as i: [row_start[n], row_start[n+1])
  std::vector<int64_t> column_start; // pairs of particle n as j: column_pairs[column_start[n] ...]
  std::vector<int64_t> column_pairs;

 private:
  double skin_ = 0;
  std::size_t builds_ = 0;
  AlignedVector<double> x0_, y0_, z0_;
};

}  // namespace dilatant
