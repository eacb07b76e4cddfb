#pragma once
// Verlet pair list with a skin, built from a cell grid. Each unordered pair is
// stored once (i < j in the current index order), grouped by i (rows); a transposed
// index lists, per particle, the pairs where it is j. Pairs of two kinematic
// particles are left out: they never exert forces that matter.
#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/integrator.hpp"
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

  // The skin check. The list holds every pair within r_i + r_j + skin at the build;
  // it stays complete while no two particles have come closer by more than the skin,
  // i.e. while |dx_i - dx_j| <= skin for every pair of displacements since the build.
  // Either of two conditions ensures it:
  //   (a) every |dx_i| <= skin/2 (the classic test), or
  //   (b) sum over axes a of R_a^2 <= skin^2, with R_a the range of the displacements
  //       along a, 0 included: [min(0, min_i dx_ia), max(0, max_i dx_ia)].
  // In a sheared or falling packing the displacements along the flow range from 0
  // to the fastest particle's, so (b) holds about twice as long as (a). Both keep
  // every |dx_i| <= skin (walls list their candidates with that margin). Without
  // walls a third condition may hold much longer in a shear flow, where neighbours
  // move alike however fast the flow:
  //   (c) every |dx_i| <= local_reach * skin, and for every pair of check blocks A, B
  //       that were within 2 r_max + skin + 2 local_reach skin of each other at the
  //       build (their particles' bounding boxes, over the bounded axes), the ranges
  //       of the displacements over A and B together satisfy sum_a R_a^2 <= skin^2.
  //   A pair of blocks further apart cannot meet: each particle moved at most
  //   local_reach skins. (c) is tried only when the blocks are compact (the particles
  //   in cell order, at most near_pairs_per_block near blocks each on average).
  // The list is rebuilt when every condition in use fails. Where the physics depends
  // on when lists are rebuilt (LIGGGHTS's history kept until a rebuild), only (a) is
  // used, as LIGGGHTS does.
  enum class SkinRule { half_skin, half_skin_or_ranges, half_skin_or_ranges_or_local };
  void set_skin_rule(SkinRule rule) { rule_ = rule; }
  SkinRule skin_rule() const { return rule_; }
  static constexpr double local_reach = 8;
  static constexpr std::size_t near_pairs_per_block = 32;
  /// Which axes are periodic (condition (c) measures the blocks' distances along the
  /// others only); the domain's, set once.
  void set_periodic(const std::array<bool, 3>& periodic) { periodic_ = periodic, near_ready_ = false; }

  /// Particles per block of the skin check's bounds.
  static constexpr std::size_t check_block = 128;
  /// Widens the bounds of the block starting at `begin` (a multiple of
  /// check_block; the blocks the same at every call) by what one drift moved it.
  void widen_block(std::size_t begin, const DisplacementBound& step);
  /// For particles drifted after their block was widened (the kinematic ones under
  /// a KinematicControl): their displacements, measured, join their blocks' bounds.
  void include_displacements(const ParticleStore& p, const std::vector<std::size_t>& indices);
  /// Whether the list must be rebuilt: exactly whether (a) and (b) both fail for the
  /// current positions (or the list was never built for these particles, or a
  /// displacement is NaN). The blocks' bounds decide alone while they prove (a) or
  /// (b); otherwise every displacement is measured (in parallel chunks), which also
  /// makes the bounds exact again. Early in a list's life no step measures.
  bool needs_rebuild(const ParticleStore& p, Scheduler& s);
  /// The same answer from the displacements alone, without the bounds (tests).
  bool beyond_skin(const ParticleStore& p) const;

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

  /// The displacements since the build, summarised: per axis the least and largest,
  /// and the largest |dx|^2; NaN if one is NaN.
  struct Displacements {
    double lo[3], hi[3];
    double length_sq;
  };
  Displacements measure(const ParticleStore& p, std::size_t begin, std::size_t end) const;
  /// Conditions (a) and (b) both fail for these displacements (NaN: they fail).
  bool both_fail(const Displacements& d, double margin) const;
  /// The same for blocks measured apart, joined (0 included in every range), with
  /// condition (c) over the same blocks where it is in use.
  bool beyond_skin(const std::vector<Displacements>& measured) const;
  /// Condition (c) for per-block displacements (bounds, or measurements as bounds);
  /// `margin` as in both_fail. Needs find_near_pairs.
  bool local_holds(const std::vector<DisplacementBound>& blocks, double margin) const;
  /// The pairs of blocks condition (c) compares, from the build positions and the
  /// radii: found at the first check after a build or load (the same in both), kept.
  void find_near_pairs(const ParticleStore& p) const;
  /// A block's measurement as the bound needs_rebuild keeps.
  static DisplacementBound bound_of(const Displacements& m);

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
  SkinRule rule_ = SkinRule::half_skin_or_ranges;
  std::size_t builds_ = 0;
  AlignedVector<double> x0_, y0_, z0_;
  std::vector<DisplacementBound> block_bound_;  // per check_block, since the build (m)
  std::array<bool, 3> periodic_{{true, true, true}};
  // Condition (c)'s block pairs: a cache of the build positions and radii.
  mutable bool near_ready_ = false;   // near_ found for the current build positions
  mutable bool local_usable_ = false;  // condition (c) applies to this build (compact blocks)
  mutable std::vector<std::pair<int32_t, int32_t>> near_;  // block pairs A <= B
};

}  // namespace dilatant
