#include "dilatant/engine/particle_store.hpp"

#include <cmath>
#include <string>

#include "dilatant/common/constants.hpp"
#include "dilatant/engine/error.hpp"

namespace dilatant {

void ParticleStore::add(const ParticleInit& p, double density) {
  // LIGGGHTS's expression and order, so a state run in both codes has the same masses.
  const double m = p.mass > 0 ? p.mass : 4.0 * pi / 3.0 * p.radius * p.radius * p.radius * density;
  id.push_back(p.id);
  x.push_back(p.position.x), y.push_back(p.position.y), z.push_back(p.position.z);
  vx.push_back(p.velocity.x), vy.push_back(p.velocity.y), vz.push_back(p.velocity.z);
  wx.push_back(p.angular_velocity.x), wy.push_back(p.angular_velocity.y), wz.push_back(p.angular_velocity.z);
  fx.push_back(0), fy.push_back(0), fz.push_back(0);
  tx.push_back(0), ty.push_back(0), tz.push_back(0);
  radius.push_back(p.radius);
  mass.push_back(m);
  inertia.push_back(0.4 * m * p.radius * p.radius);
  material.push_back(p.material);
  group.push_back(p.group);
}

template <class F>
void ParticleStore::for_each_field(F&& f) {
  f(id), f(x), f(y), f(z), f(vx), f(vy), f(vz), f(wx), f(wy), f(wz);
  f(fx), f(fy), f(fz), f(tx), f(ty), f(tz);
  f(radius), f(mass), f(inertia), f(material), f(group);
}

template <class F>
void ParticleStore::for_each_field(F&& f) const {
  const_cast<ParticleStore*>(this)->for_each_field([&](const auto& v) { f(v); });
}

void ParticleStore::save(BinaryWriter& w) const {
  for_each_field([&](const auto& v) { w.array(v); });
}

void ParticleStore::load(BinaryReader& r) {
  for_each_field([&](auto& v) { r.array(v); });
  bool consistent = true;
  for_each_field([&](const auto& v) { consistent = consistent && v.size() == id.size(); });
  for (std::size_t n = 0; consistent && n < id.size(); ++n)
    consistent = radius[n] > 0 && std::isfinite(radius[n]) && mass[n] > 0 && std::isfinite(mass[n]) &&
                 inertia[n] >= 0 && std::isfinite(inertia[n]) && std::isfinite(x[n]) && std::isfinite(y[n]) &&
                 std::isfinite(z[n]) && (group[n] == Group::free || group[n] == Group::kinematic);
  if (!consistent)
    throw SimulationError(r.source() + ": corrupt checkpoint (particle fields of unequal length or radii, masses, "
                                       "groups out of range)");
}

void ParticleStore::permute(const std::vector<std::size_t>& order) {
  for_each_field([&](auto& field) {
    auto copy = field;
    for (std::size_t n = 0; n < order.size(); ++n) field[n] = copy[order[n]];
  });
}

}  // namespace dilatant
