// An isotropically compressed periodic box: the coarse-grained pressure averaged over
// the box equals the virial pressure sum_c f.r / (3V), because every contact's psi
// integrates to 1 over space. The box is short enough that periodic images matter.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

#include "dilatant/analysis/cg_frame.hpp"
#include "dilatant/analysis/coarse_grainer.hpp"
#include "dilatant/analysis/derived_fields.hpp"
#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/analysis/point_fields.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis::test {
namespace {

TEST(VirialPressure, BoxAverageEqualsVirial) {
  const double c = 2.4e-3, length = 7.0e-3, radius = 0.5e-3, stiffness = 2e4;
  const io::Domain domain = box_domain(length, length, length, {1, 1, 1});
  const PeriodicBox box = PeriodicBox::from_domain(domain);
  const CounterStreams rng(99);
  io::Frame f;
  const std::size_t n = 1200;  // phi ~ 1.8 with overlaps: strongly compressed
  for (std::uint64_t i = 0; i < n; ++i) {
    add_particle(f, {length * rng.uniform(i, 0), length * rng.uniform(i, 1), length * rng.uniform(i, 2)},
                 {0, 0, 0}, radius, 2500.0);
  }
  double virial = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector3d xi(f.position[i][0], f.position[i][1], f.position[i][2]);
      const Eigen::Vector3d xj(f.position[j][0], f.position[j][1], f.position[j][2]);
      const Eigen::Vector3d r = box.minimum_image(xi - xj);
      const double overlap = 2 * radius - r.norm();
      if (overlap <= 0) continue;
      const Eigen::Vector3d force = stiffness * overlap * r.normalized();
      add_contact(f, static_cast<std::int64_t>(i), static_cast<std::int64_t>(j), {force[0], force[1], force[2]},
                  {r[0], r[1], r[2]});
      virial += force.dot(r);
    }
  virial /= 3.0 * length * length * length;
  ASSERT_GT(f.contact_count(), 1000u);

  ScratchDir dir;
  const CgFrame cg = make_cg_frame(through_file(dir.file("box.h5"), f, domain), domain);
  const CoarseGrainer grainer(cg, c);
  // Trapezoid rule on a periodic grid: for this C^2 field with 12 points per box
  // (h ~ c/4) the error is measured at 6e-6 relative; tolerance 1e-4.
  const int grid = 12;
  std::vector<Eigen::Vector3d> probes;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j)
      for (int k = 0; k < grid; ++k) probes.emplace_back(length * i / grid, length * j / grid, length * k / grid);
  double mean_pressure = 0.0;
  for (const PointFields& p : grainer.at(probes)) mean_pressure += derive(p, 2500.0).pressure;
  mean_pressure /= static_cast<double>(probes.size());
  EXPECT_NEAR(mean_pressure, virial, 1e-4 * virial);
}

}  // namespace
}  // namespace dilatant::analysis::test
