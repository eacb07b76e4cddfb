#pragma once
// Structure-of-arrays particle store. One array per scalar field; vectors are
// three arrays. The store knows nothing about contacts or scheduling.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/kernels/vec3.hpp"

namespace dilatant {

using Vec3d = Vec3<double>;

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
};

class ParticleStore {
 public:
  std::size_t size() const { return id.size(); }

  /// Appends a particle; mass and inertia come from its radius and `density`.
  void add(const ParticleInit& p, double density);

  /// Reorders every field: new index n holds old particle order[n].
  void permute(const std::vector<std::size_t>& order);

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
  AlignedVector<double> radius, mass, inv_mass, inv_inertia;
  AlignedVector<int32_t> material;
  AlignedVector<Group> group;

 private:
  template <class F> void for_each_field(F&& f);
};

}  // namespace dilatant
