#pragma once
// The loop over a contiguous range of the neighbour pair list: gathers both
// particles, builds the contact geometry (minimum image on periodic axes) and
// evaluates the contact law. Writes per-pair results only, never per-particle ones,
// so ranges can run concurrently and the per-particle sum stays in a fixed order.
#include <cstddef>
#include <cstdint>

#include "dilatant/kernels/contact_response.hpp"
#include "dilatant/kernels/simd.hpp"

namespace dilatant {

inline constexpr int max_pair_constants = 5;

/// Read-only particle fields the pair loop needs (structure of arrays).
struct PairParticleView {
  const double *x, *y, *z;
  const double *vx, *vy, *vz;
  const double *wx, *wy, *wz;
  const double* radius;
};

/// Periodic box lengths and their inverses; inverse 0 on a bounded axis turns the
/// minimum-image shift off without a branch.
struct MinimumImage {
  double length[3];
  double inverse[3];
};

/// The pair list and its per-pair state and results.
struct PairListView {
  const int64_t* i;
  const int64_t* j;
  const double* constants[max_pair_constants];
  const double* friction;
  double *shear_x, *shear_y, *shear_z;
  double* touching;  // 1 while the pair overlaps, else 0
  double *fx, *fy, *fz;
  double *tix, *tiy, *tiz;
  double *tjx, *tjy, *tjz;
};

template <class Model, class T>
inline void pair_forces_lanes(const ContactSettings& s, const PairParticleView& p, const MinimumImage& box,
                              const PairListView& l, std::size_t k, double dt, bool update_history) {
  using L = simd::Lanes<T>;
  const auto i = L::load_index(l.i + k);
  const auto j = L::load_index(l.j + k);
  const T zero(0.0);
  const T half(0.5);

  Vec3<T> d{L::gather(p.x, i) - L::gather(p.x, j), L::gather(p.y, i) - L::gather(p.y, j),
            L::gather(p.z, i) - L::gather(p.z, j)};
  d.x = d.x - T(box.length[0]) * simd::nearest(d.x * T(box.inverse[0]));
  d.y = d.y - T(box.length[1]) * simd::nearest(d.y * T(box.inverse[1]));
  d.z = d.z - T(box.length[2]) * simd::nearest(d.z * T(box.inverse[2]));
  const T ri = L::gather(p.radius, i);
  const T rj = L::gather(p.radius, j);
  const T rsum = ri + rj;
  const T rsq = dot(d, d);
  const auto touching = rsq < rsum * rsum;

  Vec3<T> shear{L::load(l.shear_x + k), L::load(l.shear_y + k), L::load(l.shear_z + k)};
  const Vec3<T> shear_old = shear;
  ContactForces<T> f{{zero, zero, zero}, {zero, zero, zero}, {zero, zero, zero}};
  if (simd::any(touching)) {
    const T r = simd::sqrt(rsq);
    const T rinv = T(1.0) / r;
    ContactKinematics<T> kin;
    kin.en = rinv * d;
    kin.deltan = rsum - r;
    kin.vr = {L::gather(p.vx, i) - L::gather(p.vx, j), L::gather(p.vy, i) - L::gather(p.vy, j),
              L::gather(p.vz, i) - L::gather(p.vz, j)};
    kin.wi = {L::gather(p.wx, i), L::gather(p.wy, i), L::gather(p.wz, i)};
    kin.wj = {L::gather(p.wx, j), L::gather(p.wy, j), L::gather(p.wz, j)};
    kin.cri = ri - half * kin.deltan;
    kin.crj = rj - half * kin.deltan;
    T c[max_pair_constants];
    for (int n = 0; n < Model::constant_count; ++n) c[n] = L::load(l.constants[n] + k);
    const T mu = L::load(l.friction + k);
    f = contact_response<Model, T>(s, c, mu, kin, shear, dt, update_history);
    const ContactForces<T> none{{zero, zero, zero}, {zero, zero, zero}, {zero, zero, zero}};
    f.force = select<T>(touching, f.force, none.force);
    f.torque_i = select<T>(touching, f.torque_i, none.torque_i);
    f.torque_j = select<T>(touching, f.torque_j, none.torque_j);
  }
  const Vec3<T> separated = s.history == HistoryMode::keep_until_rebuild ? shear_old : Vec3<T>{zero, zero, zero};
  shear = select<T>(touching, shear, separated);

  L::store(l.shear_x + k, shear.x);
  L::store(l.shear_y + k, shear.y);
  L::store(l.shear_z + k, shear.z);
  L::store(l.touching + k, simd::select(touching, T(1.0), zero));
  L::store(l.fx + k, f.force.x);
  L::store(l.fy + k, f.force.y);
  L::store(l.fz + k, f.force.z);
  L::store(l.tix + k, f.torque_i.x);
  L::store(l.tiy + k, f.torque_i.y);
  L::store(l.tiz + k, f.torque_i.z);
  L::store(l.tjx + k, f.torque_j.x);
  L::store(l.tjy + k, f.torque_j.y);
  L::store(l.tjz + k, f.torque_j.z);
}

/// Pairs [begin, end): full SIMD batches, then the remainder with the scalar
/// reference (the two agree bit for bit, which the tests check).
template <class Model, bool UseSimd>
inline void pair_forces(const ContactSettings& s, const PairParticleView& p, const MinimumImage& box,
                        const PairListView& l, std::size_t begin, std::size_t end, double dt,
                        bool update_history) {
  std::size_t k = begin;
  if constexpr (UseSimd) {
    for (; k + simd::width <= end; k += simd::width)
      pair_forces_lanes<Model, simd::Batch>(s, p, box, l, k, dt, update_history);
  }
  for (; k < end; ++k) pair_forces_lanes<Model, double>(s, p, box, l, k, dt, update_history);
}

}  // namespace dilatant
