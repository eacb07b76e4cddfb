#pragma once
// One stored snapshot of a run: plain data, no engine types, so the analysis stage
// and tools can use it without linking the engine. Field names match the HDF5
// dataset names of docs/frame-format.md.
#include <array>
#include <cstdint>
#include <vector>

namespace dilatant::io {

using Vec3 = std::array<double, 3>;
using IdPair = std::array<std::int64_t, 2>;

struct Frame {
  std::int64_t step = 0;
  double time = 0.0;  // s

  // Particles: all arrays have the same length N (one entry per particle).
  std::vector<std::int64_t> id;
  std::vector<Vec3> position;          // m, wrapped into the box on periodic axes
  std::vector<Vec3> velocity;          // m/s
  std::vector<Vec3> angular_velocity;  // rad/s
  std::vector<double> radius;          // m
  std::vector<double> mass;            // kg
  std::vector<std::uint8_t> group;     // 0 free, 1 kinematic (wall particle)

  // Pair contacts, each touching pair once: length M.
  std::vector<IdPair> contact_ids;     // (i, j)
  std::vector<Vec3> contact_force;     // N, force on i from j
  std::vector<Vec3> contact_branch;    // m, x_i - x_j (minimum image)

  // Particle-wall contacts: length K.
  std::vector<std::int64_t> wall_contact_id;
  std::vector<std::int32_t> wall_contact_wall;
  std::vector<Vec3> wall_contact_force;  // N, force on the particle from the wall
  std::vector<Vec3> wall_contact_point;  // m

  std::size_t particle_count() const { return id.size(); }
  std::size_t contact_count() const { return contact_ids.size(); }
  std::size_t wall_contact_count() const { return wall_contact_id.size(); }
};

inline constexpr std::uint8_t group_free = 0;
inline constexpr std::uint8_t group_kinematic = 1;

}  // namespace dilatant::io
