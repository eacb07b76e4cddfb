// Head-on collisions with the study's material (docs/physics.md section 7): stiffness and
// damping constants, contact duration and restitution, for particle pairs, a
// particle against a planar wall and against a frozen wall particle, and hertz
// against its analytic (e = 1) and numerically integrated (e = 0.1) durations.
//
// About the timestep. With e = 0.1 the damping is strong (zeta = 0.59, gamma_n dt/m*
// = 0.29 at dt = 1 us), and the damping force jumps from 0 to gamma_n*V the moment
// the spheres touch. Velocity Verlet (fix nve/sphere, damping from the half-step
// velocity) therefore does not return e to 1 % at dt = 1 us: the rebound comes out
// 0.057-0.080 depending on where in a step the contact begins, an O(dt) error of
// the integrator (LIGGGHTS has it too), not of the contact law. So each contact is
// checked twice:
//   - at the study's dt = 1 us: the contact lasts t_c within one step, and the
//     rebound equals an independent replay of the same discrete velocity-Verlet
//     recurrence in one dimension (this pins the step order of docs/physics.md section 5);
//   - at dt = 10 ns (t_c/dt > 1000), where the integrator error is below 0.3 %
//     (measured convergence: 0.0797 at 1 us, 0.0969 at 100 ns, 0.0996 at 20 ns,
//     0.0999 at 10 ns), the rebound is e within 1 % and the duration t_c within a step.
#include <array>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/kernels/hooke.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::ContactModel;
using dilatant::Group;
using dilatant::Simulation;
using dilatant::Vec3d;

enum class Partner { free_particle, frozen_particle, plane_wall };

struct HeadOn {
  double r1 = 4e-4, r2 = 4e-4;  // m (r2 unused for the wall)
  Partner partner = Partner::free_particle;
  double speed = 1.0;            // approach speed (m/s)
  double dt = 1e-6;
  ContactModel model = ContactModel::hooke;
  double restitution = 0.1;
};

struct Outcome {
  double restitution;    // separation speed / approach speed
  int touching_steps;    // steps whose force evaluation found the contact
  double meff, reff;     // m*, R* of the contact (docs/physics.md section 1)
  double x1_start, x2_start;  // x of the moving particle and of the partner (or wall)
};

dilatant::Material material_for(const HeadOn& h) {
  dilatant::Material m = dtest::table1();
  m.restitution = h.restitution;
  return m;
}

// Particle 1 moves along +x towards its partner; they start 2.5 steps' travel apart
// (just apart) so the contact begins in the middle of a step.
Outcome run_head_on(const HeadOn& h) {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.01, 0.01, 0.01};
  dilatant::SimulationSettings s = dtest::table1_settings(h.dt);
  s.model = h.model;
  Simulation sim(d, {material_for(h)}, s);
  const double c = 0.005, gap = 2.5 * h.speed * h.dt;
  const double m1 = dtest::sphere_mass(h.r1), m2 = dtest::sphere_mass(h.r2);
  Outcome out{};
  switch (h.partner) {
    case Partner::free_particle:
      out.x1_start = c - h.r1 - 0.5 * gap;
      out.x2_start = c + h.r2 + 0.5 * gap;
      sim.add_particle({1, {out.x1_start, c, c}, {0.5 * h.speed, 0, 0}, {0, 0, 0}, h.r1});
      sim.add_particle({2, {out.x2_start, c, c}, {-0.5 * h.speed, 0, 0}, {0, 0, 0}, h.r2});
      out.meff = m1 * m2 / (m1 + m2);
      out.reff = h.r1 * h.r2 / (h.r1 + h.r2);
      break;
    case Partner::frozen_particle:
      out.x1_start = c - h.r1 - gap;
      out.x2_start = c + h.r2;
      sim.add_particle({1, {out.x1_start, c, c}, {h.speed, 0, 0}, {0, 0, 0}, h.r1});
      sim.add_particle({2, {out.x2_start, c, c}, {0, 0, 0}, {0, 0, 0}, h.r2, 0, Group::kinematic});
      out.meff = m1;  // the frozen particle is infinitely heavy
      out.reff = h.r1 * h.r2 / (h.r1 + h.r2);
      break;
    case Partner::plane_wall:
      out.x1_start = c - h.r1 - gap;
      out.x2_start = c;
      sim.add_particle({1, {out.x1_start, c, c}, {h.speed, 0, 0}, {0, 0, 0}, h.r1});
      sim.add_wall(dilatant::Wall::plane({c, c, c}, {-1, 0, 0}));
      out.meff = m1;
      out.reff = h.r1;
      break;
  }
  sim.setup();
  if (h.partner != Partner::plane_wall) {
    EXPECT_EQ(sim.pair_contacts().size(), 1u);
  }
  auto touching = [&] {
    if (h.partner == Partner::plane_wall) return !sim.wall_contact_records().empty();
    return !sim.pair_contact_records().empty();
  };
  // Generous bound: 100 us of contact at most for these materials.
  const int64_t max_steps = static_cast<int64_t>(1e-4 / h.dt);
  bool seen = false;
  for (int64_t n = 0; n < max_steps; ++n) {
    sim.run(1);
    const bool t = touching();
    if (t) ++out.touching_steps, seen = true;
    if (seen && !t) break;
  }
  EXPECT_TRUE(seen);
  const auto& p = sim.particles();
  const double v1 = p.vx[sim.index_of(1)];
  const double v2 = h.partner == Partner::free_particle ? p.vx[sim.index_of(2)] : 0.0;
  out.restitution = (v2 - v1) / h.speed;
  return out;
}

// The same collision replayed as a one-dimensional velocity-Verlet recurrence with
// the engine's step order: half kick, drift, force from the overlap and the
// half-step velocity, half kick. Hooke only.
double replay_hooke(const HeadOn& h, const Outcome& o, double kn, double gamma_n, int* steps) {
  const double dt = h.dt, dtf = 0.5 * dt;
  const double m1 = dtest::sphere_mass(h.r1), m2 = dtest::sphere_mass(h.r2);
  const bool partner_moves = h.partner == Partner::free_particle;
  const double rsum = h.r1 + (h.partner == Partner::plane_wall ? 0.0 : h.r2);
  double x1 = o.x1_start, x2 = o.x2_start;
  double v1 = partner_moves ? 0.5 * h.speed : h.speed, v2 = partner_moves ? -0.5 * h.speed : 0.0;
  double f1 = 0;
  *steps = 0;
  bool seen = false;
  for (int n = 0; n < 100000; ++n) {
    v1 += dtf / m1 * f1;
    v2 -= partner_moves ? dtf / m2 * f1 : 0.0;
    x1 += dt * v1;
    x2 += dt * v2;
    const double dx = x1 - x2, r = std::fabs(dx), deltan = rsum - r;
    f1 = 0;
    if (deltan > 0) {
      const double en = dx / r, vn = (v1 - v2) * en;
      f1 = (kn * deltan - gamma_n * vn) * en;
      ++*steps, seen = true;
    } else if (seen) {
      break;
    }
    v1 += dtf / m1 * f1;
    v2 -= partner_moves ? dtf / m2 * f1 : 0.0;
  }
  return (v2 - v1) / h.speed;
}

struct TableRow {
  const char* name;
  HeadOn setup;
  double kn, gamma_n, tc;  // docs/physics.md section 7, as printed
};

std::vector<TableRow> table_rows() {
  TableRow pair08{"0.8/0.8 mm pair", {}, 2.0277e4, 9.746e-2, 15.83e-6};
  TableRow pair064{"0.64/0.64 mm pair", {}, 1.6221e4, 6.237e-2, 12.67e-6};
  pair064.setup.r1 = pair064.setup.r2 = 3.2e-4;
  TableRow pair096{"0.96/0.96 mm pair", {}, 2.4332e4, 1.403e-1, 19.00e-6};
  pair096.setup.r1 = pair096.setup.r2 = 4.8e-4;
  TableRow wall{"0.8 mm vs wall", {}, 3.0734e4, 1.697e-1, 18.19e-6};
  wall.setup.partner = Partner::plane_wall;
  TableRow frozen{"0.8 mm vs frozen particle", {}, 2.3292e4, 1.477e-1, 20.89e-6};
  frozen.setup.partner = Partner::frozen_particle;
  return {pair08, pair064, pair096, wall, frozen};
}

// kn and gamma_n from Hooke::pair_constants match the table to its printed digits;
// so does t_c from the formula. (That the engine uses these constants, with the m*
// rule for frozen particles and walls, shows in the durations checked below: m*
// off by a factor 2 would change t_c by 30 %.)
TEST(HeadOn, HookeConstantsMatchTable) {
  const dilatant::MaterialPair mp = dilatant::combine(dtest::table1(), dtest::table1());
  EXPECT_TRUE(dtest::matches_printed(mp.effective_youngs, 6.6667e8, 5)) << mp.effective_youngs;
  for (const TableRow& row : table_rows()) {
    SCOPED_TRACE(row.name);
    HeadOn h = row.setup;
    const Outcome o = run_head_on(h);
    const auto k = dilatant::Hooke::pair_constants(dtest::table1_settings().contact, mp, o.reff, o.meff);
    EXPECT_TRUE(dtest::matches_printed(k[0], row.kn, 5)) << k[0];
    EXPECT_TRUE(dtest::matches_printed(k[1], row.gamma_n, 4)) << k[1];
    const double tc = dtest::hooke_contact_time(k[0], k[1], o.meff);
    EXPECT_TRUE(dtest::matches_printed(tc, row.tc, 4)) << tc;
    const double zeta = k[1] / (2 * std::sqrt(o.meff * k[0]));
    EXPECT_TRUE(dtest::matches_printed(zeta, 0.59116, 5)) << zeta;
  }
}

TEST(HeadOn, HookeAtStudyTimestep) {
  const dilatant::MaterialPair mp = dilatant::combine(dtest::table1(), dtest::table1());
  for (const TableRow& row : table_rows()) {
    for (double speed : {0.1, 1.0}) {
      SCOPED_TRACE(std::string(row.name) + ", v = " + std::to_string(speed));
      HeadOn h = row.setup;
      h.speed = speed;
      h.dt = 1e-6;
      const Outcome o = run_head_on(h);
      const auto k = dilatant::Hooke::pair_constants(dtest::table1_settings().contact, mp, o.reff, o.meff);
      const double tc = dtest::hooke_contact_time(k[0], k[1], o.meff);
      // Duration: the contact is seen at every step end inside the discrete contact,
      // so the count is its duration rounded either way. At this dt the discrete
      // contact itself is up to ~5 % shorter than t_c (the same O(dt) integrator
      // effect as the rebound; the 1-d replay below reproduces the count exactly),
      // so: one step plus 6 % of t_c here, one step at dt = 10 ns below. The
      // observed counts: 15/16 (0.8 pair, t_c 15.83), 12 (0.64), 18 (0.96, t_c
      // 19.00), 17/18 (wall, 18.19), 20 (frozen, 20.89).
      EXPECT_LE(std::fabs(o.touching_steps * h.dt - tc), h.dt + 0.06 * tc) << o.touching_steps;
      EXPECT_LE(std::fabs(o.touching_steps * h.dt - row.tc), h.dt + 0.06 * tc + 0.005e-6) << o.touching_steps;
      // Rebound: the engine's 3-d arithmetic and the 1-d replay differ only in
      // round-off (en = d/|d| is 1 to within an ulp), far below 1e-10.
      int replay_steps = 0;
      const double e_replay = replay_hooke(h, o, k[0], k[1], &replay_steps);
      EXPECT_EQ(o.touching_steps, replay_steps);
      EXPECT_NEAR(o.restitution, e_replay, 1e-10 * e_replay);
      // And the integrator error stays what it is known to be at this dt (see top).
      EXPECT_GT(o.restitution, 0.05);
      EXPECT_LT(o.restitution, 0.1);
    }
  }
}

TEST(HeadOn, HookeConvergedTimestep) {
  const dilatant::MaterialPair mp = dilatant::combine(dtest::table1(), dtest::table1());
  for (const TableRow& row : table_rows()) {
    SCOPED_TRACE(row.name);
    HeadOn h = row.setup;
    h.speed = 0.5;
    h.dt = 1e-8;
    const Outcome o = run_head_on(h);
    const auto k = dilatant::Hooke::pair_constants(dtest::table1_settings().contact, mp, o.reff, o.meff);
    const double tc = dtest::hooke_contact_time(k[0], k[1], o.meff);
    // Restitution e = 0.1 within 1 % (integrator error at this dt is <= 0.3 %).
    EXPECT_NEAR(o.restitution, 0.1, 0.001);
    EXPECT_LE(std::fabs(o.touching_steps * h.dt - tc), h.dt) << o.touching_steps;
    EXPECT_LE(std::fabs(o.touching_steps * h.dt - row.tc), h.dt + 0.005e-6) << o.touching_steps;
  }
}

// Hertz, e = 1 (beta = 0, no damping; also checks that ln(1) = 0 gives finite
// constants): the analytic duration of an elastic Hertz impact,
// t_c = 2 (2/5) B(2/5, 1/2) (15/16)^(2/5) (m*^2 / (R* Y*^2 v))^(1/5)  (= 2.868...),
// and an elastic rebound. At dt = 0.1 us there are ~100 steps per contact and the
// force rises from zero, so Verlet's energy error is O((omega dt)^2) ~ 1e-4; the
// rebound is required to be 1 within 1e-3.
TEST(HeadOn, HertzElasticMatchesAnalyticDuration) {
  const double prefactor = 2.0 * 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9) * std::pow(15.0 / 16.0, 0.4);
  EXPECT_NEAR(prefactor, 2.87, 0.005);
  const double ystar = dilatant::combine(dtest::table1(), dtest::table1()).effective_youngs;
  for (Partner partner : {Partner::free_particle, Partner::frozen_particle, Partner::plane_wall}) {
    for (double speed : {0.1, 1.0}) {
      HeadOn h;
      h.partner = partner;
      h.model = ContactModel::hertz;
      h.restitution = 1.0;
      h.speed = speed;
      h.dt = 1e-7;
      SCOPED_TRACE("partner " + std::to_string(static_cast<int>(partner)) + ", v = " + std::to_string(speed));
      const Outcome o = run_head_on(h);
      const double tc = prefactor * std::pow(o.meff * o.meff / (o.reff * ystar * ystar * speed), 0.2);
      EXPECT_LE(std::fabs(o.touching_steps * h.dt - tc), h.dt) << o.touching_steps << " steps, t_c " << tc;
      EXPECT_NEAR(o.restitution, 1.0, 1e-3);
    }
  }
}

// Hertz with e = 0.1 against an RK4 integration of
//   m* x'' = -(4/3 Y* sqrt(R* x) x) - gamma_n(x) x',  gamma_n = -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R* x) m*)
// with a step of t_c/2e5 (converged far below the tolerances). The damping force
// grows from zero with x^(1/4), so Verlet at dt = 10 ns is within 1 % of the ODE.
struct OdeResult {
  double duration, restitution;
};
OdeResult integrate_hertz(double meff, double reff, double ystar, double e, double v) {
  const double loge = std::log(e);
  const double beta = loge / std::sqrt(loge * loge + dtest::pi * dtest::pi);
  auto accel = [&](double x, double u) {
    const double xp = x > 0 ? x : 0.0;
    const double a = std::sqrt(reff * xp);
    const double fn = 4.0 / 3.0 * ystar * a * xp - 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2 * ystar * a * meff) * u;
    return -fn / meff;
  };
  const double h = 5e-11;  // s: t_c ~ 10 us
  double x = 0, u = v, t = 0;
  for (;;) {
    const double k1x = u, k1u = accel(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = accel(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = accel(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = accel(x + h * k3x, u + h * k3u);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double un = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (t > 0 && xn <= 0) {
      const double f = x / (x - xn);  // linear interpolation of the exit
      return {t + f * h, -(u + f * (un - u)) / v};
    }
    x = xn, u = un, t += h;
  }
}

TEST(HeadOn, HertzDampedMatchesOde) {
  const double ystar = dilatant::combine(dtest::table1(), dtest::table1()).effective_youngs;
  for (Partner partner : {Partner::free_particle, Partner::frozen_particle, Partner::plane_wall}) {
    HeadOn h;
    h.partner = partner;
    h.model = ContactModel::hertz;
    h.speed = 0.5;
    h.dt = 1e-8;
    SCOPED_TRACE("partner " + std::to_string(static_cast<int>(partner)));
    const Outcome o = run_head_on(h);
    const OdeResult ode = integrate_hertz(o.meff, o.reff, ystar, 0.1, h.speed);
    EXPECT_LE(std::fabs(o.touching_steps * h.dt - ode.duration), h.dt) << o.touching_steps << " " << ode.duration;
    EXPECT_NEAR(o.restitution, ode.restitution, 0.01 * ode.restitution);
    // LIGGGHTS's hertz damping is built to give e; the ODE confirms it does
    // (0.100000 to the 6 digits seen; 1e-4 allows for the interpolated exit).
    EXPECT_NEAR(ode.restitution, 0.1, 1e-4);
  }
}

}  // namespace
