#pragma once
// Per-pair contact state (law constants, tangential history) and results for the
// current neighbour list, and the ordered per-particle sum of those results.
#include <cstdint>
#include <vector>

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/kernels/pair_kernel.hpp"

namespace dilatant {

/// A touching pair's history keyed by particle ids, so it survives reordering.
struct CarriedHistory {
  int64_t id_i, id_j;
  Vec3d shear;
};

struct PairForceSettings {
  ContactModel model = ContactModel::hooke;
  ContactSettings contact;
  bool use_simd = true;
  double timestep = 1e-6;
};

class PairContacts {
 public:
  /// Pairs per kernel task: fixed, and a multiple of every SIMD width.
  static constexpr std::size_t chunk = 2048;

  /// The histories of pairs that touched at the last force evaluation (by id).
  std::vector<CarriedHistory> touching_histories(const NeighborList& nl, const ParticleStore& p) const;

  /// Sizes the state for a freshly built list, computes each pair's law constants and
  /// restores the carried histories. `index_of_id` maps ids to current indices.
  void adopt(const NeighborList& nl, const ParticleStore& p, const std::vector<MaterialPair>& materials,
             int material_count, const PairForceSettings& s, const std::vector<CarriedHistory>& carried,
             const std::vector<int64_t>& index_of_id, Scheduler& sched);

  /// Evaluates every pair (results per pair only).
  void compute(const NeighborList& nl, const ParticleStore& p, const MinimumImage& box,
               const PairForceSettings& s, bool update_history, Scheduler& sched);

  /// Force and torque on particle n from all its pairs, summed in a fixed order.
  void sum_on_particle(const NeighborList& nl, std::size_t n, Vec3d& force, Vec3d& torque) const;

  std::size_t size() const { return shear_x.size(); }
  bool touching(std::size_t k) const { return touch[k] != 0.0; }
  Vec3d force(std::size_t k) const { return {fx[k], fy[k], fz[k]}; }
  Vec3d shear(std::size_t k) const { return {shear_x[k], shear_y[k], shear_z[k]}; }

  AlignedVector<double> constants[max_pair_constants];
  AlignedVector<double> friction;
  AlignedVector<double> shear_x, shear_y, shear_z, touch;
  AlignedVector<double> fx, fy, fz, tix, tiy, tiz, tjx, tjy, tjz;

 private:
  PairListView view(const NeighborList& nl);
};

}  // namespace dilatant
