#pragma once
// What happens to a block of particles once every force task that reads it has
// summed its pair forces: the rest of the step, in LIGGGHTS's order (docs/physics.md
// section 5) — the pair forces it receives as j from earlier tasks, gravity, the
// walls, the half kick(s) and, within a run, the next step's drift (and its part of
// the skin check: NeighborList::widen_block).
// Each part is its own loop over the block (128 particles, in L1), so that the
// plain ones vectorise. Each particle gets the same arithmetic whichever thread
// finishes it, so the bytes do not depend on the thread count.
#include <cstddef>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/force_settings.hpp"
#include "dilatant/engine/force_task_plan.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/engine/particle_rows.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/engine/wall_contacts.hpp"

namespace dilatant {

/// What a force evaluation does besides the forces.
enum class ForcePass {
  setup,       // a new run's first forces: histories not advanced, no kick
  last_step,   // a run's last step: the second half kick; contact forces kept for output
  within_run,  // a step inside a run: the second half kick, then the next step's first
               // half kick, drift and skin check (one pass over the particles per step)
};

class BlockFinisher {
 public:
  /// Everything a block's particles need; referenced, not copied.
  struct Parts {
    ParticleStore& store;
    ParticleRows& rows;  // copied where the block drifts
    NeighborList& neighbors;  // the skin check keeps its per-block bounds there
    const ForceTaskPlan& tasks;
    const PairContacts& pairs;
    const std::vector<Wall>& walls;
    WallContacts& wall_contacts;
    const ForceSettings& settings;
    Vec3d gravity;
    const double* kick_v;  // per particle: dt/2m (0: kinematic)
    const double* kick_w;  // per particle: dt/2I (0: kinematic)
  };
  /// With `kinematic_drift_deferred` (within_run only) the kinematic particles do not
  /// drift here: a KinematicControl sets their velocities after the pass first.
  BlockFinisher(const Parts& parts, ForcePass pass, bool kinematic_drift_deferred = false)
      : p_(parts), pass_(pass), kinematic_drift_deferred_(kinematic_drift_deferred) {}

  /// Finishes particles [begin, end); `shared`: other tasks read the block, so some
  /// of its particles may receive forces from earlier tasks. Within a run, the
  /// block's skin-check bounds take in the next step's drift.
  void operator()(std::size_t begin, std::size_t end, bool shared) const;

 private:
  void add_remote_pair_forces(std::size_t begin, std::size_t end) const;

  Parts p_;
  ForcePass pass_;
  bool kinematic_drift_deferred_;
};

}  // namespace dilatant
