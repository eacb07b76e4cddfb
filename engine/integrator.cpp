#include "dilatant/engine/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dilatant/kernels/simd.hpp"

namespace dilatant {

namespace {

template <bool FreeOnly>
DisplacementBound drift_range(ParticleStore& p, double dt, std::size_t begin, std::size_t end) {
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  const Group* __restrict group = p.group.data();
  if constexpr (FreeOnly) {
#pragma GCC ivdep
    for (std::size_t n = begin; n < end; ++n) {
      const bool free = group[n] == Group::free;
      x[n] = free ? x[n] + dt * vx[n] : x[n];
      y[n] = free ? y[n] + dt * vy[n] : y[n];
      z[n] = free ? z[n] + dt * vz[n] : z[n];
    }
  } else {
#pragma GCC ivdep
    for (std::size_t n = begin; n < end; ++n) x[n] += dt * vx[n], y[n] += dt * vy[n], z[n] += dt * vz[n];
  }
  // In SIMD batches by hand: GCC 12 does not vectorise max reductions of doubles
  // without -ffast-math. |v|^2 is not finite if a velocity is not.
  using simd::Batch;
  constexpr std::size_t w = simd::width;
  const Batch big(std::numeric_limits<double>::max());
  const double* v[3] = {vx, vy, vz};
  const double* c[3] = {x, y, z};
  Batch v2max_b(0.0), xmax_b(0.0);
  Batch vmin_b[3] = {big, big, big}, vmax_b[3] = {-big, -big, -big};
  auto not_finite_b = Batch(0.0) != Batch(0.0);
  std::size_t n = begin;
  for (; n + w <= end; n += w) {
    Batch v2(0.0), cmax(0.0);
    for (int a = 0; a < 3; ++a) {
      const Batch va = Batch::load_unaligned(v[a] + n);
      v2 = v2 + va * va;
      vmin_b[a] = simd::min(vmin_b[a], va), vmax_b[a] = simd::max(vmax_b[a], va);
      cmax = simd::max(cmax, simd::abs(Batch::load_unaligned(c[a] + n)));
    }
    not_finite_b = not_finite_b | !(v2 <= big);
    v2max_b = simd::max(v2max_b, v2);
    xmax_b = simd::max(xmax_b, cmax);
  }
  alignas(64) double lanes[8][w];
  v2max_b.store_aligned(lanes[0]);
  xmax_b.store_aligned(lanes[1]);
  for (int a = 0; a < 3; ++a) vmin_b[a].store_aligned(lanes[2 + a]), vmax_b[a].store_aligned(lanes[5 + a]);
  // The lanes start at 0 and at -+big: folding them in is right even when the block
  // had no whole batch (a block is never empty).
  double v2max = 0, xmax = 0, vmin[3], vmax[3];
  bool not_finite = simd::any(not_finite_b);
  for (int a = 0; a < 3; ++a) vmin[a] = lanes[2 + a][0], vmax[a] = lanes[5 + a][0];
  for (std::size_t l = 0; l < w; ++l) {
    v2max = std::max(v2max, lanes[0][l]), xmax = std::max(xmax, lanes[1][l]);
    for (int a = 0; a < 3; ++a) vmin[a] = std::min(vmin[a], lanes[2 + a][l]), vmax[a] = std::max(vmax[a], lanes[5 + a][l]);
  }
  for (; n < end; ++n) {
    const double v2 = vx[n] * vx[n] + vy[n] * vy[n] + vz[n] * vz[n];
    not_finite |= !(v2 <= std::numeric_limits<double>::max());
    v2max = std::max(v2max, v2);
    xmax = std::max(xmax, std::max(std::fabs(x[n]), std::max(std::fabs(y[n]), std::fabs(z[n]))));
    for (int a = 0; a < 3; ++a) vmin[a] = std::min(vmin[a], v[a][n]), vmax[a] = std::max(vmax[a], v[a][n]);
  }
  DisplacementBound b{};
  if (not_finite) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    b = {{nan, nan, nan}, {nan, nan, nan}, nan};
    return b;
  }
  // dt v_a is rounded by at most 1e-16 of dt |v|; the sum x + dt v by an ulp of x.
  const double length = dt * std::sqrt(v2max);
  const double room = 1e-12 * length + 0x1p-51 * xmax;
  for (int a = 0; a < 3; ++a) b.lo[a] = dt * vmin[a] - room, b.hi[a] = dt * vmax[a] + room;
  b.length = length + room;
  return b;
}

}  // namespace

DisplacementBound drift(ParticleStore& p, double dt, std::size_t begin, std::size_t end) {
  return drift_range<false>(p, dt, begin, end);
}

DisplacementBound drift_free(ParticleStore& p, double dt, std::size_t begin, std::size_t end) {
  return drift_range<true>(p, dt, begin, end);
}

}  // namespace dilatant
