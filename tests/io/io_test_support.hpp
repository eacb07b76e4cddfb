#pragma once
// Shared helpers for the io tests: a scratch directory and a frame with known content.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::io::test {

// A fresh directory per test under the system temp dir, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("dilatant_io_") + info->test_suite_name() + "_" + info->name() + "_" +
             std::to_string(std::rand()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline RunMetadata sample_metadata() {
  RunMetadata m;
  m.dilatant_version = "0.1.0";
  m.simd_arch = "avx512";
  m.threads = 2;
  m.seed = -1234567890123LL;
  m.scenario = "shear_cell";
  m.config = "[material]\ndensity = 2500.0 # kg/m^3\n";
  m.domain.lo = {0.0, 0.0, -0.001};
  m.domain.hi = {0.0096, 0.0096, 0.041};
  m.domain.periodic = {1, 1, 0};
  m.domain.gravity = {0.0, 0.0, -9.81};
  m.domain.density = 2500.0;
  m.domain.mean_diameter = 0.0008;
  return m;
}

// Values depend on (step, index) with non-representable fractions, so an exact
// comparison after the round trip proves no precision was lost.
inline Frame sample_frame(std::int64_t step, std::size_t n, std::size_t contacts, std::size_t walls) {
  Frame f;
  f.step = step;
  f.time = static_cast<double>(step) * 1e-6 / 3.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) + static_cast<double>(step) / 7.0;
    f.id.push_back(static_cast<std::int64_t>(1000 + i));
    f.position.push_back({x / 3.0, -x / 11.0, x * 1e-3 / 13.0});
    f.velocity.push_back({x / 17.0, 1.0 / (x + 1.0), -x});
    f.angular_velocity.push_back({1e3 / (x + 3.0), 0.1, -0.2});
    f.radius.push_back(4e-4 * (1.0 + x / (10.0 * static_cast<double>(n))));
    f.mass.push_back(1e-6 / (x + 1.0));
    f.group.push_back(static_cast<std::uint8_t>(i % 2));
  }
  for (std::size_t c = 0; c < contacts; ++c) {
    const double x = static_cast<double>(c) + 0.1;
    // Ids of the frame's particles (the writer checks them), several contacts per particle.
    const std::size_t a = n > 0 ? c % n : 0, b = n > 0 ? (c + 1) % n : 0;
    f.contact_ids.push_back({static_cast<std::int64_t>(1000 + a), static_cast<std::int64_t>(1000 + b)});
    f.contact_force.push_back({x / 3.0, x / 7.0, -x / 9.0});
    f.contact_branch.push_back({1e-4 / x, 2e-4, -3e-4 / (x + 1.0)});
  }
  for (std::size_t k = 0; k < walls; ++k) {
    const double x = static_cast<double>(k) + 0.3;
    f.wall_contact_id.push_back(static_cast<std::int64_t>(1000 + k));
    f.wall_contact_wall.push_back(static_cast<std::int32_t>(k % 3));
    f.wall_contact_force.push_back({0.0, 0.0, x / 3.0});
    f.wall_contact_point.push_back({x / 7.0, x / 11.0, 0.0});
  }
  return f;
}

}  // namespace dilatant::io::test
