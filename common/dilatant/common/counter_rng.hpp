#pragma once
// Counter-based random numbers: the value for (seed, stream, counter) is a hash, so
// results never depend on call order, thread count or the standard library (no
// std::*_distribution, whose output differs between implementations).
#include <cmath>
#include <cstdint>

#include "dilatant/common/constants.hpp"

namespace dilatant {

/// One stream of a seed. The scenarios' particle placements (and with them every
/// committed result) depend on these bits: do not change the mixing.
class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t stream) : key_(mix(seed ^ mix(stream + 0x9e3779b97f4a7c15ULL))) {}

  std::uint64_t bits(std::uint64_t counter) const { return mix(key_ ^ mix(counter)); }
  /// Uniform in [0, 1): the top 53 bits of the hash.
  double uniform(std::uint64_t counter) const { return static_cast<double>(bits(counter) >> 11) * 0x1.0p-53; }
  double uniform(std::uint64_t counter, double lo, double hi) const { return lo + (hi - lo) * uniform(counter); }
  /// Uniform integer in [0, n); bias below 2^-53 * n, irrelevant for resampling.
  std::uint64_t below(std::uint64_t n, std::uint64_t counter) const {
    const auto k = static_cast<std::uint64_t>(uniform(counter) * static_cast<double>(n));
    return k < n ? k : n - 1;
  }
  /// Standard normal by Box-Muller from the uniforms at counters 2k and 2k+1.
  double normal(std::uint64_t k) const {
    const double u1 = 1.0 - uniform(2 * k);  // (0, 1]: log is finite
    const double u2 = uniform(2 * k + 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {  // splitmix64 finaliser
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t key_;
};

/// Every stream of one seed, addressed as (stream, counter): for code that draws
/// from many streams (a bootstrap replicate each, a particle each).
class CounterStreams {
 public:
  explicit CounterStreams(std::uint64_t seed) : seed_(seed) {}

  CounterRng stream(std::uint64_t s) const { return CounterRng(seed_, s); }
  std::uint64_t bits(std::uint64_t s, std::uint64_t counter) const { return stream(s).bits(counter); }
  double uniform(std::uint64_t s, std::uint64_t counter) const { return stream(s).uniform(counter); }
  double uniform(std::uint64_t s, std::uint64_t counter, double lo, double hi) const {
    return stream(s).uniform(counter, lo, hi);
  }
  std::uint64_t below(std::uint64_t n, std::uint64_t s, std::uint64_t counter) const {
    return stream(s).below(n, counter);
  }
  double normal(std::uint64_t s, std::uint64_t k) const { return stream(s).normal(k); }

 private:
  std::uint64_t seed_;
};

}  // namespace dilatant
