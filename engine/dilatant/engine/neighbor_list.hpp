#pragma once
// Verlet pair list with a skin, built from a cell grid. Each unordered pair is
// stored once (i < j in the current index order), grouped by i (rows); a transposed
// index lists, per particle, the pairs where it is j. Pairs of two kinematic
// particles are left out: they never exert forces that matter.
#include <cstddef>
#include <cstdint>
#include <utility>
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
  static constexpr std::size_t chunk = 512;        // particles per task of the build

  /// Builds the list for the particles as binned in `grid` (pair if |x_ij| <= r_i + r_j + skin).
  void build(const ParticleStore& p, const Domain& domain, const CellGrid& grid, double skin, Scheduler& s);

  /// Checkpointing: the list, its build positions and its build count, exactly.
  void save(BinaryWriter& w) const;
  void load(BinaryReader& r);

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

  std::size_t pair_count() const { return i.size(); }
  std::size_t builds() const { return builds_; }

  /// Pair slots per force task, at most about; tasks are whole rows (see task_start).
  /// Large enough that most pairs have both particles in one task (see
  /// column_remote_end). The task count is rounded up to a multiple of
  /// task_multiple, so that 2 or 4 threads get equal shares of a small system, and
  /// so that when one core runs slower (a busy SMT sibling, a lower clock) the other
  /// can take over whole tasks: with 4 tasks it could take at most one of the slow
  /// thread's two (measured: 8 tasks 1.14x on 2 threads with one thread 1.67x
  /// slower, 0.98x with both at full speed).
  static constexpr std::size_t task_slots = 8192;
  static constexpr std::size_t task_multiple = 8;

  AlignedVector<int32_t> i, j;       // slot k pairs particles i[k] < j[k]
  std::vector<int64_t> row_start;    // slots of particle n as i: [row_start[n], row_start[n+1])
  // The rows as they were before the last build (empty before the second): where the
  // particles kept their indices, a pair's old slot is found by merging rows.
  AlignedVector<int32_t> previous_j;
  std::vector<int64_t> previous_row_start;
  std::vector<int64_t> column_start; // slots of particle n as j: column_slots[column_start[n] ...]
  std::vector<int32_t> column_slots;
  std::vector<int32_t> column_of_slot;  // where slot k stands in column_slots
  std::vector<int64_t> column_remote_end;  // column entries of n from earlier tasks:
                                           // [column_start[n], column_remote_end[n])
  std::vector<std::size_t> task_start;  // particle ranges [task_start[t], task_start[t+1]) of
                                        // about equal slot counts; fixed by the list alone

  /// Blocks of check_block particles: block b holds [b * check_block, (b + 1) * check_block).
  /// A block is shared when more than one force task reads its particles: one of
  /// them is j of a pair of an earlier task, or the block straddles two tasks. Only
  /// its own task reads an unshared block, so once that task's forces are summed the
  /// block can be integrated while other tasks still run; a shared block, once all
  /// the tasks that read it are done.
  std::vector<uint8_t> block_shared;
  std::vector<std::size_t> shared_blocks;  // their indices, ascending
  std::vector<int32_t> shared_readers;     // per shared block: how many tasks read it
  /// The shared blocks task t reads (positions in shared_blocks):
  /// task_shared[task_shared_start[t] ...task_shared_start[t + 1]).
  std::vector<std::size_t> task_shared_start;
  std::vector<int32_t> task_shared;
  /// The whole blocks within task t: [first, second).
  std::pair<std::size_t, std::size_t> task_blocks(std::size_t t) const {
    const std::size_t n = task_start.back(), end = task_start[t + 1];
    return {(task_start[t] + check_block - 1) / check_block,
            end == n ? (n + check_block - 1) / check_block : end / check_block};
  }

 private:
  /// The largest |x - x0|^2 of [begin, end) since the build; NaN if one is NaN.
  double largest_displacement_sq(const ParticleStore& p, std::size_t begin, std::size_t end) const;

  void mark_shared_blocks(Scheduler& s);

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
