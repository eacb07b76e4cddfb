#pragma once
// Particle-wall contacts through a candidate list, as pair contacts go through the
// neighbour list. At each neighbour rebuild every wall lists the free particles
// within r + margin of it, found through the cell grid (only the cells near the
// wall are searched), and every step evaluates those candidates only: the cost
// grows with the particles near walls, not with particles x walls.
//
// The candidates are kept as rows by particle (a particle's walls ascending), so
// that each particle sums its wall forces in wall order, as a loop over all walls
// would. One tangential history per candidate, zeroed on separation (LIGGGHTS fix
// wall/gran), carried across rebuilds and reorders by merging a particle's old and
// new rows. The law is the pairs' contact_response with R* = r and m* = m,
// evaluated in SIMD batches.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/force_settings.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/kernels/material.hpp"

namespace dilatant {

class WallContacts {
 public:
  /// How far beyond contact a particle is listed, in skins. Between two pair
  /// rebuilds a particle moves at most a skin from its build position (the skin
  /// check, neighbor_list.hpp), so a list refreshed in between (refresh_if_moved)
  /// sees it up to two skins away from where it stood, and a translating wall may
  /// move skin/2 before its list is refreshed: 2.5 skins in all, for every wall (one
  /// rule; the extra candidates are few, and they only ever add zero forces).
  static constexpr double margin_in_skins = 2.5;

  /// The combined materials, material_count^2 of them (particle a, wall b at a * count + b).
  void set_materials(const std::vector<MaterialPair>& materials, int material_count) {
    materials_ = materials;
    material_count_ = material_count;
  }

  /// Lists every wall's candidates at the current positions and carries each
  /// particle's state over from the previous list. `order` (new index n held old
  /// index order[n]) follows a reorder of the store; null when indices are unchanged.
  /// `grid` bins the particles as they stood within a skin of here.
  void build(const std::vector<Wall>& walls, const ParticleStore& p, const CellGrid& grid, double skin,
             const std::vector<std::size_t>* order);
  /// Lists the candidates again (indices unchanged) if a translating wall has moved
  /// more than skin/2 since the list was made; whether it did.
  bool refresh_if_moved(const std::vector<Wall>& walls, const ParticleStore& p, const CellGrid& grid);

  /// Adds the wall forces on the free particles of [begin, end) to p.f and p.t,
  /// each particle's in wall order. With record, each contact's force and point are
  /// kept for output (force(k), point(k)). Blocks of particles may run concurrently:
  /// a block writes only its own particles' rows.
  void apply(const std::vector<Wall>& walls, const ForceSettings& s, ParticleStore& p, std::size_t begin,
             std::size_t end, bool update_history, bool record);

  /// Checkpointing: the list and every candidate's state, exactly.
  void save(BinaryWriter& w) const;
  void load(BinaryReader& r, std::size_t walls, std::size_t particles);

  /// The candidates of particle n: slots [row_begin(n), row_end(n)).
  std::size_t row_begin(std::size_t n) const { return static_cast<std::size_t>(row_start_[n]); }
  std::size_t row_end(std::size_t n) const { return static_cast<std::size_t>(row_start_[n + 1]); }
  std::size_t size() const { return wall_.size(); }
  int wall(std::size_t k) const { return wall_[k]; }
  bool touching(std::size_t k) const { return flag_[k] != 0; }
  /// As of the last apply with record (N on the particle; m).
  Vec3d force(std::size_t k) const { return {force_x_[k], force_y_[k], force_z_[k]}; }
  Vec3d point(std::size_t k) const { return {point_x_[k], point_y_[k], point_z_[k]}; }
  Vec3d shear(std::size_t k) const { return {shear_x_[k], shear_y_[k], shear_z_[k]}; }

 private:
  template <class F> void for_each_slot_array(F&& f);
  /// particle_ from row_start_.
  void index_particles();
  /// Appends to found[w] the free particles within r + margin of wall w.
  void find_candidates(const std::vector<Wall>& walls, const ParticleStore& p, const CellGrid& grid,
                       std::vector<std::vector<int32_t>>& found) const;
  template <class Law>
  void apply_law(const std::vector<Wall>& walls, const ForceSettings& s, ParticleStore& p, std::size_t begin,
                 std::size_t end, bool update_history, bool record);

  std::vector<MaterialPair> materials_;
  int material_count_ = 0;
  double skin_ = 0;
  std::vector<Vec3d> origin_at_build_;  // per wall, where it stood when the list was made

  std::vector<int64_t> row_start_;  // per particle + 1
  // Per candidate slot.
  AlignedVector<int32_t> particle_;  // the row's particle, from row_start_ (not saved)
  AlignedVector<int32_t> wall_;
  AlignedVector<double> shear_x_, shear_y_, shear_z_;
  AlignedVector<uint8_t> flag_;            // touching at the last apply
  AlignedVector<uint8_t> constants_ready_;  // the law constants below are set
  AlignedVector<double> constants_;        // max_pair_constants per slot: they depend
                                           // only on the particle and the wall's material
  AlignedVector<double> force_x_, force_y_, force_z_, point_x_, point_y_, point_z_;
};

}  // namespace dilatant
