#pragma once
// Uniform binning of particles into cells at least one interaction range wide, so a
// particle's neighbours lie in its own and the 26 adjacent cells.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"

namespace dilatant {

class CellGrid {
 public:
  /// Bins all particles; `min_cell` is the smallest allowed cell edge (m). The
  /// cell of each particle is found in parallel chunks; the sort by cell is serial.
  void bin(const ParticleStore& p, const Domain& domain, double min_cell, Scheduler& s);
  /// The same on one thread (tests, tools).
  void bin(const ParticleStore& p, const Domain& domain, double min_cell);

  std::size_t cell_count() const { return cell_start_.size() - 1; }
  std::size_t cell_of_particle(std::size_t n) const { return particle_cell_[n]; }
  /// Particles of cell c, in increasing index order.
  const int64_t* begin(std::size_t c) const { return sorted_.data() + cell_start_[c]; }
  const int64_t* end(std::size_t c) const { return sorted_.data() + cell_start_[c + 1]; }
  /// Cell c's particles stand at positions [first_of(c), first_of(c + 1)) of cell_order().
  std::size_t first_of(std::size_t c) const { return cell_start_[c]; }
  std::size_t particles_in(std::size_t c) const { return cell_start_[c + 1] - cell_start_[c]; }
  /// Consecutive cell indices [first, last]: their particles stand contiguously in
  /// cell_order(), so a search reads them as one run.
  struct Run {
    int32_t first, last;
  };
  /// The distinct cells adjacent to c (itself included, at most 27), ascending, as
  /// runs of consecutive indices (x neighbours: about 9 runs).
  const Run* runs_begin(std::size_t c) const { return runs_.data() + run_start_[c]; }
  const Run* runs_end(std::size_t c) const { return runs_.data() + run_start_[c + 1]; }
  /// The largest particle index in cell c, -1 for an empty cell.
  int32_t largest_index(std::size_t c) const { return largest_index_[c]; }
  /// The grid's geometry: cells per axis, the lower corner and the cell edge (m)
  /// along axis a. Cell (kx, ky, kz) is index (kz * dims[1] + ky) * dims[0] + kx.
  const std::array<int, 3>& dims() const { return dims_; }
  double lo(int a) const { return lo_[static_cast<std::size_t>(a)]; }
  double width(int a) const { return width_[static_cast<std::size_t>(a)]; }
  /// Particle indices ordered by cell: the order used to sort the store for locality.
  const std::vector<int64_t>& cell_order() const { return sorted_; }

 private:
  int neighbor_cells(std::size_t c, std::array<std::size_t, 27>& out) const;
  void tabulate_runs();

  std::array<int, 3> dims_{0, 0, 0};
  std::array<double, 3> lo_{0, 0, 0}, width_{0, 0, 0};
  std::vector<uint32_t> run_start_;  // per cell + 1, into runs_
  std::vector<Run> runs_;
  std::vector<int32_t> largest_index_;  // per cell
  std::array<bool, 3> periodic_{false, false, false};
  std::vector<std::size_t> particle_cell_;
  std::vector<std::size_t> cell_start_;
  std::vector<int64_t> sorted_;
};

}  // namespace dilatant
