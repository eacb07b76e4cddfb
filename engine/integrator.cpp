#include "dilatant/engine/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dilatant/kernels/simd.hpp"

namespace dilatant {

namespace {

template <bool FreeOnly>
double drift_range(ParticleStore& p, double dt, std::size_t begin, std::size_t end) {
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
  Batch v2max_b(0.0), xmax_b(0.0);
  auto not_finite_b = Batch(0.0) != Batch(0.0);
  std::size_t n = begin;
  for (; n + w <= end; n += w) {
    const Batch a = Batch::load_unaligned(vx + n), b = Batch::load_unaligned(vy + n), c = Batch::load_unaligned(vz + n);
    const Batch v2 = a * a + b * b + c * c;
    not_finite_b = not_finite_b | !(v2 <= big);
    v2max_b = simd::max(v2max_b, v2);
    xmax_b = simd::max(xmax_b, simd::max(simd::abs(Batch::load_unaligned(x + n)),
                                         simd::max(simd::abs(Batch::load_unaligned(y + n)),
                                                   simd::abs(Batch::load_unaligned(z + n)))));
  }
  alignas(64) double lanes[2][w];
  v2max_b.store_aligned(lanes[0]);
  xmax_b.store_aligned(lanes[1]);
  double v2max = 0, xmax = 0;
  bool not_finite = simd::any(not_finite_b);
  for (std::size_t l = 0; l < w; ++l) v2max = std::max(v2max, lanes[0][l]), xmax = std::max(xmax, lanes[1][l]);
  for (; n < end; ++n) {
    const double v2 = vx[n] * vx[n] + vy[n] * vy[n] + vz[n] * vz[n];
    not_finite |= !(v2 <= std::numeric_limits<double>::max());
    v2max = std::max(v2max, v2);
    xmax = std::max(xmax, std::max(std::fabs(x[n]), std::max(std::fabs(y[n]), std::fabs(z[n]))));
  }
  if (not_finite) return std::numeric_limits<double>::quiet_NaN();
  return dt * std::sqrt(v2max) * (1 + 1e-12) + 0x1p-51 * xmax;
}

}  // namespace

double drift(ParticleStore& p, double dt, std::size_t begin, std::size_t end) {
  return drift_range<false>(p, dt, begin, end);
}

double drift_free(ParticleStore& p, double dt, std::size_t begin, std::size_t end) {
  return drift_range<true>(p, dt, begin, end);
}

}  // namespace dilatant
