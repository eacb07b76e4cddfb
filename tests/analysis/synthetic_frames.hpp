#pragma once
// Frames built by the tests themselves: lattices, random packs, and a file round trip
// through dilatant_io so the analysis reads what it would read from a run.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/frame_writer.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::analysis::test {

class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("dilatant_analysis_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline io::Domain box_domain(double lx, double ly, double lz, std::array<int, 3> periodic) {
  io::Domain d;
  d.lo = {0.0, 0.0, 0.0};
  d.hi = {lx, ly, lz};
  d.periodic = periodic;
  d.density = 2500.0;
  d.mean_diameter = 0.8e-3;
  return d;
}

inline void add_particle(io::Frame& f, const io::Vec3& x, const io::Vec3& v, double radius, double density) {
  f.id.push_back(static_cast<std::int64_t>(f.id.size()));
  f.position.push_back(x);
  f.velocity.push_back(v);
  f.angular_velocity.push_back({0.0, 0.0, 0.0});
  f.radius.push_back(radius);
  f.mass.push_back(density * 4.0 / 3.0 * pi * radius * radius * radius);
  f.group.push_back(io::group_free);
}

inline void add_contact(io::Frame& f, std::int64_t i, std::int64_t j, const io::Vec3& force, const io::Vec3& branch) {
  f.contact_ids.push_back({i, j});
  f.contact_force.push_back(force);
  f.contact_branch.push_back(branch);
}

// Writes the frames to `path` and reads the first one back, exercising the file path.
inline io::Frame through_file(const std::string& path, const io::Frame& frame, const io::Domain& domain) {
  io::RunMetadata meta;
  meta.scenario = "synthetic";
  meta.domain = domain;
  {
    io::FrameWriter writer(path, meta);
    writer.append(frame);
  }
  io::FrameReader reader(path);
  return reader.read(reader.steps().front());
}

}  // namespace dilatant::analysis::test
