// A sphere resting under gravity (docs/physics.md sections 2, 3, 5, 6): after the
// bounce is damped out, the overlap is the static one, mg/kn for hooke (with the
// wall's or the frozen partner's kn) and (3mg/(4 Y* sqrt(R*)))^(2/3) for hertz.
//
// Tolerance: the decay rate zeta*omega0 is ~1.3e5 /s for the 0.8 mm sphere, so
// 2000 steps (2 ms, ~250 decay times) leave no trace of the initial motion; at
// rest the discrete scheme's fixed point is exactly kn*deltan = mg (damping
// vanishes with v), and the overlap (~2e-10 m) is the difference of two ~5e-3 m
// coordinates, so round-off limits it to ~1e-18/2e-10 ~ 1e-8 relative. 1e-6
// relative is therefore a strict check (the spec asks 1e-3).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dilatant/common/constants.hpp"
#include "dilatant/engine/triangle_mesh.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::Group;
using dilatant::pi;
using dilatant::Simulation;
using dilatant::Vec3d;

constexpr double radius = 4e-4;
constexpr double g = 9.81;
constexpr double c = 0.005;  // the support's top (or the frozen particle's centre) height

dilatant::Domain box() {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.01, 0.01, 0.01};
  return d;
}

enum class Support { plane, rectangle, triangle, frozen_particle, flat_mesh, vertex_fan, ridge };

// A square of two triangles whose diagonal passes 7 nm from the sphere's centre
// line (closer than sqrt(2 r overlap) = 0.4 um: the sphere also overlaps the diagonal
// edge, by nearly as much as the face below it), and a
// fan of six triangles meeting exactly under the sphere; and a roof of four
// triangles (slopes of 27 degrees) whose ridge, along x, is under the sphere: both
// slopes reach the ridge, which is one edge and one contact.
std::vector<dilatant::Wall> mesh_support(Support support) {
  using Tri = std::array<Vec3d, 3>;
  std::vector<Tri> t;
  if (support == Support::flat_mesh) {
    const Vec3d a{c - 2e-3, c - 2e-3 + 1e-8, c}, b{c + 2e-3, c - 2e-3 + 1e-8, c}, d{c - 2e-3, c + 2e-3 + 1e-8, c},
        e{c + 2e-3, c + 2e-3 + 1e-8, c};
    t = {Tri{a, b, e}, Tri{a, e, d}};
  } else if (support == Support::ridge) {
    const Vec3d r0{c - 2e-3, c, c}, r1{c + 2e-3, c, c};
    const Vec3d l0{c - 2e-3, c - 2e-3, c - 1e-3}, l1{c + 2e-3, c - 2e-3, c - 1e-3};
    const Vec3d q0{c - 2e-3, c + 2e-3, c - 1e-3}, q1{c + 2e-3, c + 2e-3, c - 1e-3};
    t = {Tri{r0, l0, l1}, Tri{r0, l1, r1}, Tri{r0, r1, q1}, Tri{r0, q1, q0}};
  } else {
    for (int k = 0; k < 6; ++k) {
      const Vec3d p{c + 2e-3 * std::cos(pi * k / 3), c + 2e-3 * std::sin(pi * k / 3), c};
      const Vec3d q{c + 2e-3 * std::cos(pi * (k + 1) / 3), c + 2e-3 * std::sin(pi * (k + 1) / 3), c};
      t.push_back(Tri{Vec3d{c, c, c}, p, q});
    }
  }
  return dilatant::triangle_mesh(t, 0);
}

// Returns the final overlap with the support.
double settle(Support support, dilatant::ContactModel model, Vec3d* final_velocity) {
  dilatant::SimulationSettings s = dtest::table1_settings(1e-6);
  s.gravity = {0, 0, -g};
  s.model = model;
  Simulation sim(box(), {dtest::table1()}, s);
  // Start just touching, at rest.
  const double z0 = support == Support::frozen_particle ? c + 2 * radius : c + radius;
  sim.add_particle({1, {c, c, z0}, {0, 0, 0}, {0, 0, 0}, radius});
  switch (support) {
    case Support::plane: sim.add_wall(dilatant::Wall::plane({0, 0, c}, {0, 0, 1})); break;
    case Support::rectangle:
      sim.add_wall(dilatant::Wall::rectangle({c - 1e-3, c - 2e-3, c}, {3e-3, 0, 0}, {0, 4e-3, 0}));
      break;
    case Support::triangle:
      sim.add_wall(dilatant::Wall::triangle({c - 2e-3, c - 1e-3, c}, {c + 2e-3, c - 1e-3, c}, {c, c + 2e-3, c}));
      break;
    case Support::frozen_particle:
      sim.add_particle({2, {c, c, c}, {0, 0, 0}, {0, 0, 0}, radius, 0, Group::kinematic});
      break;
    case Support::flat_mesh:
    case Support::vertex_fan:
    case Support::ridge:
      for (const dilatant::Wall& w : mesh_support(support)) sim.add_wall(w);
      break;
  }
  sim.run(2000);
  const std::size_t n = sim.index_of(1);
  *final_velocity = sim.particles().velocity(n);
  const double gap_to = support == Support::frozen_particle ? 2 * radius : radius;
  return gap_to - (sim.particles().z[n] - c);
}

TEST(Resting, HookeOverlapIsWeightOverStiffness) {
  const dilatant::MaterialPair mp = dilatant::combine(dtest::table1(), dtest::table1());
  const double m = dtest::sphere_mass(radius);
  for (Support support : {Support::plane, Support::rectangle, Support::triangle, Support::frozen_particle,
                          Support::flat_mesh, Support::vertex_fan, Support::ridge}) {
    SCOPED_TRACE(static_cast<int>(support));
    // A flat mesh is a plane: counting the diagonal edge or the shared vertex as
    // contacts too would halve the overlap or worse. R* = r against a wall, r/2 against an equal frozen particle; m* = m both times.
    const double reff = support == Support::frozen_particle ? 0.5 * radius : radius;
    const double kn = dilatant::Hooke::pair_constants(dtest::table1_settings().contact, mp, reff, m)[0];
    EXPECT_TRUE(dtest::matches_printed(kn, support == Support::frozen_particle ? 2.3292e4 : 3.0734e4, 5));
    Vec3d v;
    const double overlap = settle(support, dilatant::ContactModel::hooke, &v);
    EXPECT_NEAR(overlap, m * g / kn, 1e-6 * m * g / kn);
    // At rest: the residual velocity is what a 1e-8 relative force imbalance leaves.
    EXPECT_LT(std::sqrt(dot(v, v)), 1e-9);
  }
}

TEST(Resting, HertzOverlap) {
  const double ystar = dilatant::combine(dtest::table1(), dtest::table1()).effective_youngs;
  const double m = dtest::sphere_mass(radius);
  for (Support support : {Support::plane, Support::frozen_particle}) {
    SCOPED_TRACE(static_cast<int>(support));
    const double reff = support == Support::frozen_particle ? 0.5 * radius : radius;
    Vec3d v;
    const double overlap = settle(support, dilatant::ContactModel::hertz, &v);
    // 4/3 Y* sqrt(R* d) d = m g
    const double expected = std::pow(3 * m * g / (4 * ystar * std::sqrt(reff)), 2.0 / 3.0);
    EXPECT_NEAR(overlap, expected, 1e-6 * expected);
    EXPECT_LT(std::sqrt(dot(v, v)), 1e-9);
  }
}

}  // namespace
