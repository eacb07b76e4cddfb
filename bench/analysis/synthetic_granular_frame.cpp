#include "synthetic_granular_frame.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/io/frame_writer.hpp"

namespace dilatant::bench {

using dilatant::CounterStreams;

SyntheticBox shear_cell_box() { return {7400, {0, 0, 0}, {9.6e-3, 9.6e-3, 40e-3}, {1, 1, 0}}; }
SyntheticBox hopper_box() { return {53125, {-10e-3, 0, -2e-3}, {10e-3, 8e-3, 158e-3}, {0, 1, 1}}; }

io::Domain synthetic_domain(const SyntheticBox& box) {
  io::Domain d;
  for (int a = 0; a < 3; ++a) {
    d.lo[static_cast<std::size_t>(a)] = box.lo[a];
    d.hi[static_cast<std::size_t>(a)] = box.hi[a];
    d.periodic[static_cast<std::size_t>(a)] = box.periodic[a];
  }
  d.gravity = {0, 0, -9.81};
  d.density = 2500.0;
  d.mean_diameter = 0.8e-3;
  return d;
}

io::Frame synthetic_frame(const SyntheticBox& box, std::uint64_t seed, std::int64_t step) {
  const CounterStreams rng(seed);
  io::Frame f;
  f.step = step;
  f.time = static_cast<double>(step) * 1e-6;
  const std::size_t n = box.particles;
  for (std::uint64_t i = 0; i < n; ++i) {
    io::Vec3 x{};
    for (std::size_t a = 0; a < 3; ++a) x[a] = box.lo[a] + (box.hi[a] - box.lo[a]) * rng.uniform(i, a);
    const double r = 0.5e-3 * (0.64 + 0.32 * rng.uniform(i, 3));
    f.id.push_back(static_cast<std::int64_t>(i));
    f.position.push_back(x);
    f.velocity.push_back({0.1 * rng.normal(i, 2), 0.1 * rng.normal(i, 3), 0.1 * rng.normal(i, 4)});
    f.angular_velocity.push_back({0, 0, 0});
    f.radius.push_back(r);
    f.mass.push_back(2500.0 * 4.0 / 3.0 * pi * r * r * r);
    f.group.push_back(0);
  }
  for (std::uint64_t i = 0; i < n; ++i) {
    for (std::uint64_t c = 0; c < 3; ++c) {
      const double u = 2 * rng.uniform(i, 10 + 3 * c) - 1, phi = 2 * pi * rng.uniform(i, 11 + 3 * c);
      const double s = std::sqrt(1 - u * u), length = 0.8e-3;
      f.contact_ids.push_back({static_cast<std::int64_t>(i), static_cast<std::int64_t>(rng.below(n, i, 20 + c))});
      f.contact_branch.push_back({length * s * std::cos(phi), length * s * std::sin(phi), length * u});
      f.contact_force.push_back({1e-4 * s * std::cos(phi), 1e-4 * s * std::sin(phi), 1e-4 * u});
    }
  }
  return f;
}

void write_synthetic_run(const std::string& path, const SyntheticBox& box, int frames) {
  io::RunMetadata meta;
  meta.scenario = "synthetic";
  meta.domain = synthetic_domain(box);
  io::WriterOptions options;
  options.mode = io::OpenMode::overwrite;
  io::FrameWriter writer(path, meta, options);
  for (int k = 0; k < frames; ++k) writer.append(synthetic_frame(box, static_cast<std::uint64_t>(k), 100000LL * k));
}

}  // namespace dilatant::bench
