// A static column under gravity whose contact forces carry the weight exactly: the
// coarse-grained stress satisfies the momentum balance d sigma_ab/dr_b = rho g_a
// (compression positive) at every point away from the floor (MercuryCG self-test).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <initializer_list>
#include <vector>

#include "dilatant/analysis/cg_frame.hpp"
#include "dilatant/analysis/coarse_grainer.hpp"
#include "dilatant/analysis/derived_fields.hpp"
#include "dilatant/analysis/point_fields.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis::test {
namespace {

constexpr double d = 0.8e-3, g = 9.81, c = 3 * d;
constexpr int nxy = 12, nz = 40;

// Simple cubic stack of touching spheres on a floor at z = 0, periodic in x and y.
// The contact below each particle carries its weight and that of all above it; each
// particle also presses on its +x neighbour with a constant force (self-balancing).
io::Frame static_column(const io::Domain& domain) {
  io::Frame f;
  auto index = [](int i, int j, int k) { return static_cast<std::int64_t>((k * nxy + j) * nxy + i); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nxy; ++j)
      for (int i = 0; i < nxy; ++i) add_particle(f, {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d}, {0, 0, 0}, d / 2, 2500.0);
  const double m = f.mass.front();
  const double lateral = 3e-4;  // N
  const double lx = domain.hi[0] - domain.lo[0];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nxy; ++j)
      for (int i = 0; i < nxy; ++i) {
        const double carried = m * g * (nz - k);
        if (k > 0) {
          add_contact(f, index(i, j, k), index(i, j, k - 1), {0, 0, carried}, {0, 0, d});
        } else {
          f.wall_contact_id.push_back(index(i, j, k));
          f.wall_contact_wall.push_back(0);
          f.wall_contact_force.push_back({0, 0, carried});
          f.wall_contact_point.push_back({(i + 0.5) * d, (j + 0.5) * d, 0.0});
        }
        // Pair with the +x neighbour across the periodic boundary too: branch by minimum image.
        const int right = (i + 1) % nxy;
        double branch_x = (i + 0.5) * d - (right + 0.5) * d;
        branch_x -= lx * std::nearbyint(branch_x / lx);
        add_contact(f, index(i, j, k), index(right, j, k), {-lateral, 0, 0}, {branch_x, 0, 0});
      }
  return f;
}

class MomentumBalance : public ::testing::TestWithParam<ContactWeight> {};

TEST_P(MomentumBalance, StaticColumnBalancesGravity) {
  io::Domain domain = box_domain(nxy * d, nxy * d, nz * d, {1, 1, 0});
  domain.gravity = {0, 0, -g};
  ScratchDir dir;
  const CgFrame cg = make_cg_frame(through_file(dir.file("column.h5"), static_column(domain), domain), domain);
  const CoarseGrainer grainer(cg, c, GetParam());
  const double h = 1e-3 * c;
  auto sigma = [&](const Eigen::Vector3d& r) { return derive(grainer.at(r), 2500.0).stress; };
  for (double z : {3.1e-3, 8.77e-3, 15.0e-3, 24.4e-3}) {
    const Eigen::Vector3d r(2.31e-3, 7.7e-3, z);
    const double rho = grainer.at(r).rho;
    const Eigen::Vector3d ez(0, 0, h), ex(h, 0, 0);
    const double dszz_dz = (sigma(r + ez)(2, 2) - sigma(r - ez)(2, 2)) / (2 * h);
    const double dsxx_dx = (sigma(r + ex)(0, 0) - sigma(r - ex)(0, 0)) / (2 * h);
    const double weight_density = rho * g;  // |rho g_z|
    if (GetParam() == ContactWeight::line_integral) {
      // Exact line integral: the balance holds identically; only the O(h^2) central
      // difference and round-off remain (measured 2e-8 relative); tolerance 1e-6.
      EXPECT_NEAR(dszz_dz, -weight_density, 1e-6 * weight_density) << "z = " << z;
      EXPECT_NEAR(dsxx_dx, 0.0, 1e-6 * weight_density) << "z = " << z;
    } else {
      // Contact-point weight: the balance is only approximate (measured
      // errors up to 5% on this lattice); tolerance 20%.
      EXPECT_NEAR(dszz_dz, -weight_density, 0.2 * weight_density) << "z = " << z;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Weights, MomentumBalance,
                         ::testing::Values(ContactWeight::line_integral, ContactWeight::contact_point),
                         [](const ::testing::TestParamInfo<ContactWeight>& param_info) {
                           return param_info.param == ContactWeight::line_integral ? "LineIntegral" : "ContactPoint";
                         });

}  // namespace
}  // namespace dilatant::analysis::test
