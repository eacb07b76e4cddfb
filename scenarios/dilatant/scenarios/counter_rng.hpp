#pragma once
// Counter-based random numbers: the value for (seed, stream, counter) is a hash, so
// results never depend on call order, thread count or the standard library.
#include <cstdint>

namespace dilatant {

class CounterRng {
 public:
  CounterRng(uint64_t seed, uint64_t stream) : key_(mix(seed ^ mix(stream + 0x9e3779b97f4a7c15ULL))) {}

  uint64_t bits(uint64_t counter) const { return mix(key_ ^ mix(counter)); }
  /// Uniform in [0, 1): the top 53 bits of the hash.
  double uniform(uint64_t counter) const { return static_cast<double>(bits(counter) >> 11) * 0x1.0p-53; }
  double uniform(uint64_t counter, double lo, double hi) const { return lo + (hi - lo) * uniform(counter); }

 private:
  static uint64_t mix(uint64_t z) {  // splitmix64 finaliser
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  uint64_t key_;
};

}  // namespace dilatant
