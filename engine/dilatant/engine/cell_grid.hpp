#pragma once
// Uniform binning of particles into cells at least one interaction range wide, so a
// particle's neighbours lie in its own and the 26 adjacent cells.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"

namespace dilatant {

class CellGrid {
 public:
  /// Bins all particles; `min_cell` is the smallest allowed cell edge (m).
  void bin(const ParticleStore& p, const Domain& domain, double min_cell);

  std::size_t cell_count() const { return cell_start_.size() - 1; }
  std::size_t cell_of_particle(std::size_t n) const { return particle_cell_[n]; }
  /// Particles of cell c, in increasing index order.
  const int64_t* begin(std::size_t c) const { return sorted_.data() + cell_start_[c]; }
  const int64_t* end(std::size_t c) const { return sorted_.data() + cell_start_[c + 1]; }
  /// The distinct cells adjacent to c (itself included), at most 27.
  int neighbour_cells(std::size_t c, std::array<std::size_t, 27>& out) const;
  /// Particle indices ordered by cell: the order used to sort the store for locality.
  const std::vector<int64_t>& cell_order() const { return sorted_; }

 private:
  std::array<int, 3> dims_{1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
  std::vector<std::size_t> particle_cell_;
  std::vector<std::size_t> cell_start_;
  std::vector<int64_t> sorted_;
};

}  // namespace dilatant
