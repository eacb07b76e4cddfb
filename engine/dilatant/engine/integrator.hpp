#pragma once
// The integrator's loops over a range of particles (LIGGGHTS fix nve/sphere): the
// half kicks, gravity and the drift. Each is a plain loop over arrays, so that it
// vectorises; the callers run them one after another over L1-sized blocks.
#include <cstddef>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/particle_store.hpp"

namespace dilatant {

// Half a velocity Verlet kick. The factors are fix nve/sphere's dt/2/m and
// dt/2/0.4/(r^2 m), computed with its arithmetic once per particle (the same values
// it recomputes every step), and zero for kinematic particles, which keep the
// velocity they were given.
// With `twice`, the step's last half kick and the next step's first, which use the
// same force: the same two additions, in one pass over the velocities.
template <bool Twice = false>
inline void kick(ParticleStore& p, const double* __restrict kv, const double* __restrict kw, std::size_t begin,
          std::size_t end) {
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  double* __restrict wx = p.wx.data();
  double* __restrict wy = p.wy.data();
  double* __restrict wz = p.wz.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict fz = p.fz.data();
  const double* __restrict tx = p.tx.data();
  const double* __restrict ty = p.ty.data();
  const double* __restrict tz = p.tz.data();
#pragma GCC ivdep  // the arrays are distinct (restrict on locals does not convince GCC 12)
  for (std::size_t n = begin; n < end; ++n) {
    const double ax = kv[n] * fx[n], ay = kv[n] * fy[n], az = kv[n] * fz[n];
    const double bx = kw[n] * tx[n], by = kw[n] * ty[n], bz = kw[n] * tz[n];
    if constexpr (Twice) {
      vx[n] = (vx[n] + ax) + ax, vy[n] = (vy[n] + ay) + ay, vz[n] = (vz[n] + az) + az;
      wx[n] = (wx[n] + bx) + bx, wy[n] = (wy[n] + by) + by, wz[n] = (wz[n] + bz) + bz;
    } else {
      vx[n] += ax, vy[n] += ay, vz[n] += az;
      wx[n] += bx, wy[n] += by, wz[n] += bz;
    }
  }
}

// m g on the free particles of [begin, end).
inline void add_gravity(ParticleStore& p, const Vec3d& g, std::size_t begin, std::size_t end) {
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  const Group* __restrict group = p.group.data();
  const double* __restrict mass = p.mass.data();
#pragma GCC ivdep
  for (std::size_t n = begin; n < end; ++n) {
    const bool free = group[n] == Group::free;
    fx[n] = free ? fx[n] + mass[n] * g.x : fx[n];
    fy[n] = free ? fy[n] + mass[n] * g.y : fy[n];
    fz[n] = free ? fz[n] + mass[n] * g.z : fz[n];
  }
}

/// Bounds on the displacements of a block of particles, for the skin check: per
/// axis a the least and the largest displacement along a, and the largest length.
/// A drift returns those of its own step, dt v, with room for the rounding of dt v
/// and of the sum (an ulp of the largest coordinate); NaN everywhere if a velocity
/// is not finite.
struct DisplacementBound {
  double lo[3], hi[3];
  double length;
};

// The drift of [begin, end): x += dt v, and its DisplacementBound. The bound is a second
// loop over the block, still in L1.
DisplacementBound drift(ParticleStore& p, double dt, std::size_t begin, std::size_t end);
/// The same for the free particles of [begin, end) only; the kinematic ones stay
/// (the bound still covers their velocities).
DisplacementBound drift_free(ParticleStore& p, double dt, std::size_t begin, std::size_t end);

}  // namespace dilatant
