// Conservation laws in a fully periodic box without walls or gravity: a few hundred
// polydisperse spheres (0.64-0.96 mm) at random non-overlapping positions with random
// velocities and spins, colliding.
//   - Linear momentum: every pair force enters i and j with opposite signs, so the
//     total changes only by round-off (1e-12 of sum |m v|, see below).
//   - With e = 1 (gamma_n = 0: ln 1 = 0) and mu = 0 (no tangential force, so no
//     torque and the spins stay constant), the energy
//     kinetic (translational + rotational) + sum over contacts of kn deltan^2 / 2
//     is conserved up to velocity Verlet's error.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <gtest/gtest.h>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/hooke.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::Simulation;
using dilatant::Vec3d;

constexpr double box_length = 7e-3;  // m
constexpr int particle_count = 300;  // solid fraction ~0.3

dilatant::Domain periodic_box() {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {box_length, box_length, box_length};
  d.periodic = {true, true, true};
  return d;
}

// Random sequential placement (rejection) with the counter-based generator.
void add_gas(Simulation& sim, uint64_t seed, double speed) {
  std::vector<Vec3d> placed;
  std::vector<double> radii;
  const dilatant::Domain d = periodic_box();
  for (uint64_t k = 0; placed.size() < static_cast<std::size_t>(particle_count); ++k) {
    const double r = dtest::uniform(seed, k, 0, 3.2e-4, 4.8e-4);
    const Vec3d x{dtest::uniform(seed, k, 1, 0, box_length), dtest::uniform(seed, k, 2, 0, box_length),
                  dtest::uniform(seed, k, 3, 0, box_length)};
    bool free = true;
    for (std::size_t n = 0; n < placed.size() && free; ++n) {
      const Vec3d dx = d.minimum_image(x, placed[n]);
      free = dot(dx, dx) > (r + radii[n] + 1e-5) * (r + radii[n] + 1e-5);
    }
    if (!free) continue;
    const auto id = static_cast<int64_t>(placed.size());
    const Vec3d v{dtest::uniform(seed, k, 4, -speed, speed), dtest::uniform(seed, k, 5, -speed, speed),
                  dtest::uniform(seed, k, 6, -speed, speed)};
    const Vec3d w{dtest::uniform(seed, k, 7, -500, 500), dtest::uniform(seed, k, 8, -500, 500),
                  dtest::uniform(seed, k, 9, -500, 500)};
    sim.add_particle({id, x, v, w, r});
    placed.push_back(x);
    radii.push_back(r);
  }
}

Vec3d momentum(const Simulation& sim, double* abs_sum) {
  const auto& p = sim.particles();
  Vec3d total{0, 0, 0};
  *abs_sum = 0;
  for (std::size_t n = 0; n < p.size(); ++n) {
    const Vec3d mv = p.mass[n] * p.velocity(n);
    total = total + mv;
    *abs_sum += std::sqrt(dot(mv, mv));
  }
  return total;
}

// Counts contacts that begin (pairs touching now that did not touch at the last call).
struct CollisionCounter {
  std::set<std::pair<int64_t, int64_t>> touching;
  int64_t collisions = 0;
  void update(const Simulation& sim) {
    std::set<std::pair<int64_t, int64_t>> now;
    for (const auto& c : sim.pair_contact_records())
      now.insert({std::min(c.id_i, c.id_j), std::max(c.id_i, c.id_j)});
    for (const auto& k : now) collisions += touching.count(k) ? 0 : 1;
    touching.swap(now);
  }
};

// Momentum is summed in index order; each step's change is a sum of ~N force
// contributions of opposite sign, each rounded to ~1e-16 relative, so after 2000
// steps the drift is a random walk of order sqrt(2000 N) * 1e-16 * (typical
// impulse) -- far below 1e-12 of sum |m v|, which a single unmatched force in any
// step would exceed by orders of magnitude.
TEST(Conservation, LinearMomentumTable1) {
  Simulation sim(periodic_box(), {dtest::table1()}, dtest::table1_settings(1e-6));
  add_gas(sim, 21, 1.0);
  double abs0 = 0;
  const Vec3d p0 = momentum(sim, &abs0);
  CollisionCounter counter;
  for (int block = 0; block < 20; ++block) {
    for (int s = 0; s < 100; ++s) {
      sim.run(1);
      counter.update(sim);
    }
    double abs_now = 0;
    const Vec3d p = momentum(sim, &abs_now);
    EXPECT_NEAR(p.x, p0.x, 1e-12 * abs0) << "step " << sim.step();
    EXPECT_NEAR(p.y, p0.y, 1e-12 * abs0) << "step " << sim.step();
    EXPECT_NEAR(p.z, p0.z, 1e-12 * abs0) << "step " << sim.step();
  }
  // The check means something only if the particles collided, and dissipated.
  EXPECT_GT(counter.collisions, particle_count / 2);
  double abs_end = 0;
  momentum(sim, &abs_end);
  EXPECT_LT(abs_end, 0.95 * abs0);
}

// Energy with e = 1, mu = 0 at dt = 0.1 us (t_c/dt ~ 110-180 over the size range):
// velocity Verlet's energy error for a linear contact is O((omega0 dt)^2) of the
// colliding pair's energy, both while it lasts and, because the spring switches on
// between steps, left over after it (1-d analysis of the same scheme: <= 1.5 % at
// omega0 dt = 0.25, i.e. coefficient <= 0.25). Here omega0 dt <= 0.031 (the 0.64 mm
// pair), so each collision is off by <= 2.4e-4 of its pair's energy, with random
// sign. A collision holds at most the relative kinetic energy of its two particles,
// on average ~2E/N; so |dE|/E <= 2.4e-4 * 2 * (collisions so far) / N, a bound
// that the test takes as its tolerance (a worst case: measured, 212 collisions
// and a largest error of 4.6e-6, a tenth of the bound). Measured momentum drift
// in the test above: 7e-17 of sum |m v|.
TEST(Conservation, EnergyElasticFrictionless) {
  dilatant::Material m = dtest::table1();
  m.restitution = 1.0;
  m.friction = 0.0;
  const double pc = dilatant::Hooke::pair_constants(dtest::table1_settings().contact, dilatant::combine(m, m), 2e-4, 1e-7)[1];
  EXPECT_EQ(pc, 0.0) << "gamma_n must be exactly 0 for e = 1";
  const double dt = 1e-7;
  Simulation sim(periodic_box(), {m}, dtest::table1_settings(dt));
  add_gas(sim, 22, 2.0);
  const dilatant::MaterialPair mp = dilatant::combine(m, m);
  auto total_energy = [&] {
    double e = sim.kinetic_energy();
    const auto& p = sim.particles();
    for (const auto& c : sim.pair_contact_records()) {
      const std::size_t a = sim.index_of(c.id_i), b = sim.index_of(c.id_j);
      const double ra = p.radius[a], rb = p.radius[b];
      const double meff = p.mass[a] * p.mass[b] / (p.mass[a] + p.mass[b]);
      const double kn = dilatant::Hooke::pair_constants(sim.settings().contact, mp, ra * rb / (ra + rb), meff)[0];
      const double deltan = ra + rb - std::sqrt(dot(c.branch, c.branch));
      e += 0.5 * kn * deltan * deltan;
    }
    return e;
  };
  sim.setup();
  const double e0 = total_energy();
  CollisionCounter counter;
  double worst = 0;
  for (int s = 0; s < 2000; ++s) {
    sim.run(1);
    counter.update(sim);
    if (s % 50 == 49) {
      const double err = std::fabs(total_energy() - e0) / e0;
      const double bound = 2.4e-4 * 2.0 * static_cast<double>(counter.collisions) / particle_count + 1e-12;
      EXPECT_LE(err, bound) << "step " << sim.step() << ", " << counter.collisions << " collisions";
      worst = std::max(worst, err / bound);
    }
  }
  EXPECT_GT(counter.collisions, 20) << "too few collisions to test anything";
  RecordProperty("collisions", static_cast<int>(counter.collisions));
  RecordProperty("worst_error_over_bound", std::to_string(worst));
}

}  // namespace
