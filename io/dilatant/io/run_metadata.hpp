#pragma once
// Attributes stored once per frame file (root and /domain attributes).
#include <array>
#include <cstdint>
#include <string>

namespace dilatant::io {

struct Domain {
  std::array<double, 3> lo{0.0, 0.0, 0.0};  // m
  std::array<double, 3> hi{0.0, 0.0, 0.0};  // m
  std::array<int, 3> periodic{0, 0, 0};     // 0/1 per axis
  std::array<double, 3> gravity{0.0, 0.0, 0.0};  // m/s^2
  double density = 0.0;        // kg/m^3, particle material density
  double mean_diameter = 0.0;  // m
};

struct RunMetadata {
  int format_version = 1;
  std::string dilatant_version;
  std::string simd_arch;
  int threads = 1;
  std::int64_t seed = 0;
  std::string scenario;
  std::string config;  // resolved configuration, TOML text
  Domain domain;
};

inline constexpr int frame_format_version = 1;

}  // namespace dilatant::io
