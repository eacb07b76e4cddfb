#include "dilatant/engine/wall_contacts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/kernels/contact_response.hpp"
#include "dilatant/kernels/law_constants.hpp"
#include "dilatant/kernels/simd.hpp"

namespace dilatant {

template <class F>
void WallContacts::for_each_slot_array(F&& f) {
  f(wall_), f(shear_x_), f(shear_y_), f(shear_z_), f(flag_), f(constants_ready_);
  f(force_x_), f(force_y_), f(force_z_), f(point_x_), f(point_y_), f(point_z_);
}

namespace {

// The corners of a wall's bounding box; infinite for a plane.
void bounds(const Wall& w, Vec3d& lo, Vec3d& hi) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (w.shape == Wall::Shape::plane) {
    lo = {-inf, -inf, -inf}, hi = {inf, inf, inf};
    return;
  }
  const Vec3d a = w.origin, b = w.origin + w.edge_a, c = w.origin + w.edge_b;
  const Vec3d d = w.shape == Wall::Shape::rectangle ? w.origin + w.edge_a + w.edge_b : c;
  lo = {std::min({a.x, b.x, c.x, d.x}), std::min({a.y, b.y, c.y, d.y}), std::min({a.z, b.z, c.z, d.z})};
  hi = {std::max({a.x, b.x, c.x, d.x}), std::max({a.y, b.y, c.y, d.y}), std::max({a.z, b.z, c.z, d.z})};
}

double component(const Vec3d& v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

// The cells [first, last] along axis a that hold particles with coordinates in
// [lo, hi]: the grid's binning (floor, then clamp) is monotonic, so these bounds hold.
void cell_range(const CellGrid& grid, int a, double lo, double hi, int& first, int& last) {
  const double cells = grid.dims()[static_cast<std::size_t>(a)];
  auto cell = [&](double v) {
    const double k = std::floor((v - grid.lo(a)) / grid.width(a));
    return static_cast<int>(std::clamp(k, 0.0, cells - 1));  // clamped as a double: v may be infinite
  };
  first = cell(lo), last = cell(hi);
}

}  // namespace

void WallContacts::find_candidates(const std::vector<Wall>& walls, const ParticleStore& p, const CellGrid& grid,
                                   std::vector<std::vector<int32_t>>& found) const {
  double rmax = 0;
  for (std::size_t n = 0; n < p.size(); ++n)
    if (p.is_free(n)) rmax = std::max(rmax, p.radius[n]);
  const double margin = margin_in_skins * skin_;
  // A cell is searched if the wall comes within this of its box: a particle of the
  // cell stands at most a skin outside it (the grid may be from the last binning),
  // and is listed within r + margin of the wall. The last term is room for the
  // rounding of the binning.
  const double reach = rmax + margin + skin_ + 1e-9 * (grid.width(0) + grid.width(1) + grid.width(2));
  const auto& dims = grid.dims();
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    Vec3d lo, hi;
    bounds(wall, lo, hi);
    int first[3], last[3];
    for (int a = 0; a < 3; ++a) cell_range(grid, a, component(lo, a) - reach, component(hi, a) + reach, first[a], last[a]);
    // The wall lies in its plane: a cell whose box the plane's slab of half-width
    // `reach` misses holds no candidate.
    const Vec3d half{0.5 * grid.width(0), 0.5 * grid.width(1), 0.5 * grid.width(2)};
    const double extent = std::fabs(wall.normal.x) * half.x + std::fabs(wall.normal.y) * half.y +
                          std::fabs(wall.normal.z) * half.z;
    for (int kz = first[2]; kz <= last[2]; ++kz)
      for (int ky = first[1]; ky <= last[1]; ++ky)
        for (int kx = first[0]; kx <= last[0]; ++kx) {
          const Vec3d centre{grid.lo(0) + (kx + 0.5) * grid.width(0), grid.lo(1) + (ky + 0.5) * grid.width(1),
                             grid.lo(2) + (kz + 0.5) * grid.width(2)};
          if (std::fabs(dot(centre - wall.origin, wall.normal)) > extent + reach) continue;
          const std::size_t c =
              (static_cast<std::size_t>(kz) * static_cast<std::size_t>(dims[1]) + static_cast<std::size_t>(ky)) *
                  static_cast<std::size_t>(dims[0]) +
              static_cast<std::size_t>(kx);
          for (const int64_t* it = grid.begin(c); it != grid.end(c); ++it) {
            const auto n = static_cast<std::size_t>(*it);
            if (!p.is_free(n)) continue;
            const Vec3d d = p.position(n) - wall.closest(p.position(n)).point;
            const double reach_n = p.radius[n] + margin;
            if (dot(d, d) <= reach_n * reach_n) found[w].push_back(static_cast<int32_t>(n));
          }
        }
  }
}

void WallContacts::build(const std::vector<Wall>& walls, const ParticleStore& p, const CellGrid& grid, double skin,
                         const std::vector<std::size_t>* order) {
  skin_ = skin;
  const std::size_t particles = p.size();
  if (walls.empty()) {  // every row empty: no serial pass over the particles per rebuild
    row_start_.assign(particles + 1, 0);
    particle_.clear();
    return;
  }
  std::vector<std::vector<int32_t>> found(walls.size());
  find_candidates(walls, p, grid, found);

  // Rows by particle, each particle's walls ascending.
  std::vector<int64_t> start(particles + 1, 0);
  for (const auto& f : found)
    for (int32_t n : f) ++start[static_cast<std::size_t>(n) + 1];
  for (std::size_t n = 0; n < particles; ++n) start[n + 1] += start[n];
  AlignedVector<int32_t> walls_of(static_cast<std::size_t>(start[particles]));
  {
    std::vector<int64_t> fill(start.begin(), start.end() - 1);
    for (std::size_t w = 0; w < found.size(); ++w)
      for (int32_t n : found[w]) walls_of[static_cast<std::size_t>(fill[static_cast<std::size_t>(n)]++)] = static_cast<int32_t>(w);
  }

  // The previous list's state, merged row by row into the new one: both rows are
  // sorted by wall, so a candidate's old slot is found without searching.
  WallContacts old = std::exchange(*this, WallContacts{});
  materials_ = old.materials_, material_count_ = old.material_count_, skin_ = skin;
  row_start_ = std::move(start);
  const std::size_t slots = walls_of.size();
  for_each_slot_array([&](auto& v) { v.assign(slots, 0); });
  wall_ = std::move(walls_of);
  constants_.assign(slots * max_pair_constants, 0.0);
  const bool carry = old.row_start_.size() == particles + 1;
  for (std::size_t n = 0; carry && n < particles; ++n) {
    const std::size_t o = order ? (*order)[n] : n;
    std::size_t k_old = old.row_begin(o);
    const std::size_t k_old_end = old.row_end(o);
    for (std::size_t k = row_begin(n); k < row_end(n); ++k) {
      while (k_old < k_old_end && old.wall_[k_old] < wall_[k]) ++k_old;
      if (k_old == k_old_end || old.wall_[k_old] != wall_[k]) continue;
      shear_x_[k] = old.shear_x_[k_old], shear_y_[k] = old.shear_y_[k_old], shear_z_[k] = old.shear_z_[k_old];
      flag_[k] = old.flag_[k_old];
      constants_ready_[k] = old.constants_ready_[k_old];
      std::copy_n(&old.constants_[k_old * max_pair_constants], max_pair_constants, &constants_[k * max_pair_constants]);
      force_x_[k] = old.force_x_[k_old], force_y_[k] = old.force_y_[k_old], force_z_[k] = old.force_z_[k_old];
      point_x_[k] = old.point_x_[k_old], point_y_[k] = old.point_y_[k_old], point_z_[k] = old.point_z_[k_old];
    }
  }
  origin_at_build_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) origin_at_build_[w] = walls[w].origin;
  index_particles();
}

void WallContacts::index_particles() {
  particle_.resize(wall_.size());
  for (std::size_t n = 0; n + 1 < row_start_.size(); ++n)
    for (std::size_t k = row_begin(n); k < row_end(n); ++k) particle_[k] = static_cast<int32_t>(n);
}

bool WallContacts::refresh_if_moved(const std::vector<Wall>& walls, const ParticleStore& p, const CellGrid& grid) {
  const double limit = 0.25 * skin_ * skin_;  // (skin/2)^2
  bool moved = false;
  for (std::size_t w = 0; w < walls.size() && !moved; ++w) {
    const Vec3d d = walls[w].origin - origin_at_build_[w];
    moved = walls[w].translates && !(dot(d, d) <= limit);
  }
  if (moved) build(walls, p, grid, skin_, nullptr);
  return moved;
}

namespace {

// This block's touching wall contacts, compacted for the SIMD law: one array per
// field, so that a batch is a load per field. Reused by whichever thread runs the
// next block (its contents never outlive a block).
struct WallScratch {
  enum Field {
    en_x, en_y, en_z, deltan, vr_x, vr_y, vr_z, w_x, w_y, w_z, lever, mu,
    shear_x, shear_y, shear_z, f_x, f_y, f_z, t_x, t_y, t_z, point_x, point_y, point_z,
    constant0, fields = constant0 + max_pair_constants
  };
  AlignedVector<int32_t> slot, particle;
  AlignedVector<double> field[fields];
  void reserve(std::size_t n) {
    if (slot.size() >= n) return;
    slot.resize(n), particle.resize(n);
    for (auto& f : field) f.resize(n);
  }
};

// Contacts [c, c + lanes of T) of the scratch: the law, then the forces, torques
// and histories stored back into the scratch.
template <class Law, class T>
DILATANT_KERNEL void wall_contact_batch(const ForceSettings& s, WallScratch& w, std::size_t c, bool update_history) {
  using L = simd::Lanes<T>;
  using F = WallScratch;
  auto in = [&](int f) { return L::load(w.field[f].data() + c); };
  const T zero(0.0);
  ContactKinematics<T> k;
  k.en = {in(F::en_x), in(F::en_y), in(F::en_z)};
  k.deltan = in(F::deltan);
  k.vr = {in(F::vr_x), in(F::vr_y), in(F::vr_z)};
  k.wi = {in(F::w_x), in(F::w_y), in(F::w_z)};
  k.wj = {zero, zero, zero};  // a wall does not spin
  k.cri = in(F::lever);
  k.crj = zero;
  T cst[max_pair_constants];
  for (int q = 0; q < Law::constant_count; ++q) cst[q] = in(F::constant0 + q);
  Vec3<T> shear{in(F::shear_x), in(F::shear_y), in(F::shear_z)};
  const ContactForces<T> f = contact_response<Law, T>(s.contact, cst, in(F::mu), k, shear, s.timestep, update_history);
  auto out = [&](int field, const T& v) { L::store(w.field[field].data() + c, v); };
  out(F::shear_x, shear.x), out(F::shear_y, shear.y), out(F::shear_z, shear.z);
  out(F::f_x, f.force.x), out(F::f_y, f.force.y), out(F::f_z, f.force.z);
  out(F::t_x, f.torque_i.x), out(F::t_y, f.torque_i.y), out(F::t_z, f.torque_i.z);
}

}  // namespace

void WallContacts::apply(const std::vector<Wall>& walls, const ForceSettings& s, ParticleStore& p, std::size_t begin,
                         std::size_t end, bool update_history, bool record) {
  if (begin >= end || row_begin(begin) == row_end(end - 1)) return;
  with_contact_law(s.model, [&](auto law) { apply_law<decltype(law)>(walls, s, p, begin, end, update_history, record); });
}

template <class Law>
void WallContacts::apply_law(const std::vector<Wall>& walls, const ForceSettings& s, ParticleStore& p,
                             std::size_t begin, std::size_t end, bool update_history, bool record) {
  static_assert(Law::constant_count <= max_pair_constants, "a law's constants must fit a slot");
  using F = WallScratch;
  thread_local WallScratch w;
  w.reserve(row_end(end - 1) - row_begin(begin));
  // The geometry of every candidate, in row order: which touch (the scalar closest
  // point; a patch's edges and a mesh's shared features need branches), compacted
  // with their kinematics. Slot by slot, not particle by particle: most blocks hold
  // candidates, but few of their particles (the hopper's sorted blocks span its
  // width, walls at both ends: 128 particles read for about 8 candidates).
  std::size_t count = 0;
  const std::size_t slots_end = row_end(end - 1);
  std::size_t n = end;  // the particle of the slots being read
  Vec3d x;
  double r = 0, same_point_sq = 0;
  // Contacts already made with mesh triangles: a second triangle of the same mesh
  // reaching the same point (the projection exactly on a shared edge or vertex) is
  // the same contact.
  constexpr int max_mesh_contacts = 8;
  Vec3d mesh_point[max_mesh_contacts];
  int mesh_of[max_mesh_contacts];
  int mesh_contacts = 0;
  for (std::size_t k = row_begin(begin); k < slots_end; ++k) {
    if (static_cast<std::size_t>(particle_[k]) != n) {
      n = static_cast<std::size_t>(particle_[k]);
      x = p.position(n);
      r = p.radius[n];
      same_point_sq = 1e-18 * r * r;
      mesh_contacts = 0;
    }
    const Wall& wall = walls[static_cast<std::size_t>(wall_[k])];
    const Wall::Closest closest = wall.closest(x);
    const Vec3d c = closest.point;
    const Vec3d d = x - c;
    const double dsq = dot(d, d);
    bool counted = closest.active;
    if (counted && wall.mesh >= 0 && dsq < r * r) {
      for (int q = 0; q < mesh_contacts; ++q)
        if (mesh_of[q] == wall.mesh && dot(c - mesh_point[q], c - mesh_point[q]) <= same_point_sq) counted = false;
      if (counted && mesh_contacts < max_mesh_contacts) {
        mesh_point[mesh_contacts] = c;
        mesh_of[mesh_contacts++] = wall.mesh;
      }
    }
    if (!counted || !(dsq < r * r)) {
      flag_[k] = 0;
      shear_x_[k] = shear_y_[k] = shear_z_[k] = 0;
      if (record) force_x_[k] = force_y_[k] = force_z_[k] = 0;
      continue;
    }
    const double dist = std::sqrt(dsq);
    const Vec3d en = (1.0 / dist) * d;
    const double deltan = r - dist;
    const Vec3d vr = p.velocity(n) - wall.velocity;
    const MaterialPair& m =
        materials_[static_cast<std::size_t>(p.material[n] * material_count_ + wall.material)];
    double* cst = &constants_[k * max_pair_constants];
    if (!constants_ready_[k]) {
      const auto fresh = Law::pair_constants(s.contact, m, r, p.mass[n]);
      for (int q = 0; q < Law::constant_count; ++q) cst[q] = fresh[static_cast<std::size_t>(q)];
      constants_ready_[k] = 1;
    }
    w.slot[count] = static_cast<int32_t>(k), w.particle[count] = static_cast<int32_t>(n);
    const double v[] = {en.x, en.y, en.z, deltan, vr.x, vr.y, vr.z, p.wx[n], p.wy[n], p.wz[n],
                        r - 0.5 * deltan, m.friction, shear_x_[k], shear_y_[k], shear_z_[k]};
    for (int f = 0; f < F::f_x; ++f) w.field[f][count] = v[f];
    w.field[F::point_x][count] = c.x, w.field[F::point_y][count] = c.y, w.field[F::point_z][count] = c.z;
    for (int q = 0; q < Law::constant_count; ++q) w.field[F::constant0 + q][count] = cst[q];
    ++count;
  }
  // The law in full SIMD batches, then the scalar reference (the same bits).
  std::size_t c = 0;
  if (s.use_simd)
    for (; c + simd::width <= count; c += simd::width) wall_contact_batch<Law, simd::Batch>(s, w, c, update_history);
  for (; c < count; ++c) wall_contact_batch<Law, double>(s, w, c, update_history);
  // Each particle's contacts are consecutive and in wall order: summed in that order.
  for (c = 0; c < count; ++c) {
    const auto k = static_cast<std::size_t>(w.slot[c]);
    const auto q = static_cast<std::size_t>(w.particle[c]);
    auto at = [&](int f) { return w.field[f][c]; };
    shear_x_[k] = at(F::shear_x), shear_y_[k] = at(F::shear_y), shear_z_[k] = at(F::shear_z);
    flag_[k] = 1;
    if (record) {
      force_x_[k] = at(F::f_x), force_y_[k] = at(F::f_y), force_z_[k] = at(F::f_z);
      point_x_[k] = at(F::point_x), point_y_[k] = at(F::point_y), point_z_[k] = at(F::point_z);
    }
    p.fx[q] = p.fx[q] + at(F::f_x), p.fy[q] = p.fy[q] + at(F::f_y), p.fz[q] = p.fz[q] + at(F::f_z);
    p.tx[q] = p.tx[q] + at(F::t_x), p.ty[q] = p.ty[q] + at(F::t_y), p.tz[q] = p.tz[q] + at(F::t_z);
  }
}

void WallContacts::save(BinaryWriter& w) const {
  w.value(skin_);
  w.array(origin_at_build_);
  w.array(row_start_);
  const_cast<WallContacts*>(this)->for_each_slot_array([&](auto& v) { w.array(v); });
  w.array(constants_);
}

void WallContacts::load(BinaryReader& r, std::size_t walls, std::size_t particles) {
  r.value(skin_);
  r.array(origin_at_build_);
  r.array(row_start_);
  for_each_slot_array([&](auto& v) { r.array(v); });
  r.array(constants_);
  bool consistent = origin_at_build_.size() == walls && row_start_.size() == particles + 1 &&
                    row_start_.front() == 0 && static_cast<std::size_t>(row_start_.back()) == wall_.size() &&
                    constants_.size() == wall_.size() * max_pair_constants;
  for (std::size_t n = 0; consistent && n < particles; ++n) consistent = row_start_[n] <= row_start_[n + 1];
  for (std::size_t k = 0; consistent && k < wall_.size(); ++k)
    consistent = wall_[k] >= 0 && static_cast<std::size_t>(wall_[k]) < walls;
  for_each_slot_array([&](auto& v) { consistent = consistent && v.size() == wall_.size(); });
  if (!consistent) throw SimulationError(r.source() + ": corrupt checkpoint (the wall contact list is inconsistent)");
  index_particles();
}

}  // namespace dilatant
