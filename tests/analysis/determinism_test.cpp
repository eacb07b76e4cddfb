// The parallel evaluation gives bitwise the same fields for 1 and 2 threads.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <tbb/task_arena.h>
#include <vector>

#include "dilatant/analysis/cg_frame.hpp"
#include "dilatant/analysis/coarse_grainer.hpp"
#include "dilatant/analysis/point_fields.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis::test {
namespace {

TEST(Determinism, ThreadCountDoesNotChangeResults) {
  const double length = 9.6e-3;
  const io::Domain domain = box_domain(length, length, length, {1, 1, 0});
  const CounterStreams rng(3);
  io::Frame f;
  for (std::uint64_t i = 0; i < 4000; ++i) {
    add_particle(f, {length * rng.uniform(i, 0), length * rng.uniform(i, 1), length * rng.uniform(i, 2)},
                 {rng.normal(i, 3), rng.normal(i, 4), rng.normal(i, 5)}, 0.4e-3, 2500.0);
    if (i > 0) add_contact(f, static_cast<std::int64_t>(i), static_cast<std::int64_t>(i - 1), {rng.normal(i, 6), 0.1, 0.2}, {1e-4, -2e-4, 3e-4});
  }
  const CgFrame cg = make_cg_frame(f, domain);
  const CoarseGrainer grainer(cg, 2.4e-3);
  std::vector<Eigen::Vector3d> probes;
  for (int k = 0; k < 200; ++k) probes.emplace_back(length * rng.uniform(1000, 3 * k), length * rng.uniform(1000, 3 * k + 1), length * rng.uniform(1000, 3 * k + 2));
  std::vector<PointFields> one, two;
  tbb::task_arena(1).execute([&] { one = grainer.at(probes); });
  tbb::task_arena(2).execute([&] { two = grainer.at(probes); });
  for (std::size_t k = 0; k < probes.size(); ++k) {
    EXPECT_EQ(one[k].rho, two[k].rho);
    EXPECT_TRUE(one[k].contact_stress == two[k].contact_stress);
    EXPECT_TRUE(one[k].grad_momentum == two[k].grad_momentum);
  }
}

}  // namespace
}  // namespace dilatant::analysis::test
