#pragma once
// Structure-of-arrays particle store. One array per scalar field; vectors are
// three arrays. The store knows nothing about contacts or scheduling.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/binary_stream.hpp"

namespace dilatant {

/// Free particles are integrated; kinematic ones (wall particles) move at the
/// velocity the scenario prescribes (zero: frozen) and count as infinitely heavy.
enum class Group : uint8_t { free = 0, kinematic = 1 };

struct ParticleInit {
  int64_t id = 0;
  Vec3d position{0, 0, 0};
  Vec3d velocity{0, 0, 0};
  Vec3d angular_velocity{0, 0, 0};
  double radius = 0;
  int material = 0;
  Group group = Group::free;
  double mass = 0;  // kg; 0: from the radius and the material density
};

class ParticleStore {
 public:
  std::size_t size() const { return id.size(); }

  /// Appends a particle; unless given, its mass comes from its radius and `density`.
  void add(const ParticleInit& p, double density);

  /// Reorders every field: new index n holds old particle order[n].
  void permute(const std::vector<std::size_t>& order);

  /// Checkpointing: every field in the current order, exactly.
  void save(BinaryWriter& w) const;
  void load(BinaryReader& r);

  Vec3d position(std::size_t n) const { return {x[n], y[n], z[n]}; }
  Vec3d velocity(std::size_t n) const { return {vx[n], vy[n], vz[n]}; }
  Vec3d angular_velocity(std::size_t n) const { return {wx[n], wy[n], wz[n]}; }
  Vec3d force(std::size_t n) const { return {fx[n], fy[n], fz[n]}; }
  Vec3d torque(std::size_t n) const { return {tx[n], ty[n], tz[n]}; }
  bool is_free(std::size_t n) const { return group[n] == Group::free; }

  AlignedVector<int64_t> id;
  AlignedVector<double> x, y, z;
  AlignedVector<double> vx, vy, vz;
  AlignedVector<double> wx, wy, wz;
  AlignedVector<double> fx, fy, fz;
  AlignedVector<double> tx, ty, tz;
  AlignedVector<double> radius, mass;
  AlignedVector<double> inertia;  // 0.4 m r^2, solid sphere. The integrator divides by m
                                  // and r^2 m as fix nve/sphere does, so no inverses are kept.
  AlignedVector<int32_t> material;
  AlignedVector<Group> group;

 private:
  template <class F> void for_each_field(F&& f);
  template <class F> void for_each_field(F&& f) const;
};

}  // namespace dilatant
