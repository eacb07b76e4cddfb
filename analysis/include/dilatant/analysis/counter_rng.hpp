#pragma once
// Counter-based random numbers: every draw is a pure function of (seed, stream, index),
// so results do not depend on call order, threads, or the standard library (no
// std::*_distribution, whose output differs between implementations).
#include <cmath>
#include <cstdint>

namespace dilatant::analysis {

class CounterRng {
 public:
  explicit CounterRng(std::uint64_t seed) : seed_(seed) {}

  // 64 well-mixed bits for the counter (stream, index): SplitMix64's finaliser applied
  // to the seed and each counter word in turn.
  std::uint64_t bits(std::uint64_t stream, std::uint64_t index) const {
    std::uint64_t h = mix(seed_ + 0x9e3779b97f4a7c15ULL);
    h = mix(h ^ (stream + 0x632be59bd9b4e019ULL));
    return mix(h ^ (index + 0x85157af5ULL));
  }

  // Uniform in [0, 1), 53 random bits.
  double uniform(std::uint64_t stream, std::uint64_t index) const {
    return static_cast<double>(bits(stream, index) >> 11) * 0x1.0p-53;
  }

  // Uniform integer in [0, n); bias below 2^-53 * n, irrelevant for resampling.
  std::uint64_t below(std::uint64_t n, std::uint64_t stream, std::uint64_t index) const {
    const auto k = static_cast<std::uint64_t>(uniform(stream, index) * static_cast<double>(n));
    return k < n ? k : n - 1;
  }

  // Standard normal by Box-Muller from the two uniforms at indices 2k and 2k+1.
  double normal(std::uint64_t stream, std::uint64_t k) const {
    const double u1 = 1.0 - uniform(stream, 2 * k);  // (0, 1]: log is finite
    const double u2 = uniform(stream, 2 * k + 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t seed_;
};

}  // namespace dilatant::analysis
