#include "dilatant/engine/pair_contacts.hpp"

#include <algorithm>

namespace dilatant {

std::vector<CarriedHistory> PairContacts::touching_histories(const NeighborList& nl, const ParticleStore& p) const {
  std::vector<CarriedHistory> out;
  for (std::size_t k = 0; k < size(); ++k)
    if (touching(k))
      out.push_back({p.id[static_cast<std::size_t>(nl.i[k])], p.id[static_cast<std::size_t>(nl.j[k])], shear(k)});
  return out;
}

namespace {

double effective_mass(const ParticleStore& p, std::size_t a, std::size_t b) {
  // A kinematic (wall) particle is infinitely heavy: m* is the free partner's mass.
  if (!p.is_free(a)) return p.mass[b];
  if (!p.is_free(b)) return p.mass[a];
  return p.mass[a] * p.mass[b] / (p.mass[a] + p.mass[b]);
}

}  // namespace

void PairContacts::adopt(const NeighborList& nl, const ParticleStore& p, const std::vector<MaterialPair>& materials,
                         int material_count, const PairForceSettings& s,
                         const std::vector<CarriedHistory>& carried, const std::vector<int64_t>& index_of_id,
                         Scheduler& sched) {
  const std::size_t n = nl.pair_count();
  for (auto* v : {&friction, &shear_x, &shear_y, &shear_z, &touch, &fx, &fy, &fz, &tix, &tiy, &tiz, &tjx, &tjy, &tjz})
    v->assign(n, 0.0);
  with_contact_law(s.model, [&](auto law) {
    using Law = decltype(law);
    for (int c = 0; c < max_pair_constants; ++c) constants[c].assign(c < Law::constant_count ? n : 0, 0.0);
    sched.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) {
        const auto a = static_cast<std::size_t>(nl.i[k]);
        const auto b = static_cast<std::size_t>(nl.j[k]);
        const MaterialPair& m = materials[static_cast<std::size_t>(p.material[a] * material_count + p.material[b])];
        const double reff = p.radius[a] * p.radius[b] / (p.radius[a] + p.radius[b]);
        const auto c = Law::pair_constants(s.contact, m, reff, effective_mass(p, a, b));
        for (int q = 0; q < Law::constant_count; ++q) constants[q][k] = c[static_cast<std::size_t>(q)];
        friction[k] = m.friction;
      }
    });
  });

  // Restore histories. Each carried pair lands in its own slot, so chunks do not collide.
  auto find_in_row = [&](std::size_t a, int64_t b) -> int64_t {
    const auto first = nl.j.begin() + nl.row_start[a];
    const auto last = nl.j.begin() + nl.row_start[a + 1];
    const auto it = std::lower_bound(first, last, b);
    return (it != last && *it == b) ? static_cast<int64_t>(it - nl.j.begin()) : -1;
  };
  sched.for_chunks(carried.size(), chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      const CarriedHistory& h = carried[c];
      const int64_t a = index_of_id[static_cast<std::size_t>(h.id_i)];
      const int64_t b = index_of_id[static_cast<std::size_t>(h.id_j)];
      // The pair may now be stored the other way round: shear flips sign with i and j.
      const bool same_order = a < b;
      const int64_t k = same_order ? find_in_row(static_cast<std::size_t>(a), b) : find_in_row(static_cast<std::size_t>(b), a);
      if (k < 0) continue;  // cannot happen for a touching pair: it lies within the skin
      const double sign = same_order ? 1.0 : -1.0;
      const auto kk = static_cast<std::size_t>(k);
      shear_x[kk] = sign * h.shear.x;
      shear_y[kk] = sign * h.shear.y;
      shear_z[kk] = sign * h.shear.z;
    }
  });
}

PairListView PairContacts::view(const NeighborList& nl) {
  PairListView v{};
  v.i = nl.i.data();
  v.j = nl.j.data();
  for (int c = 0; c < max_pair_constants; ++c) v.constants[c] = constants[c].data();
  v.friction = friction.data();
  v.shear_x = shear_x.data(), v.shear_y = shear_y.data(), v.shear_z = shear_z.data();
  v.touching = touch.data();
  v.fx = fx.data(), v.fy = fy.data(), v.fz = fz.data();
  v.tix = tix.data(), v.tiy = tiy.data(), v.tiz = tiz.data();
  v.tjx = tjx.data(), v.tjy = tjy.data(), v.tjz = tjz.data();
  return v;
}

void PairContacts::compute(const NeighborList& nl, const ParticleStore& p, const MinimumImage& box,
                           const PairForceSettings& s, bool update_history, Scheduler& sched) {
  const PairParticleView pv{p.x.data(),  p.y.data(),  p.z.data(),  p.vx.data(), p.vy.data(),
                            p.vz.data(), p.wx.data(), p.wy.data(), p.wz.data(), p.radius.data()};
  const PairListView lv = view(nl);
  with_contact_law(s.model, [&](auto law) {
    using Law = decltype(law);
    sched.for_chunks(nl.pair_count(), chunk, [&](std::size_t begin, std::size_t end) {
      if (s.use_simd)
        pair_forces<Law, true>(s.contact, pv, box, lv, begin, end, s.timestep, update_history);
      else
        pair_forces<Law, false>(s.contact, pv, box, lv, begin, end, s.timestep, update_history);
    });
  });
}

void PairContacts::sum_on_particle(const NeighborList& nl, std::size_t n, Vec3d& force, Vec3d& torque) const {
  Vec3d f{0, 0, 0}, t{0, 0, 0};
  for (int64_t m = nl.row_start[n]; m < nl.row_start[n + 1]; ++m) {
    const auto k = static_cast<std::size_t>(m);
    f.x += fx[k], f.y += fy[k], f.z += fz[k];
    t.x += tix[k], t.y += tiy[k], t.z += tiz[k];
  }
  for (int64_t m = nl.column_start[n]; m < nl.column_start[n + 1]; ++m) {
    const auto k = static_cast<std::size_t>(nl.column_pairs[static_cast<std::size_t>(m)]);
    f.x -= fx[k], f.y -= fy[k], f.z -= fz[k];
    t.x += tjx[k], t.y += tjy[k], t.z += tjz[k];
  }
  force = f;
  torque = t;
}

}  // namespace dilatant
