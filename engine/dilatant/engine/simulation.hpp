#pragma once
// One DEM run: particles, walls and contact state advanced by velocity Verlet in
// the step order of LIGGGHTS (docs/physics.md section 5):
//   1. half kick + drift (kinematic particles and translating walls move at their velocity)
//   2. neighbour rebuild once the skin check fails (NeighborList: sort for locality, carry histories)
//   3. forces: pairs, then gravity, then walls
//   4. half kick
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/block_finisher.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/id_index.hpp"
#include "dilatant/engine/kinematic_control.hpp"
#include "dilatant/engine/force_settings.hpp"
#include "dilatant/engine/force_task_plan.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/engine/particle_rows.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/engine/wall_contacts.hpp"
#include "dilatant/kernels/material.hpp"

namespace dilatant {

/// The run's settings: the contact loops' (ForceSettings: model, contact switches,
/// use_simd, timestep, max_overlap_fraction) and the rest.
struct SimulationSettings : ForceSettings {
  double skin = 1e-4;              // m
  Vec3d gravity{0, 0, 0};          // m/s^2
  int threads = 1;
  int reorder_every = 10;          // sort particles by cell every this many rebuilds (0: never)
  int health_check_every = 100;    // steps between blow-up checks (also at every rebuild)
};

/// A pair contact or wall contact as handed to output code (ids, not indices).
struct PairContactRecord {
  int64_t id_i, id_j;
  Vec3d force_on_i;  // N
  Vec3d branch;      // x_i - x_j, minimum image (m)
};
struct WallContactRecord {
  int64_t id;
  int wall;
  Vec3d force;  // on the particle (N)
  Vec3d point;  // contact point (m)
};

class Simulation {
 public:
  Simulation(const Domain& domain, std::vector<Material> materials, const SimulationSettings& settings);

  void add_particle(const ParticleInit& p);
  std::size_t add_wall(const Wall& w);

  /// Advances `steps` steps; the first call also computes the initial forces
  /// (without advancing tangential histories, as a new LIGGGHTS run does). A
  /// `control` is applied after every step's forces (kinematic_control.hpp).
  void run(int64_t steps, KinematicControl* control = nullptr);
  /// Computes the initial forces if not yet done; called by run().
  void setup();
  /// Writes everything an exact continuation needs (particles in their current
  /// order, neighbour list, contact histories, walls, step and time) to `path`,
  /// atomically: a temporary file renamed over the old one.
  void save_checkpoint(const std::string& path) const;
  /// Restores a checkpoint into a Simulation constructed with the same domain,
  /// materials, settings and walls, and no particles. Running on from it gives the
  /// same bytes as a run that never stopped.
  void load_checkpoint(const std::string& path);
  /// The same from a reader (tests, fuzzing); every size and index is checked.
  void load_checkpoint(BinaryReader& r);

  /// Forces a neighbour rebuild (and a reorder when `reorder`) at the current state.
  void rebuild(bool reorder);

  ParticleStore& particles() { return store_; }
  const ParticleStore& particles() const { return store_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const Domain& domain() const { return domain_; }
  const SimulationSettings& settings() const { return settings_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const ForceTaskPlan& force_tasks() const { return force_tasks_; }
  const PairContacts& pair_contacts() const { return pairs_; }
  const WallContacts& wall_contacts() const { return wall_contacts_; }
  int64_t step() const { return step_; }
  double time() const { return time_; }
  int threads() const { return scheduler_.threads(); }

  /// Current index of the particle with this id (SimulationError if none has it).
  std::size_t index_of(int64_t id) const;

  std::vector<PairContactRecord> pair_contact_records() const;
  /// How many pairs touch (the size of pair_contact_records, without building it).
  std::size_t pair_contact_count() const;
  std::vector<WallContactRecord> wall_contact_records() const;
  /// Translational plus rotational kinetic energy of free particles (J), summed in index order.
  double kinetic_energy() const;

 private:
  /// Pair, gravity and wall forces, and what `pass` adds (block_finisher.hpp).
  /// With `kinematic_drift_deferred`, the kinematic particles wait for drift_kinematic.
  void compute_forces(ForcePass pass, bool kinematic_drift_deferred = false);
  /// The drift of the kinematic particles alone, and their part of the skin check.
  void drift_kinematic();
  /// First half kick and drift (the skin check follows: NeighborList::needs_rebuild).
  void initial_integrate();
  /// The first half kick and drift of the block [begin, end).
  void kick_and_drift(std::size_t begin, std::size_t end);
  /// Throws SimulationError naming the pair if the last pair forces found an overlap
  /// beyond max_overlap_fraction of the smaller radius.
  void check_overlaps();
  /// Walls that translate move by velocity * dt (at the start of a step).
  void translate_walls();
  /// Bins the particles in cells of at least one interaction range (2 r_max + skin).
  void bin_grid();
  /// The skin check's rule for this run's history mode and walls (NeighborList).
  void choose_skin_rule();
  void check_cell_count() const;
  void check_positions_near_domain(const std::string& context) const;
  void check_health(const char* where);
  void update_index_of_id();
  void update_kick_factors();

  Domain domain_;
  std::vector<Material> materials_;
  std::vector<MaterialPair> material_pairs_;
  SimulationSettings settings_;
  Scheduler scheduler_;
  ParticleStore store_;
  ParticleRows rows_;  // store_'s fields the pair kernels gather, as rows
  std::vector<Wall> walls_;
  CellGrid grid_;
  NeighborList neighbors_;
  ForceTaskPlan force_tasks_;  // built from neighbors_ after each build and load
  PairContacts pairs_;
  WallContacts wall_contacts_;
  IdIndex id_index_;  // particle id -> index in store_
  AlignedVector<double> kick_v_, kick_w_;  // per particle, in store order
  std::vector<std::size_t> kinematic_;     // indices of the kinematic particles
  bool set_up_ = false;
  int64_t step_ = 0;
  double time_ = 0;
};

}  // namespace dilatant
