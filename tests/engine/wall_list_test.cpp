// The wall contacts' candidate list against a brute-force search over every particle
// and every wall: planes (axis-aligned, oblique, translating), rectangles,
// triangles and a mesh, in a box periodic along x and y, with particles fast enough
// to enter and leave the walls' reach many times between rebuilds.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <initializer_list>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/triangle_mesh.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/engine/wall_contacts.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::Simulation;
using dilatant::Vec3d;
using dilatant::Wall;

constexpr double mm = 1e-3;

dilatant::Domain box() {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {8 * mm, 8 * mm, 8 * mm};
  d.periodic = {true, true, false};
  return d;
}

std::vector<Wall> walls() {
  std::vector<Wall> w;
  w.push_back(Wall::plane({0, 0, 0}, {0, 0, 1}));                                  // floor
  Wall ceiling = Wall::plane({0, 0, 8 * mm}, {0, 0, -1});                          // comes down
  ceiling.velocity = {0, 0, -0.5};
  ceiling.translates = true;
  w.push_back(ceiling);
  w.push_back(Wall::plane({6 * mm, 0, 0}, {1, 0, 1}));                             // oblique
  w.push_back(Wall::rectangle({2 * mm, 1 * mm, 1 * mm}, {0, 5 * mm, 0}, {0, 0, 4 * mm}));  // a fin
  w.push_back(Wall::triangle({4 * mm, 4 * mm, 2 * mm}, {7 * mm, 4 * mm, 2 * mm}, {4 * mm, 7 * mm, 5 * mm}));
  // A ridge of four triangles along x under the particles (one contact on the ridge).
  using Tri = std::array<Vec3d, 3>;
  const Vec3d r0{1 * mm, 6 * mm, 3 * mm}, r1{7 * mm, 6 * mm, 3 * mm};
  const Vec3d l0{1 * mm, 4 * mm, 2 * mm}, l1{7 * mm, 4 * mm, 2 * mm};
  const Vec3d q0{1 * mm, 8 * mm, 2 * mm}, q1{7 * mm, 8 * mm, 2 * mm};
  for (const Wall& t : dilatant::triangle_mesh({Tri{r0, l0, l1}, Tri{r0, l1, r1}, Tri{r0, r1, q1}, Tri{r0, q1, q0}}, 0))
    w.push_back(t);
  return w;
}

// A dilute gas: up to 300 spheres of radius 0.3-0.45 mm on a lattice, clear of the
// walls, velocities up to 1.5 m/s (a particle crosses the 0.1 mm skin in ~70 steps),
// every tenth frozen.
void add_gas(Simulation& sim, const std::vector<Wall>& walls, uint64_t seed) {
  int64_t id = 0;
  for (int ix = 0; ix < 6; ++ix)
    for (int iy = 0; iy < 6; ++iy)
      for (int iz = 0; iz < 9 && id < 300; ++iz) {
        const auto k = static_cast<uint64_t>(ix * 100 + iy * 10 + iz);
        const double r = dtest::uniform(seed, k, 0, 0.3 * mm, 0.45 * mm);
        const Vec3d x{(ix + 0.3) * 8 * mm / 6, (iy + 0.6) * 8 * mm / 6, (iz + 0.55) * 0.85 * mm};
        const bool clear = std::all_of(walls.begin(), walls.end(), [&](const Wall& w) {
          const Vec3d d = x - w.closest(x).point;
          return dot(d, d) > (r + 0.05 * mm) * (r + 0.05 * mm);
        });
        if (!clear) continue;
        const Vec3d v{dtest::uniform(seed, k, 1, -1.5, 1.5), dtest::uniform(seed, k, 2, -1.5, 1.5),
                      dtest::uniform(seed, k, 3, -1.5, 1.5)};
        dilatant::ParticleInit p{id, x, v, {0, 0, dtest::uniform(seed, k, 4, -300, 300)}, r};
        if (id % 10 == 9) p.group = dilatant::Group::kinematic, p.velocity = {0, 0, 0};
        sim.add_particle(p);
        ++id;
      }
}

dilatant::SimulationSettings settings(double skin, int threads) {
  dilatant::SimulationSettings s = dtest::table1_settings(1e-6);
  s.skin = skin;
  s.threads = threads;
  s.gravity = {0, 0, -9.81};
  return s;
}

// The walls a particle touches, by the rule the engine documents: the closest point
// of each wall in order, within the radius, on an active feature, and a mesh
// triangle reaching a point another triangle of its mesh already touches at is the
// same contact. Every particle against every wall.
std::set<std::pair<int64_t, int>> touching_brute_force(const Simulation& sim) {
  std::set<std::pair<int64_t, int>> out;
  const auto& p = sim.particles();
  const auto& w = sim.walls();
  for (std::size_t n = 0; n < p.size(); ++n) {
    if (!p.is_free(n)) continue;
    const double r = p.radius[n];
    std::vector<std::pair<int, Vec3d>> mesh_points;
    for (std::size_t k = 0; k < w.size(); ++k) {
      const Wall::Closest c = w[k].closest(p.position(n));
      const Vec3d d = p.position(n) - c.point;
      if (!c.active || !(dot(d, d) < r * r)) continue;
      if (w[k].mesh >= 0) {
        const bool seen = std::any_of(mesh_points.begin(), mesh_points.end(), [&](const auto& m) {
          const Vec3d e = c.point - m.second;
          return m.first == w[k].mesh && dot(e, e) <= 1e-18 * r * r;
        });
        if (seen) continue;
        mesh_points.push_back({w[k].mesh, c.point});
      }
      out.insert({p.id[n], static_cast<int>(k)});
    }
  }
  return out;
}

std::set<std::pair<int64_t, int>> touching_reported(const Simulation& sim) {
  std::set<std::pair<int64_t, int>> out;
  for (const auto& c : sim.wall_contact_records()) out.insert({c.id, c.wall});
  return out;
}

// At a rebuild (with and without a reorder), every free particle lists exactly the
// walls within r + margin of it, ascending.
TEST(WallList, CandidatesAreExactlyTheFreeParticlesWithinReach) {
  const double skin = 1e-4;
  Simulation sim(box(), {dtest::table1()}, settings(skin, 1));
  add_gas(sim, walls(), 3);
  for (const Wall& w : walls()) sim.add_wall(w);
  std::size_t expected_count = 0;
  for (int round = 0; round < 6; ++round) {
    sim.run(200);
    sim.rebuild(round % 2 == 0);
    const auto& p = sim.particles();
    const auto& c = sim.wall_contacts();
    const double margin = dilatant::WallContacts::margin_in_skins * skin;
    for (std::size_t n = 0; n < p.size(); ++n) {
      std::vector<int> expected;
      for (std::size_t k = 0; k < sim.walls().size(); ++k) {
        const Vec3d d = p.position(n) - sim.walls()[k].closest(p.position(n)).point;
        if (p.is_free(n) && dot(d, d) <= (p.radius[n] + margin) * (p.radius[n] + margin))
          expected.push_back(static_cast<int>(k));
      }
      std::vector<int> listed;
      for (std::size_t k = c.row_begin(n); k < c.row_end(n); ++k) listed.push_back(c.wall(k));
      ASSERT_EQ(listed, expected) << "particle id " << p.id[n] << ", round " << round;
      expected_count += expected.size();
    }
    // The search must have something to find, and must not list everything.
    EXPECT_LT(expected_count, (round + 1) * p.size() * sim.walls().size() / 4);
  }
  EXPECT_GT(expected_count, 200u);
}

TEST(WallList, NoContactMissedAsParticlesEnterAndLeaveTheSkin) {
  for (double skin : {2e-5, 1e-4, 4e-4}) {
    SCOPED_TRACE("skin " + std::to_string(skin));
    Simulation sim(box(), {dtest::table1()}, settings(skin, 2));
    // Seed 4 of physics_support's stream (the common CounterRng): about one gas in three
    // stays below the overlap limit as the ceiling comes down; this test is about the
    // wall list, not about that limit.
    add_gas(sim, walls(), 4);
    for (const Wall& w : walls()) sim.add_wall(w);
    std::size_t contacts = 0, started = 0;
    std::set<std::pair<int64_t, int>> before;
    for (int step = 0; step < 3000; ++step) {  // the ceiling comes down 1.5 mm
      sim.run(1);
      const auto reported = touching_reported(sim);
      ASSERT_EQ(reported, touching_brute_force(sim)) << "step " << step;
      contacts += reported.size();
      for (const auto& c : reported) started += before.count(c) == 0;
      before = reported;
    }
    // Enough traffic for the test to mean something: contacts made and broken
    // again and again, through many rebuilds.
    EXPECT_GT(started, 200u);
    EXPECT_GT(contacts, 3000u);
    std::printf("skin %g: %zu contact-steps, %zu contacts made, %zu rebuilds\n", skin, contacts, started,
                sim.neighbors().builds());
    EXPECT_GT(sim.neighbors().builds(), 10u);
  }
}

// Particles at rest never trigger a rebuild: a translating wall must find them by
// itself (its list is made again whenever it has moved half a skin).
TEST(WallList, ATranslatingWallReachesRestingParticles) {
  dilatant::SimulationSettings s = settings(1e-4, 1);
  s.gravity = {0, 0, 0};
  Simulation sim(box(), {dtest::table1()}, s);
  int64_t id = 0;
  for (int ix = 0; ix < 4; ++ix)
    for (int iy = 0; iy < 4; ++iy, ++id)
      sim.add_particle({id, {(ix + 0.5) * 2 * mm, (iy + 0.5) * 2 * mm, (1 + 0.25 * static_cast<double>(id)) * mm},
                        {0, 0, 0}, {0, 0, 0}, 0.4 * mm});
  Wall piston = Wall::plane({0, 0, 7.5 * mm}, {0, 0, -1});
  piston.velocity = {0, 0, -1.0};
  piston.translates = true;
  sim.add_wall(piston);
  sim.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));
  std::set<int64_t> pushed;
  for (int step = 0; step < 5000; ++step) {  // the piston comes down 5 mm, to 2.5 mm
    sim.run(1);
    const auto reported = touching_reported(sim);
    ASSERT_EQ(reported, touching_brute_force(sim)) << "step " << step;
    for (const auto& [particle, wall] : reported)
      if (wall == 0) pushed.insert(particle);
  }
  // The piston reaches every particle whose top stands above 2.5 mm (ids 5 to 15).
  EXPECT_GE(pushed.size(), 11u);
}

// Particles spaced far apart in x and y, so that only walls act on them: the
// candidate list is a search structure and must not change a bit of the result,
// whatever the skin (how often and how widely it searches), the reorders and the
// thread count.
std::vector<double> wall_only_run(double skin, int reorder_every, int threads) {
  dilatant::Domain d = box();
  dilatant::SimulationSettings s = settings(skin, threads);
  s.reorder_every = reorder_every;
  Simulation sim(d, {dtest::table1()}, s);
  int64_t id = 0;
  for (int ix = 0; ix < 4; ++ix)
    for (int iy = 0; iy < 4; ++iy, ++id) {
      const auto k = static_cast<uint64_t>(id);
      const double r = dtest::uniform(11, k, 0, 0.3 * mm, 0.45 * mm);
      sim.add_particle({id, {(ix + 0.5) * 2 * mm, (iy + 0.5) * 2 * mm, dtest::uniform(11, k, 1, 1 * mm, 7 * mm)},
                        {0, 0, dtest::uniform(11, k, 2, -2, 2)}, {dtest::uniform(11, k, 3, -500, 500), 0, 0}, r});
    }
  Wall floor = Wall::plane({0, 0, 0}, {0, 0, 1});
  floor.velocity = {0.05, 0, 0};  // sliding: friction acts
  sim.add_wall(floor);
  Wall ceiling = Wall::plane({0, 0, 8 * mm}, {0, 0, -1});
  ceiling.velocity = {0, 0, -0.5};
  ceiling.translates = true;
  sim.add_wall(ceiling);
  sim.run(6000);
  std::vector<double> out;
  const auto& p = sim.particles();
  for (int64_t q = 0; q < id; ++q) {
    const std::size_t n = sim.index_of(q);
    for (const auto* f : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}) out.push_back((*f)[n]);
  }
  EXPECT_FALSE(sim.wall_contact_records().empty() && sim.step() == 0);
  return out;
}

TEST(WallList, TheListDoesNotChangeTheBytes) {
  const std::vector<double> reference = wall_only_run(1e-4, 10, 1);
  for (const auto& [skin, reorder, threads] :
       {std::tuple{2e-6, 1, 1}, std::tuple{5e-4, 0, 2}, std::tuple{1e-4, 1, 2}, std::tuple{1e-3, 3, 1}}) {
    SCOPED_TRACE("skin " + std::to_string(skin) + " reorder_every " + std::to_string(reorder) + " threads " +
                 std::to_string(threads));
    const std::vector<double> other = wall_only_run(skin, reorder, threads);
    ASSERT_EQ(other.size(), reference.size());
    EXPECT_EQ(std::memcmp(other.data(), reference.data(), other.size() * sizeof(double)), 0);
  }
}

}  // namespace
