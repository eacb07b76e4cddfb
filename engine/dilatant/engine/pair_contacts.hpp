#pragma once
// Per-slot contact state of the neighbour list (law constants, tangential history,
// whether the pair touches) and the pair forces summed onto particles in a fixed
// order: a particle's contacts as i in slot order, then its contacts as j in slot
// order. That order depends on the list alone, so forces are the same bytes for
// any thread count.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/force_settings.hpp"
#include "dilatant/engine/force_task_plan.hpp"
#include "dilatant/engine/id_index.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/particle_rows.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/task_time_log.hpp"
#include "dilatant/engine/scheduler.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/law_constants.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/kernels/minimum_image.hpp"

namespace dilatant {

/// A touching pair's history keyed by particle ids, so it survives reordering, with
/// its law constants (computed when it first touched). shear is i's side, shear_j
/// j's (its negation unless the pair crosses a periodic boundary, see pair_kernel.hpp).
struct CarriedHistory {
  int64_t id_i, id_j;
  Vec3d shear, shear_j;
  double constants[max_pair_constants];
};
/// The carried histories in slot order, in the chunks they were collected in (joining
/// them would be a serial copy of every record).
using CarriedHistories = std::vector<std::vector<CarriedHistory>>;

class PairContacts {
 public:
  /// The histories to carry across a rebuild (by id): the pairs that touched at the
  /// last force evaluation; with keep_until_rebuild also those that touched since the
  /// last rebuild and kept a non-zero shear after separating (LIGGGHTS 3.8 stores every
  /// pair whose contact flag is set).
  CarriedHistories touching_histories(const NeighborList& nl, const ParticleStore& p, HistoryMode mode,
                                      Scheduler& sched) const;

  /// Sizes the state for a freshly built list and restores the carried histories
  /// with their law constants; the other pairs get theirs when they first touch
  /// (compute), so the pow of the constants runs once per contact, not per slot and
  /// rebuild. `index_of_id` maps ids to current indices. With
  /// keep_until_rebuild a history is restored only if the pair overlaps in the current
  /// positions, as LIGGGHTS 3.8's neighbour build does (neigh_gran.cpp); others start
  /// from zero.
  void adopt(const NeighborList& nl, const ParticleStore& p, const ParticleRows& rows, const MinimumImage& box, const ForceSettings& s,
             const CarriedHistories& carried, const IdIndex& index_of_id,
             Scheduler& sched);

  /// The same state as touching_histories before the build and adopt after it, for a
  /// rebuild after which every particle kept its index (no reorder): each particle's
  /// old row (nl.previous_j()) and new row are both sorted by j, so one merge per row
  /// finds every pair's old slot, with no records, ids or searches.
  void adopt_same_indices(const NeighborList& nl, const ParticleStore& p, const ParticleRows& rows,
                          const MinimumImage& box,
                          const ForceSettings& s, Scheduler& sched);

  /// The combined materials, material_count^2 of them (a, b at a * count + b).
  void set_materials(const std::vector<MaterialPair>& materials, int material_count) {
    materials_ = materials;
    material_count_ = material_count;
  }

  /// Evaluates every touching pair, task by task of `plan` (built for nl), reading
  /// each pair's j from `rows` (which must equal p). Each
  /// particle's contacts with partners in its own task are summed into p.f and p.t
  /// (overwritten first), in slot order; what a particle receives from pairs of
  /// earlier tasks waits for add_remote_as_j. With record_forces, each touching
  /// slot's force is kept for force(k) (output). task_done(t), if given, runs on
  /// task t's thread once its sums are stored.
  void compute(const NeighborList& nl, const ForceTaskPlan& plan, ParticleStore& p, const ParticleRows& rows,
               const MinimumImage& box,
               const ForceSettings& s, bool update_history, bool record_forces, Scheduler& sched,
               const std::function<void(std::size_t task)>& task_done = {});

  /// Stores the touching contacts' histories by slot (shear(k), touching_histories,
  /// save read them there): a pass with record_forces does it itself; within a run the
  /// slots fall behind (the contacts keep theirs compacted), so a rebuild calls it first.
  void sync_histories(Scheduler& sched);

  /// Checkpointing: the per-slot state the next step reads, exactly. Left out: the
  /// forces kept for output (force(k): every frame follows a recording pass) and the
  /// j-side sums (each is rewritten by its pair's task before its block reads it, and
  /// zero while the pair does not touch), which start as zero after a load.
  void save(BinaryWriter& w) const;
  /// Checks every array against `slots` and the sizes `s` gives them. A checkpoint of
  /// `version` 5 also holds the forces and j-side sums: read, checked, and dropped.
  void load(BinaryReader& r, std::size_t slots, const ForceSettings& s, uint32_t version);

  /// Adds to force/torque what particle n receives as j from pairs of earlier
  /// tasks of `plan`, in column order: one contiguous run, zero for pairs not
  /// touching.
  void add_remote_as_j(const NeighborList& nl, const ForceTaskPlan& plan, std::size_t n, Vec3d& force,
                       Vec3d& torque) const {
    Vec3d f = force, t = torque;
    const std::size_t end = plan.remote_column_end(n);
    for (std::size_t m = nl.column_begin(n); m < end; ++m) {
      const JSide& c = j_side_[m];
      f.x += c.force[0], f.y += c.force[1], f.z += c.force[2];
      t.x += c.torque[0], t.y += c.torque[1], t.z += c.torque[2];
    }
    force = f, torque = t;
  }

  /// The first slot (in slot order) whose overlap exceeded max_overlap_fraction of the
  /// smaller radius at the last compute, or -1.
  int64_t too_deep() const { return too_deep_; }

  std::size_t size() const { return flag_.size(); }
  bool touching(std::size_t k) const { return flag_[k] != 0; }
  // shear(k) and shear_j(k): as of the last pass with record_forces or sync_histories.
  /// Force on i of a touching slot (N), as of the last compute with record_forces
  /// (zero after a checkpoint is loaded, until the next such compute).
  Vec3d force(std::size_t k) const { return {force_x_[k], force_y_[k], force_z_[k]}; }
  Vec3d shear(std::size_t k) const { return {shear_x_[k], shear_y_[k], shear_z_[k]}; }
  /// j's side of the history: its own for a two-sided periodic pair, else -shear(k).
  Vec3d shear_j(std::size_t k) const {
    return two_sided_ ? Vec3d{shear_jx_[k], shear_jy_[k], shear_jz_[k]}
                      : Vec3d{-shear_x_[k], -shear_y_[k], -shear_z_[k]};
  }

 private:
  /// Sizes the per-slot state for n slots, contents left to the caller; returns the
  /// law's constant count.
  int size_state(std::size_t n, const ForceSettings& s);
  /// Slot k as a pair that has not touched since the build.
  void clear_slot(std::size_t k, const NeighborList& nl, const ParticleStore& p, int constant_count) {
    shear_x_[k] = shear_y_[k] = shear_z_[k] = force_x_[k] = force_y_[k] = force_z_[k] = 0;
    if (two_sided_) shear_jx_[k] = shear_jy_[k] = shear_jz_[k] = 0;
    j_side_[k] = JSide{};  // by column position: every one is cleared once
    flag_[k] = 0;
    for (int q = 0; q < constant_count; ++q) constants_[q][k] = 0;  // set on first touch
    if (material_count_ > 1) {
      const auto a = static_cast<std::size_t>(nl.i()[k]), b = static_cast<std::size_t>(nl.j()[k]);
      friction_[k] = materials_[static_cast<std::size_t>(p.material[a] * material_count_ + p.material[b])].friction;
    }
  }
  /// The law constants of slot k, from its particles and materials (docs/physics.md).
  void set_law_constants(std::size_t k, const NeighborList& nl, const ParticleStore& p, const ForceSettings& s);

  // The combined materials (set_materials).
  std::vector<MaterialPair> materials_;
  int material_count_ = 0;
  // Per slot: state that persists between steps. constants_ are valid for slots that
  // have touched since the last rebuild (or were carried over as touching).
  UninitializedVector<double> constants_[max_pair_constants];
  UninitializedVector<double> friction_;
  UninitializedVector<double> shear_x_, shear_y_, shear_z_;
  // j's side of the history (PairStateView::shear_jx): -shear except for pairs that
  // cross a periodic boundary, which LIGGGHTS evaluates from each side.
  UninitializedVector<double> shear_jx_, shear_jy_, shear_jz_;  // empty unless two-sided
  bool two_sided_ = false;  // ForceSettings::two_sided_periodic_pairs, as of the last sizing
  UninitializedVector<uint8_t> flag_;
  UninitializedVector<double> force_x_, force_y_, force_z_;  // on i, while touching (for output)
  // What particle j receives from pairs of earlier tasks, in the neighbour list's
  // column order so that a particle's entries are contiguous; zero while not touching.
  struct JSide {
    double force[3], torque[3];
  };
  UninitializedVector<JSide> j_side_;
  int64_t too_deep_ = -1;
  // When the force tasks ran, for DILATANT_TASK_TIMES (null without it); copies share it.
  std::shared_ptr<TaskTimeLog> task_times_ = TaskTimeLog::from_environment();

  // The touching contacts' state, compacted: task t's contacts in slot order at
  // [table_begin_[t], + table_count_[t]) of table_[current_] (table_begin_[t] is the
  // task's first slot, so any count fits), read and written by the kernel with plain
  // vector loads and stores instead of gathers and scatters by slot (the planar-wall
  // box 1.1x; bench/results/2026-12-22-contact-table-amd-epyc-zen5.md). Each pass reads
  // the previous pass's table and writes the other copy: the touching set changes by
  // about 1 % of the contacts per step. The per-slot arrays above hold the histories of
  // the slots not touching, and everyone's after sync_histories. No table (empty
  // table_begin_) after a rebuild or a load: the next pass reads every contact's state
  // from the slots.
  struct ContactTable {
    UninitializedVector<int32_t> slot;
    UninitializedVector<double> shear[3];
    UninitializedVector<double> constants[max_pair_constants];
  };
  ContactTable table_[2];
  int current_ = 0;
  /// The histories of table t's contacts [begin, begin + count) into their slots.
  void histories_to_slots(const ContactTable& t, std::size_t begin, std::size_t count);
  std::vector<std::size_t> table_begin_, table_count_;

  // The previous list's per-slot histories, which adopt_same_indices merges from: kept
  // (stale) until the next rebuild reuses their storage for the new list's, so that a
  // rebuild writes into memory already mapped. Freed and allocated afresh, the 53,125-
  // sphere hopper's 15 MB took a page fault per 4 KB at every rebuild (its merge 5.3 ms
  // then, 4.1 now). The peak is unchanged: both lists' histories coexist during the merge.
  struct SlotHistories {
    UninitializedVector<double> constants[max_pair_constants];
    UninitializedVector<double> shear_x, shear_y, shear_z, shear_jx, shear_jy, shear_jz;
    UninitializedVector<uint8_t> flag;
  };
  SlotHistories previous_;
};

}  // namespace dilatant
