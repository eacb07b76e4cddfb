// A prescribed simple shear u_x = gdot z on a lattice gives |gdot| = gdot, and the
// mass balance d rho/dt + div j = 0 holds for moving particles (MercuryCG self-test).
#include <Eigen/Core>
#include <cstdint>
#include <gtest/gtest.h>
#include <initializer_list>
#include <memory>

#include "dilatant/analysis/cg_frame.hpp"
#include "dilatant/analysis/coarse_grainer.hpp"
#include "dilatant/analysis/derived_fields.hpp"
#include "dilatant/analysis/point_fields.hpp"
#include "dilatant/common/counter_rng.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "synthetic_frames.hpp"

namespace dilatant::analysis::test {
namespace {

TEST(StrainRate, SimpleShearGivesItsShearRate) {
  const double c = 2.4e-3, spacing = 0.4e-3, gdot = 37.5;
  const int nxy = 24, nz = 60;  // periodic 9.6 mm in x and y, 24 mm tall
  const io::Domain domain = box_domain(nxy * spacing, nxy * spacing, nz * spacing, {1, 1, 0});
  io::Frame frame;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nxy; ++j)
      for (int i = 0; i < nxy; ++i) {
        const double z = (k + 0.5) * spacing;
        add_particle(frame, {(i + 0.5) * spacing, (j + 0.5) * spacing, z}, {gdot * z + 0.3, 0.0, 0.0}, 0.2e-3,
                     2500.0);
      }
  ScratchDir dir;
  const CgFrame cg = make_cg_frame(through_file(dir.file("shear.h5"), frame, domain), domain);
  const CoarseGrainer grainer(cg, c);
  for (double z : {9.0e-3, 11.37e-3, 13.1e-3}) {
    // At a single point the lattice sum only approximates the continuum identity
    // int x_c dW/dr_b = -delta_bc (error ~1e-3 with 6 sites per cutoff). Averaging the
    // linear fields over a 4x4x4 grid of offsets within one lattice cell -- as the
    // layer average does -- cancels the lattice harmonics below the 4th, leaving
    // ~1e-5 (measured up to 8e-6); tolerance 5e-5.
    PointFields mean;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) {
          mean += grainer.at(Eigen::Vector3d(1.234e-3 + i * spacing / 4, 5.1e-3 + j * spacing / 4,
                                             z + k * spacing / 4));
        }
    mean *= 1.0 / 64.0;
    const DerivedFields d = derive(mean, 2500.0);
    const double mean_z = z + 1.5 * spacing / 4;
    EXPECT_NEAR(d.shear_rate, gdot, 5e-5 * gdot) << "z = " << z;
    EXPECT_NEAR(d.velocity_gradient(0, 2), gdot, 5e-5 * gdot);
    EXPECT_NEAR(d.velocity[0], gdot * mean_z + 0.3, 1e-5 * gdot * c);
  }
}

TEST(StrainRate, MassBalanceOfMovingParticles) {
  // d rho/dt by central differences of frames at t +- dt (ballistic motion), against
  // -div j at t. Truncation is ~(v dt/c)^2 ~ 2e-9 relative for dt = 1e-7 s; round-off
  // in the rho difference ~eps rho/dt ~ 1e-6 of rho/c.
  const double c = 2.4e-3, length = 12e-3, dt = 1e-7;
  const io::Domain domain = box_domain(length, length, length, {1, 1, 1});
  const CounterStreams rng(5);
  io::Frame frames[3];
  for (std::uint64_t i = 0; i < 3000; ++i) {
    const Eigen::Vector3d x(length * rng.uniform(i, 0), length * rng.uniform(i, 1), length * rng.uniform(i, 2));
    const Eigen::Vector3d v(rng.normal(i, 3), rng.normal(i, 4), rng.normal(i, 5));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d xk = x + (k - 1) * dt * v;
      add_particle(frames[k], {xk[0], xk[1], xk[2]}, {v[0], v[1], v[2]}, 0.3e-3, 2500.0);
    }
  }
  const CgFrame before = make_cg_frame(frames[0], domain), now = make_cg_frame(frames[1], domain),
                after = make_cg_frame(frames[2], domain);
  const CoarseGrainer g_before(before, c), g_now(now, c), g_after(after, c);
  for (int p = 0; p < 10; ++p) {
    const Eigen::Vector3d probe(1e-3 * (p + 0.5), 6e-3 + 0.3e-3 * p, 11e-3 - 0.9e-3 * p);
    const double drho_dt = (g_after.at(probe).rho - g_before.at(probe).rho) / (2 * dt);
    const PointFields f = g_now.at(probe);
    const double div_j = f.grad_momentum.trace();
    // Scale: rho * (1 m/s) / c, the size of div j for unit-variance velocities.
    EXPECT_NEAR(drho_dt + div_j, 0.0, 1e-5 * f.rho / c) << "probe " << p;
  }
}

}  // namespace
}  // namespace dilatant::analysis::test
