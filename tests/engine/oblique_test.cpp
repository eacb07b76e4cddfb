// Oblique impacts (docs/physics.md section 4): the tangential history model with its
// Coulomb limit, against a plane wall and between two particles, in the sticking
// and the sliding regime; and the tangential history carried bit for bit across a
// forced neighbour rebuild and a reorder.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/wall.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::Simulation;
using dilatant::Vec3d;

constexpr double radius = 4e-4;  // 0.8 mm particles
constexpr double mu = 0.4;

struct StepRecord {
  double fn;       // normal force (N), positive = repulsive
  double ft;       // |tangential force| (N)
  Vec3d force;     // total contact force on particle 1 (N)
};

struct Impact {
  std::vector<StepRecord> steps;  // one per step in contact
  Vec3d v_before, v_after;        // of particle 1 (for the pair: relative velocity 1 - 2)
  Vec3d slip_first, slip_last;    // contact-point tangential velocity at the first/last contact step
  std::vector<Vec3d> slips;
  double mass;                    // of particle 1
};

// Tangential velocity of the contact point of i relative to j (or the wall):
// vt + en x (cri w_i + crj w_j), with the kinematics of docs/physics.md section 4.
Vec3d slip(const Vec3d& en, double deltan, const Vec3d& vr, const Vec3d& wi, double ri, const Vec3d& wj, double rj) {
  const double vn = dot(vr, en);
  const Vec3d vt = vr - vn * en;
  const double cri = ri - 0.5 * deltan, crj = rj > 0 ? rj - 0.5 * deltan : 0.0;
  return vt + cross(en, cri * wi + crj * wj);
}

dilatant::SimulationSettings settings(bool limit_force) {
  dilatant::SimulationSettings s = dtest::table1_settings(1e-6);
  s.contact.limit_force = limit_force;
  return s;
}

dilatant::Domain box() {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.01, 0.01, 0.01};
  return d;
}

// A 0.8 mm sphere hits the plane z = 5 mm with normal speed vn and tangential
// speed vt (along x), starting 2.5 steps away.
Impact wall_impact(double vn, double vt, bool limit_force) {
  Simulation sim(box(), {dtest::table1()}, settings(limit_force));
  const double c = 0.005, dt = sim.settings().timestep;
  sim.add_particle({1, {c, c, c + radius + 2.5 * vn * dt}, {vt, 0, -vn}, {0, 0, 0}, radius});
  sim.add_wall(dilatant::Wall::plane({c, c, c}, {0, 0, 1}));
  Impact out{};
  out.mass = dtest::sphere_mass(radius);
  out.v_before = {vt, 0, -vn};
  bool seen = false;
  for (int n = 0; n < 200; ++n) {
    sim.run(1);
    const auto rec = sim.wall_contact_records();
    if (rec.empty()) {
      if (seen) break;
      continue;
    }
    seen = true;
    const auto& p = sim.particles();
    const Vec3d x = p.position(0);
    const Vec3d branch = x - rec[0].point;
    const dtest::ForceSplit f = dtest::split(rec[0].force, branch);
    out.steps.push_back({f.fn, f.ft_norm, rec[0].force});
    const double dist = std::sqrt(dot(branch, branch));
    const Vec3d s = slip((1.0 / dist) * branch, radius - dist, p.velocity(0), p.angular_velocity(0), radius, {0, 0, 0}, 0);
    if (out.steps.size() == 1) out.slip_first = s;
    out.slip_last = s;
    out.slips.push_back(s);
  }
  out.v_after = sim.particles().velocity(0);
  return out;
}

// Two free 0.8 mm spheres, normal along x, relative normal speed vn and relative
// tangential speed vt (along y). With `unlike`, the second is of a second material
// whose friction differs (0.2 and 0.6: the pair's mean is still mu), which takes the
// pair loop's per-slot friction rather than its one-material shortcut.
Impact pair_impact(double vn, double vt, bool limit_force, bool unlike = false) {
  dilatant::Material low = dtest::table1(), high = dtest::table1();
  low.friction = mu - 0.2, high.friction = mu + 0.2;
  const std::vector<dilatant::Material> materials =
      unlike ? std::vector<dilatant::Material>{low, high} : std::vector<dilatant::Material>{dtest::table1()};
  Simulation sim(box(), materials, settings(limit_force));
  const double c = 0.005, dt = sim.settings().timestep, gap = 2.5 * vn * dt;
  const int second = unlike ? 1 : 0;
  sim.add_particle({1, {c - radius - 0.5 * gap, c, c}, {0.5 * vn, 0.5 * vt, 0}, {0, 0, 0}, radius, 0});
  sim.add_particle({2, {c + radius + 0.5 * gap, c, c}, {-0.5 * vn, -0.5 * vt, 0}, {0, 0, 0}, radius, second});
  Impact out{};
  out.mass = dtest::sphere_mass(radius);
  out.v_before = {vn, vt, 0};
  bool seen = false;
  for (int n = 0; n < 200; ++n) {
    sim.run(1);
    const auto rec = sim.pair_contact_records();
    if (rec.empty()) {
      if (seen) break;
      continue;
    }
    seen = true;
    // Orient everything as "particle 1 relative to particle 2".
    const double sign = rec[0].id_i == 1 ? 1.0 : -1.0;
    const Vec3d branch = sign * rec[0].branch;
    const dtest::ForceSplit f = dtest::split(sign * rec[0].force_on_i, branch);
    out.steps.push_back({f.fn, f.ft_norm, sign * rec[0].force_on_i});
    const auto& p = sim.particles();
    const std::size_t a = sim.index_of(1), b = sim.index_of(2);
    const double dist = std::sqrt(dot(branch, branch));
    const Vec3d s = slip((1.0 / dist) * branch, 2 * radius - dist, p.velocity(a) - p.velocity(b),
                         p.angular_velocity(a), radius, p.angular_velocity(b), radius);
    if (out.steps.size() == 1) out.slip_first = s;
    out.slip_last = s;
    out.slips.push_back(s);
  }
  const auto& p = sim.particles();
  out.v_after = p.velocity(sim.index_of(1)) - p.velocity(sim.index_of(2));
  return out;
}

// Coulomb: |Ft| <= mu |Fn| at every step. The kernel scales Ft to exactly mu|Fn|
// when sliding; splitting the recorded total force along the branch vector adds
// round-off of order 1e-16 |F|, so 1e-12 relative slack is ample.
void expect_coulomb_every_step(const Impact& im) {
  ASSERT_FALSE(im.steps.empty());
  for (std::size_t n = 0; n < im.steps.size(); ++n) {
    const StepRecord& s = im.steps[n];
    EXPECT_LE(s.ft, mu * std::fabs(s.fn) + 1e-12 * (std::fabs(s.fn) + s.ft)) << "contact step " << n;
  }
}

bool is_sliding(const StepRecord& s) { return std::fabs(s.ft - mu * std::fabs(s.fn)) <= 1e-12 * (std::fabs(s.fn) + s.ft); }

// Sticking regime (vt/vn = 0.1): the tangential spring holds the contact point; its
// elastic recoil reverses the contact point's tangential velocity (impossible for a
// contact that slides throughout, where friction only slows the slip). The contact
// only slides where |Fn| is small, at its very beginning and end.
void expect_sticking(const Impact& im, const Vec3d& tangent) {
  expect_coulomb_every_step(im);
  const double first = dot(im.slip_first, tangent);
  double lowest = first;
  for (const Vec3d& s : im.slips) {
    lowest = std::min(lowest, dot(s, tangent));
  }
  EXPECT_GT(first, 0);
  EXPECT_LT(lowest, -0.1 * first) << "the contact point's tangential velocity did not reverse";
  std::size_t sticking = 0;
  for (const StepRecord& s : im.steps) sticking += is_sliding(s) ? 0 : 1;
  EXPECT_GE(2 * sticking, im.steps.size()) << sticking << " of " << im.steps.size() << " steps stick";
}

// Sliding regime (vt/vn = 3): friction mu(1+e) m vn changes the contact-point
// velocity by 3.5x that over m (solid sphere), 1.5 vn < 3 vn, so it slides
// throughout: |Ft| == mu |Fn| at every step (1e-12, as above) and the slip keeps
// its direction. Velocity Verlet applies each force sample for exactly dt, so the
// momentum change equals sum F dt to round-off (1e-9 relative); `mass` is the
// particle's mass (wall) or the reduced mass m/2 (equal pair, relative velocity).
// Tangential impulse: J_t = sum |Ft| dt = mu sum |Fn| dt along the path.
// Against the wall the normal is fixed, so J_t and J_n are also the momentum
// changes along x and z: there J_t = mu J_n exactly with limitForce (Fn never
// pulls); without it the last steps pull (Fn < 0) while friction still acts with
// mu |Fn|, so J_t = mu (J_n + 2 * attraction), checked to round-off too.
void expect_sliding(const Impact& im, double mass, bool limit_force, const Vec3d* fixed_tangent,
                    const Vec3d* fixed_normal) {
  expect_coulomb_every_step(im);
  const double dt = 1e-6;
  double abs_fn = 0, fn = 0, ft = 0;
  Vec3d impulse{0, 0, 0};
  for (std::size_t n = 0; n < im.steps.size(); ++n) {
    EXPECT_TRUE(is_sliding(im.steps[n])) << "step " << n << " sticks: Ft " << im.steps[n].ft << " Fn " << im.steps[n].fn;
    abs_fn += std::fabs(im.steps[n].fn) * dt;
    fn += im.steps[n].fn * dt;
    ft += im.steps[n].ft * dt;
    impulse = impulse + dt * im.steps[n].force;
  }
  const Vec3d dp = mass * (im.v_after - im.v_before);
  for (double (*c)(const Vec3d&) : {+[](const Vec3d& v) { return v.x; }, +[](const Vec3d& v) { return v.y; },
                                     +[](const Vec3d& v) { return v.z; }})
    EXPECT_NEAR(c(dp), c(impulse), 1e-9 * std::sqrt(dot(dp, dp)));
  EXPECT_NEAR(ft, mu * abs_fn, 1e-12 * ft);
  EXPECT_GT(dot(im.slip_last, im.slip_first), 0) << "slip direction must not change while sliding";
  const double attraction = 0.5 * (abs_fn - fn);
  if (limit_force) EXPECT_EQ(attraction, 0.0);
  else EXPECT_GT(attraction, 0.0);
  if (fixed_tangent) {
    const double jt = std::fabs(dot(dp, *fixed_tangent)), jn = std::fabs(dot(dp, *fixed_normal));
    EXPECT_NEAR(jt, ft, 1e-9 * jt);
    EXPECT_NEAR(jt, mu * (jn + 2 * attraction), 1e-9 * jt);
  }
}

TEST(Oblique, WallSticking) {
  for (double vn : {0.2, 1.0}) {
    SCOPED_TRACE(vn);
    expect_sticking(wall_impact(vn, 0.1 * vn, false), {1, 0, 0});
  }
}

TEST(Oblique, WallSliding) {
  for (bool limit : {false, true}) {
    SCOPED_TRACE(limit);
    const Impact im = wall_impact(1.0, 3.0, limit);
    const Vec3d tangent{1, 0, 0}, normal{0, 0, 1};
    expect_sliding(im, im.mass, limit, &tangent, &normal);
  }
}

TEST(Oblique, PairSticking) {
  for (double vn : {0.2, 1.0}) {
    SCOPED_TRACE(vn);
    expect_sticking(pair_impact(vn, 0.1 * vn, false), {0, 1, 0});
  }
}

TEST(Oblique, PairSliding) {
  for (bool limit : {false, true})
    for (bool unlike : {false, true}) {
      SCOPED_TRACE(std::string("limitForce ") + (limit ? "on" : "off") + (unlike ? ", unlike materials" : ""));
      const Impact im = pair_impact(1.0, 3.0, limit, unlike);
      // The normal turns by ~0.07 rad as the spheres slide past each other, so the
      // impulses are compared along the path, not on fixed axes.
      expect_sliding(im, 0.5 * im.mass, limit, nullptr, nullptr);
    }
}

// ---- history across forced rebuilds -------------------------------------------------

struct Snapshot {
  std::vector<double> data;  // x, v, w of ids 0 and 1, in id order
  bool operator==(const Snapshot& o) const {
    return data.size() == o.data.size() && std::memcmp(data.data(), o.data.data(), data.size() * sizeof(double)) == 0;
  }
};

Snapshot snapshot(const Simulation& sim) {
  Snapshot s;
  const auto& p = sim.particles();
  for (int64_t id = 0; id < 2; ++id) {
    const std::size_t n = sim.index_of(id);
    for (const auto* f : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}) s.data.push_back((*f)[n]);
  }
  return s;
}

enum class Forced { none, rebuild, reorder };

// A sticking oblique contact between two 0.8 mm spheres whose spins make the
// contact point roll without slip, so the centres move 1 m/s apart tangentially
// (along y) while the contact holds. Both start 5 um below a y cell boundary;
// particle 0 moves up into the next cell after ~10 steps, particle 1 moves down, so
// a reorder then puts 1 before 0 and the pair is stored the other way round (its
// shear flips sign).
// Both are in the same x and z cells (cells are 10 mm / 11 = 0.909 mm wide).
std::vector<Snapshot> rolling_contact(Forced forced, int force_at, std::vector<Vec3d>* shear_around = nullptr,
                                      bool* order_flipped = nullptr) {
  dilatant::SimulationSettings s = dtest::table1_settings(1e-6);
  s.reorder_every = 0;  // reorders happen only when forced
  Simulation sim(box(), {dtest::table1()}, s);
  const double cell = 0.01 / 11;
  const double vn = 0.2, vt = 1.0, w = -vt / (2 * radius);
  const double x0 = 5 * cell + 2e-5, y0 = 5 * cell - 5e-6, z0 = 5.5 * cell, gap = 2.5 * vn * 1e-6;
  sim.add_particle({0, {x0, y0, z0}, {0.5 * vn, 0.5 * vt, 0}, {0, 0, w}, radius});
  sim.add_particle({1, {x0 + 2 * radius + gap, y0, z0}, {-0.5 * vn, -0.5 * vt, 0}, {0, 0, w}, radius});
  std::vector<Snapshot> out;
  for (int n = 0; n < 40; ++n) {
    if (n == force_at && forced != Forced::none) {
      const std::size_t before = sim.index_of(0);
      const Vec3d shear_before = sim.pair_contacts().shear(0);
      sim.rebuild(forced == Forced::reorder);
      if (shear_around) *shear_around = {shear_before, sim.pair_contacts().shear(0)};
      if (order_flipped) *order_flipped = sim.index_of(0) != before;
    }
    sim.run(1);
    out.push_back(snapshot(sim));
  }
  return out;
}

TEST(Oblique, HistoryContinuousAcrossRebuildAndReorder) {
  const int at = 14;  // mid-contact (the contact spans steps ~3-19)
  const std::vector<Snapshot> plain = rolling_contact(Forced::none, at);
  std::vector<Vec3d> shear;
  const std::vector<Snapshot> rebuilt = rolling_contact(Forced::rebuild, at, &shear);
  ASSERT_EQ(shear.size(), 2u);
  EXPECT_GT(std::sqrt(dot(shear[0], shear[0])), 0.0) << "the contact must be loaded when the rebuild happens";
  EXPECT_EQ(std::memcmp(&shear[0], &shear[1], sizeof(Vec3d)), 0);
  bool flipped = false;
  const std::vector<Snapshot> reordered = rolling_contact(Forced::reorder, at, &shear, &flipped);
  EXPECT_TRUE(flipped) << "the reorder should have swapped the two particles";
  ASSERT_EQ(shear.size(), 2u);
  EXPECT_EQ(shear[1].x, -shear[0].x);
  EXPECT_EQ(shear[1].y, -shear[0].y);
  EXPECT_EQ(shear[1].z, -shear[0].z);
  for (std::size_t n = 0; n < plain.size(); ++n) {
    EXPECT_TRUE(plain[n] == rebuilt[n]) << "rebuild changed the trajectory at step " << n + 1;
    EXPECT_TRUE(plain[n] == reordered[n]) << "reorder changed the trajectory at step " << n + 1;
  }
}

}  // namespace
