#pragma once
// The loops over the neighbour pair list, in two passes:
//   find_touching:        every slot of the list: do the two spheres overlap? The
//                         overlapping slots are compacted, in list order, with the
//                         geometry the test computed (vpcompress on AVX-512).
//   touching_pair_forces: the contact law on the compacted slots only (in dense
//                         flow about half the list), reading that geometry instead of
//                         gathering positions again; the results handed to a sink
//                         a block of contacts at a time, in contact order.
// Both write per-slot or per-contact results only, never per-particle ones, so
// ranges can run concurrently and the per-particle sums stay in a fixed order.
//
// Periodic images as LIGGGHTS 3.8 forms them with `newton off`: a pair that meets
// across a periodic boundary is a pair with a ghost atom, x_j + s L (s = -1, 0, 1
// per axis), so its branch vector is x_i - (x_j + s L), not (x_i - x_j) - s L;
// and, with ForceSettings::two_sided_periodic_pairs (PairStateView::shear_jx set), it
// is evaluated twice, once in each particle's list against the other's ghost, each
// side with its own tangential history and applied to its own particle only. The
// two sides differ by round-off, and in an overlap near zero round-off is not small
// under Hertz: gamma_n, gamma_t ~ deltan^(1/4), so d gamma / gamma =
// (1/4) d deltan / deltan, and an ulp of the coordinates (9e-19 m at 6 mm) in the
// overlap of a pair touching down or lifting off (deltan ~ 1e-14 m) changes the
// damping forces by 1e-5 of themselves. Pairs that do not cross a boundary are
// evaluated once: their j side would be the exact negation of the i side.
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <type_traits>

#include "dilatant/kernels/contact_response.hpp"
#include "dilatant/kernels/law_constants.hpp"
#include "dilatant/kernels/minimum_image.hpp"
#include "dilatant/kernels/simd.hpp"

namespace dilatant {

/// Read-only particle fields the pair loops need: the store's arrays, read for a
/// pair's i (consecutive slots share their i, see Lanes::SortedIndex), and the same
/// values as rows, gathered for its j (one cache line per particle, not one per field).
struct PairParticleView {
  const double *x, *y, *z;
  const double *vx, *vy, *vz;
  const double *wx, *wy, *wz;
  const double* radius;
  const double* position_rows;  // x, y, z, radius per particle
  const double* motion_rows;    // vx, vy, vz, wx, wy, wz and two unused per particle
  static constexpr std::size_t position_stride = 4, motion_stride = 8;
};

/// The contacts' state: law constants and tangential history, compacted by contact
/// (PairContacts' table: contact c of the TouchingList at c), so that it is read and
/// written with plain vector loads and stores rather than gathered and scattered by slot.
/// Contact c's state is read from the previous pass's table at source[c], or, for
/// source[c] = -1 (a contact that starts now, or the first pass after a rebuild),
/// from its slot; it is written to this pass's table at c.
struct PairStateView {
  double* constants[max_pair_constants];  // this pass's table, per contact
  double *shear_x, *shear_y, *shear_z;
  const int32_t* source;                  // per contact
  // plain[b]: contacts [b w, b w + w) (w = simd::width) come from one run of the
  // previous table, source[b w] onwards: read with one load each.
  const uint8_t* plain;
  const double* previous_constants[max_pair_constants];  // the previous pass's table
  const double *previous_shear_x, *previous_shear_y, *previous_shear_z;
  const double* slot_constants[max_pair_constants];      // per slot
  const double *slot_shear_x, *slot_shear_y, *slot_shear_z;
  const double* friction;   // per slot; null when every pair has uniform_friction
  double uniform_friction;
  // The j side's own history (see the top of this file), per slot: for a pair that
  // crosses a periodic boundary, what LIGGGHTS keeps in j's list; for any other pair
  // -shear. Null: every pair is evaluated once, and j receives -F_i.
  double *shear_jx, *shear_jy, *shear_jz;
};

/// The compacted overlapping slots: slot index, its two particles and the geometry
/// the overlap test found (so the contact law need not gather the positions again).
struct TouchingList {
  int32_t* slot;
  int32_t* i;
  int32_t* j;
  double *dx, *dy, *dz, *rsq, *ri, *rj;
};

/// The results of a block of consecutive contacts, one array per component, handed
/// to the sink a block at a time: small enough to stay in L1, large enough that the
/// sink's loop runs long.
struct ContactForceBlock {
  static constexpr std::size_t size = 128;  // a multiple of two batches
  // The first nine for every contact; fj*, j's own force, for two-sided periodic pairs only.
  enum Component { fx, fy, fz, tix, tiy, tiz, tjx, tjy, tjz, fjx, fjy, fjz, components };
  alignas(64) double f[components][size];
};

template <class T>
struct PairGeometry {
  Vec3<T> d;  // x_i - x_j, minimum image
  T ri, rj, rsq;
};

template <class T>
DILATANT_KERNEL PairGeometry<T> pair_geometry(const PairParticleView& p, const MinimumImage& box, const int32_t* i,
                                     const int32_t* j) {
  using L = simd::Lanes<T>;
  const typename L::SortedIndex si = L::sorted_index(i);  // a list's i are in row order
  PairGeometry<T> g;
  const Vec3<T> xi{L::gather(p.x, si), L::gather(p.y, si), L::gather(p.z, si)};
  T row_j[4];  // x, y, z, r of j
  L::template gather_rows4<PairParticleView::position_stride>(p.position_rows, j, row_j);
  const Vec3<T> xj{row_j[0], row_j[1], row_j[2]};
  // x_i - (x_j's ghost near x_i), as LIGGGHTS forms it; x_j - 0 is x_j exactly.
  g.d.x = xi.x - (xj.x + T(box.length[0]) * simd::nearest((xi.x - xj.x) * T(box.inverse[0])));
  g.d.y = xi.y - (xj.y + T(box.length[1]) * simd::nearest((xi.y - xj.y) * T(box.inverse[1])));
  g.d.z = xi.z - (xj.z + T(box.length[2]) * simd::nearest((xi.z - xj.z) * T(box.inverse[2])));
  g.ri = L::gather(p.radius, si);
  g.rj = row_j[3];
  g.rsq = dot(g.d, g.d);
  return g;
}

namespace detail {
// Slots (find_touching) or contacts (touching_pair_forces) ahead of the one being
// evaluated whose j rows are prefetched: a memory latency's worth of work and more,
// few enough that the lines are still in L1 when used. Measured on the 53,125-particle
// hopper, 1 thread (bench/results/2026-12-19-prefetch-amd-epyc-zen5.md): 32, 64, 128 all gain
// 15-20 %, 32 at least as much as the others; the 7400 beds, in cache, are unchanged.
inline constexpr std::size_t prefetch_distance = 32;

// One state field of contacts [c, c + lanes): with one load from the previous table
// when the batch is plain, else lane by lane from the previous table or the slot.
template <class T>
DILATANT_KERNEL T contact_state(const double* previous, const double* by_slot, const int32_t* source,
                                const int32_t* slot, bool plain) {
  using L = simd::Lanes<T>;
  if (plain) return L::load(previous + source[0]);
  constexpr std::size_t lanes = sizeof(T) / sizeof(double);
  alignas(64) double v[lanes];
  for (std::size_t l = 0; l < lanes; ++l) v[l] = source[l] >= 0 ? previous[source[l]] : by_slot[slot[l]];
  return L::load(v);
}

// Byte l of the result is bit l of b: eight 0/1 flags from a mask, without branches.
struct ByteTable {
  uint64_t bytes[256];
  constexpr ByteTable() : bytes() {
    for (unsigned b = 0; b < 256; ++b)
      for (unsigned l = 0; l < 8; ++l) bytes[b] |= static_cast<uint64_t>((b >> l) & 1u) << (8 * l);
  }
};
inline constexpr ByteTable byte_table{};

// Bit l of the result is byte l of the eight 0/1 flags at p.
inline unsigned flag_bits(const uint8_t* p) {
  uint64_t w;
  std::memcpy(&w, p, 8);
  return static_cast<unsigned>((w * 0x0102040810204080ULL) >> 56);
}

// Overlap of slot k's pair, one bit per lane; the overlapping lanes' geometry is
// appended to out at n (n advanced).
template <class T>
DILATANT_KERNEL unsigned overlap_bits(const PairParticleView& p, const MinimumImage& box, const int32_t* li,
                                      const int32_t* lj, std::size_t k, const TouchingList& out, std::size_t& n) {
  using L = simd::Lanes<T>;
  const PairGeometry<T> g = pair_geometry<T>(p, box, li + k, lj + k);
  const T rsum = g.ri + g.rj;
  const unsigned bits = L::bits(g.rsq < rsum * rsum);
  L::compress_store(out.dx + n, g.d.x, bits);
  L::compress_store(out.dy + n, g.d.y, bits);
  L::compress_store(out.dz + n, g.d.z, bits);
  L::compress_store(out.rsq + n, g.rsq, bits);
  L::compress_store(out.ri + n, g.ri, bits);
  n += L::compress_store(out.rj + n, g.rj, bits);
  return bits;
}

// Whether slot k's spheres overlap (the same test as above).
inline bool overlaps(const PairParticleView& p, const MinimumImage& box, const int32_t* li, const int32_t* lj,
                     std::size_t k) {
  const PairGeometry<double> g = pair_geometry<double>(p, box, li + k, lj + k);
  const double rsum = g.ri + g.rj;
  return g.rsq < rsum * rsum;
}
}  // namespace detail

/// Slots [begin, end) of the list (i, j): sets flag[k] to whether the spheres overlap,
/// appends the overlapping slots to `out` in slot order and returns their number.
/// `out`'s arrays need room for end - begin + 8 entries (whole groups of 8 are written).
/// Slots whose flag was set and no longer is are appended to `separated`, slots whose
/// flag was not set and now is to `started`.
template <bool UseSimd>
inline std::size_t find_touching(const PairParticleView& p, const MinimumImage& box, const int32_t* li,
                                 const int32_t* lj, std::size_t begin, std::size_t end, uint8_t* flag,
                                 TouchingList out, int32_t* separated, std::size_t& separated_count,
                                 int32_t* started, std::size_t& started_count) {
  std::size_t n = 0;
  std::size_t k = begin;
  if constexpr (UseSimd) {
    static_assert(8 % simd::width == 0, "groups of eight slots are whole batches");
    for (; k + 8 <= end; k += 8) {
      if (k + detail::prefetch_distance + 8 <= end)
        simd::prefetch_rows<PairParticleView::position_stride>(p.position_rows, lj + k + detail::prefetch_distance, 8);
      unsigned now = 0;
      std::size_t geometry_end = n;
      for (std::size_t b = 0; b < 8; b += simd::width)
        now |= detail::overlap_bits<simd::Batch>(p, box, li, lj, k + b, out, geometry_end) << b;
      const unsigned before = detail::flag_bits(flag + k);
      for (unsigned gone = before & ~now; gone; gone &= gone - 1)
        separated[separated_count++] = static_cast<int32_t>(k) + __builtin_ctz(gone);
      for (unsigned fresh = now & ~before; fresh; fresh &= fresh - 1)
        started[started_count++] = static_cast<int32_t>(k) + __builtin_ctz(fresh);
      std::memcpy(flag + k, &detail::byte_table.bytes[now], 8);
      const auto first = static_cast<int32_t>(k);
      const int32_t slots[8] = {first, first + 1, first + 2, first + 3, first + 4, first + 5, first + 6, first + 7};
      simd::compress_store8(out.slot + n, slots, now);
      simd::compress_store8(out.i + n, li + k, now);
      n += simd::compress_store8(out.j + n, lj + k, now);
    }
  }
  for (; k < end; ++k) {
    std::size_t geometry_end = n;
    const bool now = detail::overlap_bits<double>(p, box, li, lj, k, out, geometry_end) != 0;
    if (!now && flag[k]) separated[separated_count++] = static_cast<int32_t>(k);
    if (now && !flag[k]) started[started_count++] = static_cast<int32_t>(k);
    flag[k] = now;
    if (now) {
      out.slot[n] = static_cast<int32_t>(k), out.i[n] = li[k], out.j[n] = lj[k];
      ++n;
    }
  }
  return n;
}

/// One batch of contacts' results: forces, the updated tangential history and the
/// law constants (stored into this pass's table).
template <class T>
struct ContactBatch {
  ContactForces<T> forces;
  Vec3<T> shear;
  T constants[max_pair_constants];
  unsigned too_deep;  // lanes overlapping by more than the allowed fraction of the smaller radius
};

/// Evaluates contacts [c, c + lanes of T): reads only, so that the compiler may
/// interleave two batches (their long sqrt/div chains overlap).
template <class Law, class T>
DILATANT_KERNEL ContactBatch<T> evaluate_contacts(const ContactSettings& s, const PairParticleView& p,
                                                  const PairStateView& st, const TouchingList& t, std::size_t c,
                                                  double dt, bool update_history, double max_overlap) {
  using L = simd::Lanes<T>;
  const int32_t* i = t.i + c;
  const int32_t* j = t.j + c;
  const int32_t* slot = t.slot + c;
  const PairGeometry<T> g{{L::load(t.dx + c), L::load(t.dy + c), L::load(t.dz + c)},
                          L::load(t.ri + c), L::load(t.rj + c), L::load(t.rsq + c)};
  const T r = simd::sqrt(g.rsq);
  const T rinv = T(1.0) / r;
  const T half(0.5);
  ContactKinematics<T> kin;
  kin.en = rinv * g.d;
  kin.deltan = (g.ri + g.rj) - r;
  const typename L::SortedIndex si = L::sorted_index(i);  // compacted in slot order: i in row order
  T vw_j[4], w_j[4];  // vx, vy, vz, wx and wy, wz of j
  L::template gather_rows4<PairParticleView::motion_stride>(p.motion_rows, j, vw_j);
  L::template gather_rows4<PairParticleView::motion_stride>(p.motion_rows + 4, j, w_j);
  kin.vr = {L::gather(p.vx, si) - vw_j[0], L::gather(p.vy, si) - vw_j[1], L::gather(p.vz, si) - vw_j[2]};
  kin.wi = {L::gather(p.wx, si), L::gather(p.wy, si), L::gather(p.wz, si)};
  kin.wj = {vw_j[3], w_j[0], w_j[1]};
  kin.cri = g.ri - half * kin.deltan;
  kin.crj = g.rj - half * kin.deltan;
  const int32_t* source = st.source + c;
  bool plain;
  if constexpr (std::is_same_v<T, double>)
    plain = *source >= 0;
  else
    plain = st.plain[c / simd::width] != 0;
  ContactBatch<T> out;
  for (int q = 0; q < Law::constant_count; ++q)
    out.constants[q] = detail::contact_state<T>(st.previous_constants[q], st.slot_constants[q], source, slot, plain);
  const T mu = st.friction ? L::gather(st.friction, slot) : T(st.uniform_friction);
  out.shear = {detail::contact_state<T>(st.previous_shear_x, st.slot_shear_x, source, slot, plain),
               detail::contact_state<T>(st.previous_shear_y, st.slot_shear_y, source, slot, plain),
               detail::contact_state<T>(st.previous_shear_z, st.slot_shear_z, source, slot, plain)};
  out.forces = contact_response<Law, T>(s, out.constants, mu, kin, out.shear, dt, update_history);
  const T smaller = simd::select(g.ri < g.rj, g.ri, g.rj);
  out.too_deep = L::bits(kin.deltan > T(max_overlap) * smaller);
  return out;
}

/// Stores a batch's state into this pass's table (its history as it was when
/// update_history is not set), and its forces at entry q of the block.
template <class Law, class T>
DILATANT_KERNEL void commit_contacts(const PairStateView& st, std::size_t c, const ContactBatch<T>& b,
                                     ContactForceBlock& block, std::size_t q) {
  using L = simd::Lanes<T>;
  L::store(st.shear_x + c, b.shear.x);
  L::store(st.shear_y + c, b.shear.y);
  L::store(st.shear_z + c, b.shear.z);
  for (int n = 0; n < Law::constant_count; ++n) L::store(st.constants[n] + c, b.constants[n]);
  const ContactForces<T>& f = b.forces;
  const T* parts[] = {&f.force.x, &f.force.y, &f.force.z, &f.torque_i.x, &f.torque_i.y, &f.torque_i.z,
                      &f.torque_j.x, &f.torque_j.y, &f.torque_j.z};
  for (int k = 0; k < ContactForceBlock::fjx; ++k) L::store(block.f[k] + q, *parts[k]);
  // Two-sided periodic pairs: j's force, the negation of i's (an exact sign flip, as
  // for T = double) until mirror_periodic_contacts replaces it for the pairs that
  // cross a periodic boundary. One-sided, the sink takes -F_i itself.
  if (st.shear_jx) {
    L::store(block.f[ContactForceBlock::fjx] + q, negated(f.force.x));
    L::store(block.f[ContactForceBlock::fjy] + q, negated(f.force.y));
    L::store(block.f[ContactForceBlock::fjz] + q, negated(f.force.z));
  }
}

/// The j sides of contacts [first, end) of a block (entries from 0): a contact that
/// crosses a periodic boundary is evaluated again from j, against i's ghost, with
/// the j side's own history, and its j force and torque in the block replaced; for
/// the others the j history is set to -shear. Scalar in both kernels (the SIMD and
/// scalar ones agree bit for bit), after commit_contacts wrote the i histories.
template <class Law>
inline void mirror_periodic_contacts(const ContactSettings& s, const PairParticleView& p, const PairStateView& st,
                                     const MinimumImage& box, const TouchingList& t, std::size_t first,
                                     std::size_t end, ContactForceBlock& block, double dt, bool update_history) {
  using B = ContactForceBlock;
  for (std::size_t c = first; c < end; ++c) {
    const auto i = static_cast<std::size_t>(t.i[c]);
    const auto j = static_cast<std::size_t>(t.j[c]);
    const auto k = static_cast<std::size_t>(t.slot[c]);
    const Vec3<double> xi{p.x[i], p.y[i], p.z[i]};
    const Vec3<double> xj{p.x[j], p.y[j], p.z[j]};
    // The image as pair_geometry finds it: s = 0 on every axis for a pair within the box.
    const Vec3<double> s_ij{simd::nearest((xi.x - xj.x) * box.inverse[0]),
                            simd::nearest((xi.y - xj.y) * box.inverse[1]),
                            simd::nearest((xi.z - xj.z) * box.inverse[2])};
    if (s_ij.x == 0 && s_ij.y == 0 && s_ij.z == 0) {
      if (update_history) {
        st.shear_jx[k] = -st.shear_x[c], st.shear_jy[k] = -st.shear_y[c], st.shear_jz[k] = -st.shear_z[c];
      }
      continue;
    }
    const std::size_t q = c - first;
    // x_j - (x_i's ghost near x_j) = x_j - (x_i - s L).
    const Vec3<double> d{xj.x - (xi.x - box.length[0] * s_ij.x), xj.y - (xi.y - box.length[1] * s_ij.y),
                         xj.z - (xi.z - box.length[2] * s_ij.z)};
    const double rsq = dot(d, d);
    const double ri = p.radius[i], rj = p.radius[j];
    const double rsum = rj + ri;
    if (!(rsq < rsum * rsum)) {  // touching as seen from i only (an overlap within round-off of 0)
      block.f[B::fjx][q] = block.f[B::fjy][q] = block.f[B::fjz][q] = 0;
      block.f[B::tjx][q] = block.f[B::tjy][q] = block.f[B::tjz][q] = 0;
      continue;
    }
    const double r = std::sqrt(rsq);
    ContactKinematics<double> kin;
    kin.en = (1.0 / r) * d;
    kin.deltan = rsum - r;
    kin.vr = {p.vx[j] - p.vx[i], p.vy[j] - p.vy[i], p.vz[j] - p.vz[i]};
    kin.wi = {p.wx[j], p.wy[j], p.wz[j]};
    kin.wj = {p.wx[i], p.wy[i], p.wz[i]};
    kin.cri = rj - 0.5 * kin.deltan;
    kin.crj = ri - 0.5 * kin.deltan;
    double cst[max_pair_constants];
    for (int n = 0; n < Law::constant_count; ++n) cst[n] = st.constants[n][c];
    const double mu = st.friction ? st.friction[k] : st.uniform_friction;
    Vec3<double> shear{st.shear_jx[k], st.shear_jy[k], st.shear_jz[k]};
    const ContactForces<double> f = contact_response<Law, double>(s, cst, mu, kin, shear, dt, update_history);
    if (update_history) st.shear_jx[k] = shear.x, st.shear_jy[k] = shear.y, st.shear_jz[k] = shear.z;
    block.f[B::fjx][q] = f.force.x, block.f[B::fjy][q] = f.force.y, block.f[B::fjz][q] = f.force.z;
    block.f[B::tjx][q] = f.torque_i.x, block.f[B::tjy][q] = f.torque_i.y, block.f[B::tjz][q] = f.torque_i.z;
  }
}

/// The contact law on touching contacts [0, count), a block at a time: pairs of full
/// SIMD batches, then the block's remainder with the scalar reference (the two agree
/// bit for bit; tests check it), then the j sides of the periodic ones
/// (mirror_periodic_contacts). sink(first, n, block) receives the forces of contacts
/// [first, first + n), for the blocks in order. Returns the first contact whose overlap
/// exceeds max_overlap times the smaller radius (a blow-up), or -1: checked on every
/// contact at every step, for the price of a compare per batch.
template <class Law, bool UseSimd, class Sink>
inline int64_t touching_pair_forces(const ContactSettings& s, const PairParticleView& p, const PairStateView& st,
                                    const MinimumImage& box, const TouchingList& t, std::size_t count, Sink& sink,
                                    double dt, bool update_history, double max_overlap) {
  int64_t first_too_deep = -1;
  auto note = [&](std::size_t c, unsigned deep) {
    if (deep && first_too_deep < 0) first_too_deep = static_cast<int64_t>(c) + __builtin_ctz(deep);
  };
  ContactForceBlock block;
  for (std::size_t first = 0; first < count; first += ContactForceBlock::size) {
    const std::size_t end = std::min(count, first + ContactForceBlock::size);
    std::size_t c = first;
    if constexpr (UseSimd) {
      using B = simd::Batch;
      constexpr std::size_t w = simd::width;
      for (; c + 2 * w <= end; c += 2 * w) {
        if (c + detail::prefetch_distance + 2 * w <= count) {
          simd::prefetch_rows<PairParticleView::motion_stride>(p.motion_rows, t.j + c + detail::prefetch_distance, 2 * w);
        }
        const ContactBatch<B> a = evaluate_contacts<Law, B>(s, p, st, t, c, dt, update_history, max_overlap);
        const ContactBatch<B> b = evaluate_contacts<Law, B>(s, p, st, t, c + w, dt, update_history, max_overlap);
        commit_contacts<Law>(st, c, a, block, c - first);
        commit_contacts<Law>(st, c + w, b, block, c + w - first);
        note(c, a.too_deep);
        note(c + w, b.too_deep);
      }
      for (; c + w <= end; c += w) {
        const ContactBatch<B> a = evaluate_contacts<Law, B>(s, p, st, t, c, dt, update_history, max_overlap);
        commit_contacts<Law>(st, c, a, block, c - first);
        note(c, a.too_deep);
      }
    }
    for (; c < end; ++c) {
      const ContactBatch<double> a = evaluate_contacts<Law, double>(s, p, st, t, c, dt, update_history, max_overlap);
      commit_contacts<Law>(st, c, a, block, c - first);
      note(c, a.too_deep);
    }
    if (st.shear_jx) mirror_periodic_contacts<Law>(s, p, st, box, t, first, end, block, dt, update_history);
    sink(first, end - first, block);
  }
  return first_too_deep;
}

}  // namespace dilatant
