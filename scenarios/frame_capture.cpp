#include "dilatant/scenarios/frame_capture.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <vector>

#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/particle_store.hpp"

namespace dilatant {

namespace {
io::Vec3 row(const Vec3d& v) { return {v.x, v.y, v.z}; }
}  // namespace

io::Frame capture_frame(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  const Domain& d = sim.domain();
  io::Frame f;
  f.step = sim.step();
  f.time = sim.time();
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  const std::size_t n = order.size();
  f.id.resize(n), f.position.resize(n), f.velocity.resize(n), f.angular_velocity.resize(n);
  f.radius.resize(n), f.mass.resize(n), f.group.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    f.id[k] = p.id[i];
    f.position[k] = {d.wrap(0, p.x[i]), d.wrap(1, p.y[i]), d.wrap(2, p.z[i])};
    f.velocity[k] = row(p.velocity(i));
    f.angular_velocity[k] = row(p.angular_velocity(i));
    f.radius[k] = p.radius[i];
    f.mass[k] = p.mass[i];
    f.group[k] = p.is_free(i) ? io::group_free : io::group_kinematic;
  }
  for (const PairContactRecord& c : sim.pair_contact_records()) {
    f.contact_ids.push_back({c.id_i, c.id_j});
    f.contact_force.push_back(row(c.force_on_i));
    f.contact_branch.push_back(row(c.branch));
  }
  for (const WallContactRecord& c : sim.wall_contact_records()) {
    f.wall_contact_id.push_back(c.id);
    f.wall_contact_wall.push_back(c.wall);
    f.wall_contact_force.push_back(row(c.force));
    f.wall_contact_point.push_back(row(c.point));
  }
  return f;
}

io::Domain frame_domain(const Domain& d, const Vec3d& gravity, double density, double mean_diameter) {
  io::Domain out;
  out.lo = row(d.lo);
  out.hi = row(d.hi);
  for (std::size_t a = 0; a < 3; ++a) out.periodic[a] = d.periodic[a] ? 1 : 0;
  out.gravity = row(gravity);
  out.density = density;
  out.mean_diameter = mean_diameter;
  return out;
}

}  // namespace dilatant
