#include "dilatant/engine/particle_store.hpp"

#include <cmath>

namespace dilatant {

void ParticleStore::add(const ParticleInit& p, double density) {
  const double pi = 3.14159265358979323846;
  const double m = density * 4.0 / 3.0 * pi * p.radius * p.radius * p.radius;
  id.push_back(p.id);
  x.push_back(p.position.x), y.push_back(p.position.y), z.push_back(p.position.z);
  vx.push_back(p.velocity.x), vy.push_back(p.velocity.y), vz.push_back(p.velocity.z);
  wx.push_back(p.angular_velocity.x), wy.push_back(p.angular_velocity.y), wz.push_back(p.angular_velocity.z);
  fx.push_back(0), fy.push_back(0), fz.push_back(0);
  tx.push_back(0), ty.push_back(0), tz.push_back(0);
  radius.push_back(p.radius);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * p.radius * p.radius));  // solid sphere
  material.push_back(p.material);
  group.push_back(p.group);
}

template <class F>
void ParticleStore::for_each_field(F&& f) {
  f(id), f(x), f(y), f(z), f(vx), f(vy), f(vz), f(wx), f(wy), f(wz);
  f(fx), f(fy), f(fz), f(tx), f(ty), f(tz);
  f(radius), f(mass), f(inv_mass), f(inv_inertia), f(material), f(group);
}

void ParticleStore::permute(const std::vector<std::size_t>& order) {
  for_each_field([&](auto& field) {
    auto copy = field;
    for (std::size_t n = 0; n < order.size(); ++n) field[n] = copy[order[n]];
  });
}

}  // namespace dilatant
