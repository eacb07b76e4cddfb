#include "dilatant/engine/block_finisher.hpp"

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/integrator.hpp"

namespace dilatant {

void BlockFinisher::add_remote_pair_forces(std::size_t begin, std::size_t end) const {
  ParticleStore& s = p_.store;
  for (std::size_t n = begin; n < end; ++n) {
    if (!p_.tasks.receives_remote_as_j(p_.neighbors, n)) continue;
    Vec3d f = s.force(n), t = s.torque(n);
    p_.pairs.add_remote_as_j(p_.neighbors, p_.tasks, n, f, t);
    s.fx[n] = f.x, s.fy[n] = f.y, s.fz[n] = f.z;
    s.tx[n] = t.x, s.ty[n] = t.y, s.tz[n] = t.z;
  }
}

void BlockFinisher::operator()(std::size_t begin, std::size_t end, bool shared) const {
  // Only a shared block can hold a particle that receives from an earlier task.
  if (shared) add_remote_pair_forces(begin, end);
  const Vec3d& g = p_.gravity;
  if (g.x != 0 || g.y != 0 || g.z != 0) add_gravity(p_.store, g, begin, end);
  if (!p_.walls.empty()) {
    const bool update_history = pass_ != ForcePass::setup;
    const bool record = pass_ != ForcePass::within_run;  // within a run no one reads them
    p_.wall_contacts.apply(p_.walls, p_.settings, p_.store, begin, end, update_history, record);
  }
  switch (pass_) {
    case ForcePass::setup: return;
    case ForcePass::last_step: kick(p_.store, p_.kick_v, p_.kick_w, begin, end); return;
    case ForcePass::within_run: break;
  }
  // This step's last half kick and the next step's first use the same force: one
  // loop, the same two additions. Then the next step's drift and skin check.
  kick<true>(p_.store, p_.kick_v, p_.kick_w, begin, end);
  const double dt = p_.settings.timestep;
  const DisplacementBound step =
      kinematic_drift_deferred_ ? drift_free(p_.store, dt, begin, end) : drift(p_.store, dt, begin, end);
  p_.rows.copy(p_.store, begin, end);  // deferred kinematic ones again when they drift
  p_.neighbors.widen_block(begin, step);
}

}  // namespace dilatant
