#include "dilatant/engine/particle_rows.hpp"

namespace dilatant {

void ParticleRows::copy_all(const ParticleStore& p, Scheduler& sched) {
  // Zeroed only when sized anew: the unused entries are never written after that, and
  // copy() overwrites the rest (a run starts with this: one pass, not two).
  if (positions_.size() != position_stride * p.size()) {
    positions_.assign(position_stride * p.size(), 0.0);
    motions_.assign(motion_stride * p.size(), 0.0);
  }
  sched.for_chunks(p.size(), 4096, [&](std::size_t begin, std::size_t end) { copy(p, begin, end); });
}

}  // namespace dilatant
