#pragma once
// Particle-wall contacts: one tangential history per particle per wall (zeroed on
// separation, as LIGGGHTS fix wall/gran does), evaluated with the same contact law
// as particle pairs, with R* = r_i and m* = m_i.
#include <cstddef>
#include <vector>

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/wall.hpp"

namespace dilatant {

class WallContacts {
 public:
  /// Makes room for `particles` particles on each of `walls` walls.
  void resize(std::size_t walls, std::size_t particles);
  /// Follows a reordering of the particle store (new index n holds old order[n]).
  void permute(const std::vector<std::size_t>& order);

  /// Checkpointing: every wall's per-particle state, exactly.
  void save(BinaryWriter& w) const;
  void load(BinaryReader& r);

  /// Adds the forces of all walls on free particle n to force/torque, wall by wall.
  void apply(const std::vector<Wall>& walls, const std::vector<MaterialPair>& materials, int material_count,
             const PairForceSettings& s, const ParticleStore& p, std::size_t n, bool update_history,
             Vec3d& force, Vec3d& torque);

  struct State {
    AlignedVector<double> shear_x, shear_y, shear_z;
    AlignedVector<double> fx, fy, fz;  // last force on the particle
    AlignedVector<double> px, py, pz;  // last contact point
    AlignedVector<char> touching;
    // The law's constants depend only on the particle and the wall's material, so they
    // are computed at a contact's first step and reused (not checkpointed: a restart or a
    // reorder recomputes them, with the same bits).
    AlignedVector<double> law_constants;  // max_pair_constants per particle
    AlignedVector<char> law_constants_ready;
  };
  const std::vector<State>& states() const { return state_; }

 private:
  std::vector<State> state_;
};

}  // namespace dilatant
