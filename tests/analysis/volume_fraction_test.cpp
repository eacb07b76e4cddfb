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
#include "dilatant/analysis/lucy_kernel.hpp"
#include "dilatant/analysis/point_fields.hpp"
#include "dilatant/common/constants.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis::test {
namespace {

TEST(VolumeFraction, UniformRandomPackGivesItsVolumeFraction) {
  const double c = 2.4e-3, radius = 0.4e-3, length = 24e-3;
  const std::size_t n = 15000;
  const io::Domain domain = box_domain(length, length, length, {1, 1, 1});
  const CounterStreams rng(2024);
  io::Frame frame;
  for (std::uint64_t i = 0; i < n; ++i) {
    add_particle(frame, {length * rng.uniform(i, 0), length * rng.uniform(i, 1), length * rng.uniform(i, 2)},
                 {0, 0, 0}, radius, 2500.0);
  }
  ScratchDir dir;
  const CgFrame cg = make_cg_frame(through_file(dir.file("pack.h5"), frame, domain), domain);
  const CoarseGrainer grainer(cg, c);

  // 4x4x4 probes 6 mm apart: kernel supports (diameter 4.8 mm) do not overlap, so the
  // 64 values are independent samples.
  std::vector<Eigen::Vector3d> probes;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) probes.emplace_back((i + 0.3) * 6e-3, (j + 0.6) * 6e-3, (k + 0.1) * 6e-3);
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

}  // namespace
}  // namespace dilatant::analysis::test
