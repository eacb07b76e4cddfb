// Side by side with LIGGGHTS 3.8: the golden runs in tests/data/liggghts (made with
// Debian's liggghts, see the README there) restarted in dilatant from the same
// state, with the same model, walls, gravity, timestep, skin and history rule.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/lammps_dump.hpp"

namespace {

using namespace dilatant;

const std::string data_dir = DILATANT_TEST_DATA_DIR "/liggghts/";
constexpr double mean_diameter = 0.8e-3;  // m

// The reference.in set-up: periodic 6 x 6 mm in x and y, bounded 0..12 mm in z,
// Table 1 hooke (hertz/reference.in: hertz with tangential damping), bottom plane
// sliding at 0.5 m/s in x, top plane at rest, gravity.
Simulation make_simulation(const DumpFrame& initial, HistoryMode history,
                           ContactModel model = ContactModel::hooke, bool tangential_damping = false,
                           bool two_sided_periodic_pairs = false) {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.006, 0.006, 0.012};
  d.periodic = {true, true, false};
  SimulationSettings s;
  s.timestep = 1e-6;
  s.skin = 1e-4;
  s.gravity = {0, 0, -9.81};
  s.contact.history = history;
  s.model = model;
  s.contact.tangential_damping = tangential_damping;
  s.two_sided_periodic_pairs = two_sided_periodic_pairs;
  Material m;  // Table 1
  Simulation sim(d, {m}, s);
  for (const DumpParticle& p : initial.particles) {
    ParticleInit q = p.particle;
    q.mass = p.mass;  // LIGGGHTS's own masses, as printed at full precision
    sim.add_particle(q);
  }
  Wall bottom = Wall::plane({0, 0, 0}, {0, 0, 1});
  bottom.velocity = {0.5, 0, 0};  // `shear x 0.5`: slides, does not move
  sim.add_wall(bottom);
  sim.add_wall(Wall::plane({0, 0, 0.012}, {0, 0, -1}));
  return sim;
}

std::map<int64_t, DumpParticle> by_id(const DumpFrame& f) {
  std::map<int64_t, DumpParticle> m;
  for (const DumpParticle& p : f.particles) m[p.particle.id] = p;
  return m;
}

// Largest distance between a particle's position here and in the reference dump.
double max_position_error(const Simulation& sim, const DumpFrame& reference) {
  const auto ref = by_id(reference);
  const ParticleStore& p = sim.particles();
  double worst = 0;
  for (std::size_t n = 0; n < p.size(); ++n) {
    const Vec3d r = ref.at(p.id[n]).particle.position;
    // The same periodic image: compare through the minimum image.
    const Vec3d d = sim.domain().minimum_image(p.position(n), r);
    worst = std::max(worst, std::sqrt(dot(d, d)));
  }
  return worst;
}

// The codes differ in the order in which contact forces are summed onto a particle
// and in how a periodic image is formed (x_j + L, then subtract, in LIGGGHTS), i.e.
// by round-off (1e-16 relative, 1e-19 m in position) that grows over dense contact.
constexpr double agreement = 1e-8 * mean_diameter;  // issue 2's bound, 8e-12 m

TEST(LiggghtsAgreement, SetupForcesMatchStepZero) {
  const DumpFrame initial = read_dump(data_dir + "initial.dump");
  const DumpFrame step0 = read_dump(data_dir + "step0.dump");
  Simulation sim = make_simulation(initial, HistoryMode::keep_until_rebuild);
  sim.setup();
  // step0.dump's forces are not read by read_dump; compare through a short run's
  // first half kick instead: after setup, forces must be those LIGGGHTS printed.
  // Normal forces here are ~1e-5..1e-3 N; summation order changes the last bits only.
  std::map<int64_t, Vec3d> f;
  {
    std::ifstream in(data_dir + "step0.dump");
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
    }
    for (std::size_t n = 0; n < step0.particles.size() && std::getline(in, line); ++n) {
      std::istringstream row(line);
      double v[19];
      for (double& x : v) row >> x;
      f[static_cast<int64_t>(v[0])] = {v[13], v[14], v[15]};
      // LIGGGHTS's setup evaluation does not advance the shear history, so every torque is 0.
      EXPECT_EQ(v[16], 0.0);
    }
  }
  const ParticleStore& p = sim.particles();
  double worst = 0, scale = 0;
  for (std::size_t n = 0; n < p.size(); ++n) {
    const Vec3d d = p.force(n) - f.at(p.id[n]);
    worst = std::max(worst, std::sqrt(dot(d, d)));
    scale = std::max(scale, std::sqrt(dot(f.at(p.id[n]), f.at(p.id[n]))));
    EXPECT_EQ(p.tx[n], 0.0);
  }
  // Overlaps here are ~1e-9 m, known only to the ulp of the coordinates (~1e-18 m
  // at 6 mm); LIGGGHTS forms periodic images as x_j + L first, which moves the
  // overlap by an ulp or so: kn * 4 ulp = 2e4 N/m * 4e-18 m ~ 1e-13 N.
  EXPECT_GT(scale, 1e-6);
  EXPECT_LT(worst, 1e-13);
}

// A bed resting on the plane that slides under it, riding with it: 500 steps with
// 5 neighbour rebuilds and 42 re-touches that reuse a separated pair's kept shear.
TEST(LiggghtsAgreement, BedRidingSlidingWall500Steps) {
  const DumpFrame initial = read_dump(data_dir + "initial.dump");
  ASSERT_EQ(initial.particles.size(), 324u);
  Simulation sim = make_simulation(initial, HistoryMode::keep_until_rebuild);
  sim.run(500);
  EXPECT_LT(max_position_error(sim, read_dump(data_dir + "final.dump")), agreement);
}

// A bed at rest when the plane starts sliding: Coulomb-limited wall contacts and
// a shock through the bed (|dv| up to 0.2 m/s). LIGGGHTS rebuilds its list at step
// 384; there it keeps the history of a pair that separated earlier only if the pair
// overlaps again in the rebuild step's positions (fix_contact_history.cpp stores every
// pair whose contact flag is set, neigh_gran.cpp restores those that overlap), and
// drops that of a pair touching at the last evaluation that no longer overlaps.
// dilatant's keep_until_rebuild does the same; before it did, the final state differed
// by 2.6e-9 m (3e-6 d); measured now: 8.6e-16 m. Both checks use issue 2's bound.
TEST(LiggghtsAgreement, WallStartsSlidingUnderBed) {
  const DumpFrame initial = read_dump(data_dir + "onset/initial.dump");
  Simulation sim = make_simulation(initial, HistoryMode::keep_until_rebuild);
  sim.run(380);
  EXPECT_LT(max_position_error(sim, read_dump(data_dir + "onset/step380.dump")), agreement);
  sim.run(120);
  EXPECT_LT(max_position_error(sim, read_dump(data_dir + "onset/final.dump")), agreement);
}

// Model hertz with LIGGGHTS's default tangential damping (hertz/reference.in), from
// the onset state: the bed, settled under hooke, is at rest when the plane starts
// sliding. Contacts touch down and lift off throughout, and there Hertz amplifies
// round-off: gamma_n, gamma_t ~ deltan^(1/4), so an ulp of the coordinates (9e-19 m)
// in a new contact's overlap (deltan ~ 1e-14 m) changes its damping forces by 1e-5
// of themselves. Pairs across a periodic boundary must then be formed and evaluated as
// LIGGGHTS does with newton off (pair_kernel.hpp, two_sided_periodic_pairs): with a
// single minimum-image evaluation the step-500 states differed by 2.1e-13 m (2.6e-10 d), and the set-up
// forces of 46 particles by up to 5e-15 N (now 3e-20 N: summation order). Measured now:
// 8.6e-17 m (1.07e-13 d), which is LIGGGHTS against itself on 1 and 2 ranks for this
// case: 8.6e-17 m with the domain split in x, 3.8e-17 m split in y (hertz/stats.txt).
// The bound is 10 times that.
constexpr double hertz_round_off = 1e-12 * mean_diameter;  // 8e-16 m

TEST(LiggghtsAgreement, HertzWallStartsSlidingUnderBed) {
  const DumpFrame initial = read_dump(data_dir + "onset/initial.dump");
  Simulation sim = make_simulation(initial, HistoryMode::keep_until_rebuild, ContactModel::hertz, true, true);
  sim.run(500);
  EXPECT_LT(max_position_error(sim, read_dump(data_dir + "hertz/final.dump")), hertz_round_off);
}

// The default, one evaluation per pair (j receives exactly -F_i), on the same case:
// the periodic pairs' two sides differ from LIGGGHTS's by round-off that Hertz
// amplifies as above, so the states part by a few 1e-10 d in 500 steps (measured
// 2.1e-10 d, 1.7e-13 m). The bound, 1e-9 d, holds the default to that level: a
// difference in the physics (a formula, a missing term) shows at 1e-6 d or more.
TEST(LiggghtsAgreement, HertzOneSidedPeriodicPairsWithinAmplifiedRoundOff) {
  const DumpFrame initial = read_dump(data_dir + "onset/initial.dump");
  Simulation sim = make_simulation(initial, HistoryMode::keep_until_rebuild, ContactModel::hertz, true, false);
  sim.run(500);
  const double error = max_position_error(sim, read_dump(data_dir + "hertz/final.dump"));
  std::printf("hertz, one-sided periodic pairs: %.3g d\n", error / mean_diameter);
  EXPECT_LT(error, 1e-9 * mean_diameter);
}

}  // namespace
