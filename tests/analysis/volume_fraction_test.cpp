// A uniform random pack: the coarse-grained volume fraction is unbiased, sum_i V_i
// integrates W to 1, so E[phi] = N V_p / V_box exactly; its scatter is known too.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

#include "dilatant/analysis/cg_frame.hpp"
#include "dilatant/analysis/coarse_grainer.hpp"
#include "dilatant/analysis/derived_fields.hpp"
#include "dilatant/analysis/lucy_kernel.hpp"
#include "dilatant/analysis/point_fields.hpp"
#include "dilatant/common/constants.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis::test {
namespace {

// 4x4x4 probes 6 mm apart in the 24 mm box: kernel supports (diameter 4.8 mm) do not
// overlap, so the 64 values are independent samples.
std::vector<Eigen::Vector3d> independent_probes() {
  std::vector<Eigen::Vector3d> probes;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) probes.emplace_back((i + 0.3) * 6e-3, (j + 0.6) * 6e-3, (k + 0.1) * 6e-3);
  return probes;
}

// n spheres at uniform random positions in a cube of side `length`, sphere i of radius
// radius_of(i).
template <class Radius>
io::Frame random_pack(std::size_t n, double length, std::uint64_t seed, const Radius& radius_of) {
  const CounterStreams rng(seed);
  io::Frame frame;
  for (std::uint64_t i = 0; i < n; ++i) {
    add_particle(frame, {length * rng.uniform(i, 0), length * rng.uniform(i, 1), length * rng.uniform(i, 2)},
                 {0, 0, 0}, radius_of(i), 2500.0);
  }
  return frame;
}

TEST(VolumeFraction, UniformRandomPackGivesItsVolumeFraction) {
  const double c = 2.4e-3, radius = 0.4e-3, length = 24e-3;
  const std::size_t n = 15000;
  const io::Domain domain = box_domain(length, length, length, {1, 1, 1});
  const io::Frame frame = random_pack(n, length, 2024, [&](std::uint64_t) { return radius; });
  ScratchDir dir;
  const CgFrame cg = make_cg_frame(through_file(dir.file("pack.h5"), frame, domain), domain);
  const CoarseGrainer grainer(cg, c);

  const std::vector<Eigen::Vector3d> probes = independent_probes();
  double mean = 0.0;
  for (const PointFields& f : grainer.at(probes)) mean += f.phi / static_cast<double>(probes.size());

  const double particle_volume = 4.0 / 3.0 * pi * radius * radius * radius;
  const double box_volume = length * length * length;
  const double expected = static_cast<double>(n) * particle_volume / box_volume;
  // Var(phi) at one probe = n V_p^2 int W^2 / V_box (Poisson limit); int W^2 by 6-point
  // Gauss-Legendre in r, exact for this polynomial.
  const LucyKernel w(c);
  const double x[6] = {-0.9324695142, -0.6612093865, -0.2386191861, 0.2386191861, 0.6612093865, 0.9324695142};
  const double g[6] = {0.1713244924, 0.3607615730, 0.4679139346, 0.4679139346, 0.3607615730, 0.1713244924};
  double w2 = 0.0;
  for (int k = 0; k < 6; ++k) {
    const double r = 0.5 * c * (x[k] + 1.0);
    const double wk = w.weight(r * r);
    w2 += 0.5 * c * g[k] * 4.0 * pi * r * r * wk * wk;
  }
  const double sigma_one = std::sqrt(static_cast<double>(n) * particle_volume * particle_volume * w2 / box_volume);
  const double sigma_mean = sigma_one / std::sqrt(static_cast<double>(probes.size()));
  EXPECT_NEAR(mean, expected, 4.0 * sigma_mean) << "expected " << expected << " +- " << sigma_mean;
  EXPECT_GT(sigma_mean, 0.0);
}

// A random binary mixture, equal numbers of 0.6 and 1.0 mm spheres: the local mean
// diameter counts each particle once, (0.6 + 1.0) / 2 = 0.8 mm, the volume-weighted one
// weighs them by volume, (0.6^4 + 1.0^4) / (0.6^3 + 1.0^3) = 0.929 mm: 16 % apart.
TEST(VolumeFraction, LocalDiametersOfABinaryMixture) {
  const double c = 2.4e-3, length = 24e-3;
  const double d_small = 0.6e-3, d_large = 1.0e-3;
  const std::size_t n = 15000;
  const io::Domain domain = box_domain(length, length, length, {1, 1, 1});
  const io::Frame frame = random_pack(n, length, 7, [&](std::uint64_t i) { return 0.5 * (i % 2 ? d_large : d_small); });
  ScratchDir dir;
  const CgFrame cg = make_cg_frame(through_file(dir.file("mixture.h5"), frame, domain), domain);
  const CoarseGrainer grainer(cg, c);
  const std::vector<Eigen::Vector3d> probes = independent_probes();
  double number = 0.0, volume = 0.0;
  for (const PointFields& f : grainer.at(probes)) {
    const DerivedFields d = derive(f, 2500.0);
    number += d.diameter / static_cast<double>(probes.size());
    volume += d.volume_diameter / static_cast<double>(probes.size());
  }
  const double expected_volume = (std::pow(d_small, 4) + std::pow(d_large, 4)) /
                                 (std::pow(d_small, 3) + std::pow(d_large, 3));
  // About 80 particles under each kernel: a probe's mixture ratio scatters by ~1/sqrt(80)
  // of the 0.2 mm half-difference (2.2e-5 m), its mean over 64 independent probes by
  // ~3e-6 m; 1 % (8e-6 m) is over 2.5 of those and far below the 0.13 mm between the two.
  EXPECT_NEAR(number, 0.5 * (d_small + d_large), 0.01 * number);
  EXPECT_NEAR(volume, expected_volume, 0.01 * volume);
}

}  // namespace
}  // namespace dilatant::analysis::test
