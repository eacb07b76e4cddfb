// A plane that translates (Wall::translates) moves its geometry, not only the
// velocity its contacts see: it must strike a resting sphere and send it off at
// (1 + e) times its own speed, as a wall of infinite mass does.
#include <cstdint>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

TEST(MovingWall, TranslatingPlaneHitsRestingSphereAtOnePlusE) {
  const double r = 0.4e-3, v = 0.1, dt = 1e-8;  // dt small: restitution within 1 % (test_head_on)
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.01, 0.01, 0.01};
  dilatant::Simulation sim(d, {dtest::table1()}, dtest::table1_settings(dt));
  const double z0 = 0.002;
  sim.add_particle({0, {0.005, 0.005, z0 + r + 1e-7}, {0, 0, 0}, {0, 0, 0}, r});
  dilatant::Wall floor = dilatant::Wall::plane({0, 0, z0}, {0, 0, 1});
  floor.velocity = {0, 0, v};
  floor.translates = true;
  sim.add_wall(floor);

  bool touched = false;
  int64_t steps = 0;
  for (; steps < 20000; ++steps) {
    sim.run(1);
    const bool touching = !sim.wall_contact_records().empty();
    touched |= touching;
    if (touched && !touching) break;
  }
  ASSERT_TRUE(touched) << "the plane never reached the sphere: its geometry did not move";
  ASSERT_LT(steps, 20000) << "the sphere never left the plane";
  // The plane moved by v dt per step (round-off of the sum only).
  EXPECT_NEAR(sim.walls()[0].origin.z, z0 + static_cast<double>(steps + 1) * dt * v, 1e-15);
  // Head-on against an infinitely heavy wall: the sphere leaves at (1 + e) v; 1 % as
  // for the restitution of test_head_on at this timestep.
  EXPECT_NEAR(sim.particles().vz[0], (1 + 0.1) * v, 0.01 * 0.1 * v);
  EXPECT_GT(sim.particles().z[0] - r, sim.walls()[0].origin.z);
}

}  // namespace
