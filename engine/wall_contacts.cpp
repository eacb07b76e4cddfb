#include "dilatant/engine/wall_contacts.hpp"

#include <cmath>
#include <string>

#include "dilatant/engine/error.hpp"

#include "dilatant/kernels/contact_response.hpp"

namespace dilatant {

namespace {
template <class F>
void for_each_array(WallContacts::State& s, F&& f) {
  f(s.shear_x), f(s.shear_y), f(s.shear_z), f(s.fx), f(s.fy), f(s.fz), f(s.px), f(s.py), f(s.pz), f(s.touching);
}

void forget_law_constants(WallContacts::State& s, std::size_t particles) {
  s.law_constants.assign(particles * max_pair_constants, 0.0);
  s.law_constants_ready.assign(particles, 0);
}
}  // namespace

void WallContacts::save(BinaryWriter& w) const {
  w.value(static_cast<uint64_t>(state_.size()));
  for (const State& s : state_) for_each_array(const_cast<State&>(s), [&](auto& v) { w.array(v); });
}

void WallContacts::load(BinaryReader& r) {
  uint64_t n = 0;
  r.value(n);
  if (n != state_.size()) throw SimulationError("checkpoint has " + std::to_string(n) + " walls, this run " +
                                                std::to_string(state_.size()));
  for (State& s : state_) {
    for_each_array(s, [&](auto& v) { r.array(v); });
    forget_law_constants(s, s.touching.size());
  }
}

void WallContacts::resize(std::size_t walls, std::size_t particles) {
  state_.resize(walls);
  for (State& s : state_) {
    for_each_array(s, [&](auto& v) { v.resize(particles, 0); });
    forget_law_constants(s, particles);
  }
}

void WallContacts::permute(const std::vector<std::size_t>& order) {
  for (State& s : state_) {
    for_each_array(s, [&](auto& v) {
      auto copy = v;
      for (std::size_t n = 0; n < order.size(); ++n) v[n] = copy[order[n]];
    });
    forget_law_constants(s, order.size());
  }
}

void WallContacts::apply(const std::vector<Wall>& walls, const std::vector<MaterialPair>& materials,
                         int material_count, const PairForceSettings& s, const ParticleStore& p, std::size_t n,
                         bool update_history, Vec3d& force, Vec3d& torque) {
  const Vec3d x = p.position(n);
  const double r = p.radius[n];
  // Contacts already made with mesh triangles: a second triangle of the same mesh
  // reaching the same point (the projection exactly on a shared edge or vertex) is
  // the same contact.
  constexpr int max_mesh_contacts = 8;
  Vec3d mesh_point[max_mesh_contacts];
  int mesh_of[max_mesh_contacts];
  int mesh_contacts = 0;
  const double same_point_sq = 1e-18 * r * r;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    State& st = state_[w];
    const Wall::Closest closest = walls[w].closest(x);
    const Vec3d c = closest.point;
    const Vec3d d = x - c;
    const double dsq = dot(d, d);
    bool counted = closest.active;
    if (counted && walls[w].mesh >= 0 && dsq < r * r) {
      for (int q = 0; q < mesh_contacts; ++q)
        if (mesh_of[q] == walls[w].mesh && dot(c - mesh_point[q], c - mesh_point[q]) <= same_point_sq)
          counted = false;
      if (counted && mesh_contacts < max_mesh_contacts) {
        mesh_point[mesh_contacts] = c;
        mesh_of[mesh_contacts++] = walls[w].mesh;
      }
    }
    if (!counted || !(dsq < r * r)) {
      st.touching[n] = 0;
      st.shear_x[n] = st.shear_y[n] = st.shear_z[n] = 0;
      st.fx[n] = st.fy[n] = st.fz[n] = 0;
      continue;
    }
    const double dist = std::sqrt(dsq);
    ContactKinematics<double> k;
    k.en = (1.0 / dist) * d;
    k.deltan = r - dist;
    k.vr = p.velocity(n) - walls[w].velocity;
    k.wi = p.angular_velocity(n);
    k.wj = {0, 0, 0};
    k.cri = r - 0.5 * k.deltan;
    k.crj = 0;
    const MaterialPair& m =
        materials[static_cast<std::size_t>(p.material[n] * material_count + walls[w].material)];
    Vec3d shear{st.shear_x[n], st.shear_y[n], st.shear_z[n]};
    double* cst = &st.law_constants[n * max_pair_constants];
    const ContactForces<double> f = with_contact_law(s.model, [&](auto law) {
      using Law = decltype(law);
      if (!st.law_constants_ready[n]) {
        const auto fresh = Law::pair_constants(s.contact, m, r, p.mass[n]);
        for (int q = 0; q < Law::constant_count; ++q) cst[q] = fresh[static_cast<std::size_t>(q)];
        st.law_constants_ready[n] = 1;
      }
      return contact_response<Law, double>(s.contact, cst, m.friction, k, shear, s.timestep, update_history);
    });
    st.shear_x[n] = shear.x, st.shear_y[n] = shear.y, st.shear_z[n] = shear.z;
    st.touching[n] = 1;
    st.fx[n] = f.force.x, st.fy[n] = f.force.y, st.fz[n] = f.force.z;
    st.px[n] = c.x, st.py[n] = c.y, st.pz[n] = c.z;
    force = force + f.force;
    torque = torque + f.torque_i;
  }
}

}  // namespace dilatant
