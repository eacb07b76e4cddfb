// A wall floating under a set pressure (a KinematicControl): run(n, control) keeps
// one pass over the particles per step, the kinematic particles drifting after the
// control; it must give the bytes of n calls of run(1), each followed by the
// control, whatever the threads and however the steps are split into calls.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/kinematic_control.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::Simulation;
using dilatant::Vec3d;

constexpr double mm = 1e-3;

// The top layer's z velocity follows the net force on it against a set pressure,
// damped (the shear cells' control law): v += dt ((F - P A) / M - v / tau).
struct FloatingWall final : dilatant::KinematicControl {
  std::vector<int64_t> ids;
  double area = 0, pressure = 0, mass = 0, tau = 1e-3, vz = 0, shear_velocity = 0.5;
  void after_forces(Simulation& sim) override {
    auto& p = sim.particles();
    double fz = 0;
    for (int64_t id : ids) fz += p.fz[sim.index_of(id)];
    vz += sim.settings().timestep * ((fz - pressure * area) / mass - vz / tau);
    for (int64_t id : ids) {
      const std::size_t n = sim.index_of(id);
      p.vx[n] = shear_velocity, p.vz[n] = vz;
    }
  }
};

struct Result {
  std::vector<double> bytes;
  double top_vz;
};

// 8 x 8 x 8 jittered sites 0.9 mm apart, radii 0.35-0.44 mm, periodic in x and y,
// under gravity: the bottom layer frozen, the top layer the floating wall pressed
// down at 2 kPa (it moves down onto the bed and shears it).
Result run(int threads, int64_t steps, int64_t per_call) {
  dilatant::Domain d;
  d.lo = {0, 0, -1 * mm};
  d.hi = {7.2 * mm, 7.2 * mm, 9 * mm};
  d.periodic = {true, true, false};
  dilatant::SimulationSettings s = dtest::table1_settings(1e-6);
  s.threads = threads;
  s.gravity = {0, 0, -9.81};
  Simulation sim(d, {dtest::table1()}, s);
  FloatingWall wall;
  int64_t id = 0;
  for (int iz = 0; iz < 8; ++iz)
    for (int iy = 0; iy < 8; ++iy)
      for (int ix = 0; ix < 8; ++ix, ++id) {
        const auto k = static_cast<uint64_t>(id);
        const double r = dtest::uniform(3, k, 0, 0.35 * mm, 0.44 * mm);
        const Vec3d x{(ix + 0.5) * 0.9 * mm + dtest::uniform(3, k, 1, -0.02, 0.02) * mm,
                      (iy + 0.5) * 0.9 * mm + dtest::uniform(3, k, 2, -0.02, 0.02) * mm, iz * 0.9 * mm};
        dilatant::ParticleInit p{id, x, {dtest::uniform(3, k, 3, -0.2, 0.2), 0, dtest::uniform(3, k, 4, -0.2, 0.2)},
                                 {0, 0, 0}, r};
        if (iz == 0 || iz == 7) p.group = dilatant::Group::kinematic, p.velocity = {0, 0, 0};
        if (iz == 7) wall.ids.push_back(id), wall.mass += dtest::sphere_mass(r);
        sim.add_particle(p);
      }
  wall.area = d.length(0) * d.length(1);
  wall.pressure = 2000;
  for (int64_t done = 0; done < steps; done += per_call) {
    if (per_call == 1) {
      sim.run(1);
      wall.after_forces(sim);  // the control as a caller would apply it between calls
    } else {
      sim.run(std::min(per_call, steps - done), &wall);
    }
  }
  Result r{{}, wall.vz};
  const auto& p = sim.particles();
  for (int64_t q = 0; q < id; ++q) {
    const std::size_t n = sim.index_of(q);
    for (const auto* f : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}) r.bytes.push_back((*f)[n]);
  }
  return r;
}

TEST(KinematicControl, OneRunMatchesStepByStepControl) {
  const int64_t steps = 3000;
  const Result reference = run(1, steps, 1);
  // The wall must have moved for the test to mean anything: 2 kPa against its weight
  // of ~60 Pa drives it down at up to ~1 m/s within the 1 ms damping time.
  EXPECT_LT(reference.top_vz, -0.01);
  for (const auto& [threads, per_call] : {std::pair{1, steps}, std::pair{2, steps}, std::pair{1, int64_t{7}}, std::pair{2, int64_t{7}}, std::pair{1, int64_t{2}}}) {
    SCOPED_TRACE("threads " + std::to_string(threads) + ", steps per call " + std::to_string(per_call));
    const Result other = run(threads, steps, per_call);
    ASSERT_EQ(other.bytes.size(), reference.bytes.size());
    EXPECT_EQ(0, std::memcmp(other.bytes.data(), reference.bytes.data(), other.bytes.size() * sizeof(double)));
    EXPECT_EQ(other.top_vz, reference.top_vz);
  }
}

}  // namespace
