#pragma once
// Verlet pair list with a skin, built from a cell grid. Each unordered pair is
// stored once (i < j in the current index order), grouped by i (rows); a transposed
// index lists, per particle, the pairs where it is j. Pairs of two kinematic
// particles are left out: they never exert forces that matter.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"

namespace dilatant {

class NeighborList {
 public:
  /// Particles per build task; fixed so that the list is the same for any thread count.
  static constexpr std::size_t chunk = 128;        // particles per task of the build

  /// Builds the list for the particles as binned in `grid` (pair if |x_ij| <= r_i + r_j + skin).
  void build(const ParticleStore& p, const Domain& domain, const CellGrid& grid, double skin, Scheduler& s);

  /// Checkpointing: the list, its build positions and its build count, exactly.
  void save(BinaryWriter& w) const;
  /// Checks every size and index against `particles` (a corrupt file is an error).
  void load(BinaryReader& r, std::size_t particles);

  /// True when a particle in [begin, end) has moved more than skin/2 since the
  /// last build (or the list was never built for these particles).
  bool moved_beyond_half_skin(const ParticleStore& p, std::size_t begin, std::size_t end) const;
  /// For particles drifted after their block's moved_in_block (the kinematic ones
  /// under a KinematicControl): whether one of `indices` has moved beyond half the
  /// skin, measured, and their blocks' bounds raised to cover them, so that later
  /// checks of those blocks stay exact.
  bool moved_after_block_check(const ParticleStore& p, const std::vector<std::size_t>& indices);

  /// Particles per block of moved_in_block's bound.
  static constexpr std::size_t check_block = 128;
  /// The same answer as moved_beyond_half_skin for the block [begin, end) (begin a
  /// multiple of check_block, the blocks the same at every call), after a step that
  /// moved no particle of it by more than `step`. It keeps a bound on the block's
  /// displacement since the build (the last one it measured plus the steps since)
  /// and measures again only when the bound reaches skin/2: early in a list's life
  /// most blocks skip the pass over the build positions.
  bool moved_in_block(const ParticleStore& p, std::size_t begin, std::size_t end, double step);

  std::size_t pair_count() const { return i_.size(); }
  /// The particles the list was built for (0 before the first build).
  std::size_t particle_count() const { return row_start_.empty() ? 0 : row_start_.size() - 1; }
  std::size_t builds() const { return builds_; }

  /// Slot k pairs particles i()[k] < j()[k]. Raw arrays, for the kernels' loops.
  const int32_t* i() const { return i_.data(); }
  const int32_t* j() const { return j_.data(); }
  /// The slots of particle n as i, [row_begin(n), row_end(n)), sorted by j.
  std::size_t row_begin(std::size_t n) const { return static_cast<std::size_t>(row_start_[n]); }
  std::size_t row_end(std::size_t n) const { return static_cast<std::size_t>(row_start_[n + 1]); }
  /// The rows as they were before the last build (none before the second), in the
  /// same form: where the particles kept their indices, a pair's old slot is found
  /// by merging rows.
  const int32_t* previous_j() const { return previous_j_.data(); }
  std::size_t previous_row_begin(std::size_t n) const { return static_cast<std::size_t>(previous_row_start_[n]); }
  std::size_t previous_row_end(std::size_t n) const { return static_cast<std::size_t>(previous_row_start_[n + 1]); }
  /// The slots of particle n as j: column_slots()[m] for m in [column_begin(n),
  /// column_end(n)), ascending; column_of_slot()[k] is where slot k stands there.
  std::size_t column_begin(std::size_t n) const { return static_cast<std::size_t>(column_start_[n]); }
  std::size_t column_end(std::size_t n) const { return static_cast<std::size_t>(column_start_[n + 1]); }
  const int32_t* column_slots() const { return column_slots_.data(); }
  const int32_t* column_of_slot() const { return column_of_slot_.data(); }

 private:
  // The phases of build, in order.
  /// Copies positions, radii, indices and whether free into scratch_, in cell order.
  void copy_in_cell_order(const ParticleStore& p, const CellGrid& grid, Scheduler& s);
  /// Each particle's partners j > i, sorted: the SIMD stencil search, by chunk.
  void find_partners(const ParticleStore& p, const Domain& domain, const CellGrid& grid, double skin, Scheduler& s);
  /// The chunks' rows joined into i, j and row_start.
  void join_rows(std::size_t n, Scheduler& s);
  /// The columns, from the rows.
  void transpose(std::size_t n);
  /// The positions the skin check measures against.
  void keep_build_positions(const ParticleStore& p, Scheduler& s);

  /// The largest |x - x0|^2 of [begin, end) since the build; NaN if one is NaN.
  double largest_displacement_sq(const ParticleStore& p, std::size_t begin, std::size_t end) const;

  AlignedVector<int32_t> i_, j_;      // per slot
  std::vector<int64_t> row_start_;    // per particle + 1
  AlignedVector<int32_t> previous_j_;
  std::vector<int64_t> previous_row_start_;
  std::vector<int64_t> column_start_;  // per particle + 1, into column_slots_
  std::vector<int32_t> column_slots_;
  std::vector<int32_t> column_of_slot_;  // per slot

  // The build's working arrays, kept so that a rebuild neither allocates nor zeroes
  // them: the particles in cell order, the row lengths, each chunk's rows.
  struct Scratch {
    AlignedVector<double> x, y, z, r, key, free;
    AlignedVector<int32_t> index;
    std::vector<int64_t> count;
    std::vector<std::vector<int32_t>> rows;
  } scratch_;

  double skin_ = 0;
  std::size_t builds_ = 0;
  AlignedVector<double> x0_, y0_, z0_;
  std::vector<double> block_bound_;  // per check_block: displacement bound since the build (m)
};

}  // namespace dilatant
