// The SIMD kernels against the scalar reference (the T = double
// instantiation is the reference). Both are the same template, built with
// -ffp-contract=off, using only IEEE-exact operations (+ - * / sqrt, abs, select),
// so they must agree bit for bit, not merely to a tolerance:
//   - the contact law (contact_response<Law, T>, shared by the pair loop and the
//     walls) on thousands of random contacts, lane by lane, for hooke and hertz,
//     limitForce and tangential damping on and off, history update on and off,
//     sticking and sliding, touching and (negative overlap) non-touching lanes;
//   - whole runs: a dense periodic box run with use_simd on and off gives the
//     same bytes, for hooke and hertz and both history modes, which covers the
//     pair loop with its SIMD batches and scalar remainders. (The loop is reached
//     through Simulation rather than called directly: its interface is being
//     reworked, the Simulation one is stable.)
// Signed zeros count: memcmp, not ==. This caught xsimd 8.1's AVX-512 unary minus
// (0 - x) differing from the scalar -x on +0.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <vector>
#include <xsimd/xsimd.hpp>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/contact_response.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/hertz.hpp"
#include "dilatant/kernels/hooke.hpp"
#include "dilatant/kernels/law_constants.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/kernels/simd.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::ContactForces;
using dilatant::ContactKinematics;
using dilatant::ContactSettings;
using dilatant::Vec3;
using dilatant::Vec3d;
using Batch = dilatant::simd::Batch;
constexpr std::size_t W = dilatant::simd::width;

// Random contacts stored by field, W lanes per batch.
struct RandomContacts {
  std::size_t n;
  std::vector<double> f[19];  // en(3) deltan vr(3) wi(3) wj(3) cri crj shear(3) mu
  std::vector<double> c[dilatant::max_pair_constants];
};

Vec3d unit_vector(uint64_t seed, uint64_t k) {
  for (uint64_t t = 0;; ++t) {
    const Vec3d v{dtest::uniform(seed, k, 10 + 3 * t, -1, 1), dtest::uniform(seed, k, 11 + 3 * t, -1, 1),
                  dtest::uniform(seed, k, 12 + 3 * t, -1, 1)};
    const double l = std::sqrt(dot(v, v));
    if (l > 0.1 && l <= 1) return (1.0 / l) * v;
  }
}

template <class Law>
RandomContacts make_contacts(std::size_t n, uint64_t seed) {
  RandomContacts rc;
  rc.n = n;
  for (auto& v : rc.f) v.resize(n);
  for (auto& v : rc.c) v.resize(n);
  const dilatant::MaterialPair mp = dilatant::combine(dtest::table1(), dtest::table1());
  ContactSettings cs;
  for (std::size_t k = 0; k < n; ++k) {
    const double ri = dtest::uniform(seed, k, 0, 3.2e-4, 4.8e-4), rj = dtest::uniform(seed, k, 1, 3.2e-4, 4.8e-4);
    // A fifth of the lanes do not touch (deltan < 0), as in a SIMD batch of the pair loop.
    const double deltan = dtest::uniform(seed, k, 2) < 0.2 ? -dtest::uniform(seed, k, 3, 0, 1e-4)
                                                            : dtest::uniform(seed, k, 3, 0, 3e-5);
    const Vec3d en = unit_vector(seed, k);
    // Shear: from none to far beyond the Coulomb limit, so both branches occur.
    const double shear_scale = std::pow(10.0, dtest::uniform(seed, k, 4, -9, -4));
    const double vals[19] = {en.x, en.y, en.z, deltan,
                             dtest::uniform(seed, k, 5, -1, 1), dtest::uniform(seed, k, 6, -1, 1),
                             dtest::uniform(seed, k, 7, -1, 1), dtest::uniform(seed, k, 8, -2e3, 2e3),
                             dtest::uniform(seed, k, 9, -2e3, 2e3), dtest::uniform(seed, k, 30, -2e3, 2e3),
                             dtest::uniform(seed, k, 31, -2e3, 2e3), dtest::uniform(seed, k, 32, -2e3, 2e3),
                             dtest::uniform(seed, k, 33, -2e3, 2e3), ri - 0.5 * deltan, rj - 0.5 * deltan,
                             shear_scale * dtest::uniform(seed, k, 34, -1, 1), shear_scale * dtest::uniform(seed, k, 35, -1, 1),
                             shear_scale * dtest::uniform(seed, k, 36, -1, 1),
                             dtest::uniform(seed, k, 37) < 0.1 ? 0.0 : dtest::uniform(seed, k, 38, 0.1, 0.8)};
    for (int q = 0; q < 19; ++q) rc.f[q][k] = vals[q];
    const double mi = dtest::sphere_mass(ri), mj = dtest::sphere_mass(rj);
    const double meff = dtest::uniform(seed, k, 39) < 0.2 ? mi : mi * mj / (mi + mj);  // some frozen partners
    const auto cst = Law::pair_constants(cs, mp, ri * rj / (ri + rj), meff);
    for (int q = 0; q < Law::constant_count; ++q) rc.c[q][k] = cst[static_cast<std::size_t>(q)];
  }
  return rc;
}

template <class T>
T lane_load(const std::vector<double>& v, std::size_t k) {
  if constexpr (std::is_same_v<T, double>) return v[k];
  else return Batch::load_unaligned(v.data() + k);
}
template <class T>
void lane_store(std::vector<double>& v, std::size_t k, const T& x) {
  if constexpr (std::is_same_v<T, double>) v[k] = x;
  else x.store_unaligned(v.data() + k);
}

// Evaluates contacts [k, k + lanes(T)) and writes force, torques and shear (12 fields).
template <class Law, class T>
void evaluate(const ContactSettings& s, const RandomContacts& rc, std::size_t k, bool update_history,
              std::vector<double> (&out)[12]) {
  auto ld = [&](int q) { return lane_load<T>(rc.f[q], k); };
  ContactKinematics<T> kin;
  kin.en = {ld(0), ld(1), ld(2)};
  kin.deltan = ld(3);
  kin.vr = {ld(4), ld(5), ld(6)};
  kin.wi = {ld(7), ld(8), ld(9)};
  kin.wj = {ld(10), ld(11), ld(12)};
  kin.cri = ld(13);
  kin.crj = ld(14);
  Vec3<T> shear{ld(15), ld(16), ld(17)};
  const T mu = ld(18);
  T c[dilatant::max_pair_constants];
  for (int q = 0; q < Law::constant_count; ++q) c[q] = lane_load<T>(rc.c[q], k);
  const ContactForces<T> f = dilatant::contact_response<Law, T>(s, c, mu, kin, shear, 1e-6, update_history);
  const T vals[12] = {f.force.x, f.force.y, f.force.z, f.torque_i.x, f.torque_i.y, f.torque_i.z,
                      f.torque_j.x, f.torque_j.y, f.torque_j.z, shear.x, shear.y, shear.z};
  for (int q = 0; q < 12; ++q) lane_store<T>(out[q], k, vals[q]);
}

template <class Law>
void compare_law(uint64_t seed) {
  const std::size_t n = 4096;  // a multiple of every SIMD width
  const RandomContacts rc = make_contacts<Law>(n, seed);
  int settings_tried = 0;
  for (bool limit_force : {false, true})
    for (bool tangential_damping : {false, true})
      for (bool update_history : {false, true}) {
        SCOPED_TRACE(std::string(Law::name) + " limitForce " + std::to_string(limit_force) + " damping " +
                     std::to_string(tangential_damping) + " update " + std::to_string(update_history));
        ContactSettings s;
        s.limit_force = limit_force;
        s.tangential_damping = tangential_damping;
        std::vector<double> scalar[12], vector[12];
        for (auto& v : scalar) v.assign(n, 0.0);
        for (auto& v : vector) v.assign(n, 0.0);
        for (std::size_t k = 0; k < n; ++k) evaluate<Law, double>(s, rc, k, update_history, scalar);
        for (std::size_t k = 0; k < n; k += W) evaluate<Law, Batch>(s, rc, k, update_history, vector);
        std::size_t sliding = 0;
        for (int q = 0; q < 12; ++q)
          for (std::size_t k = 0; k < n; ++k)
            ASSERT_EQ(std::memcmp(&scalar[q][k], &vector[q][k], sizeof(double)), 0)
                << "field " << q << " contact " << k << ": " << scalar[q][k] << " vs " << vector[q][k];
        // The sample must cover both Coulomb branches (and finite results only).
        for (std::size_t k = 0; k < n; ++k) {
          for (int q = 0; q < 12; ++q) ASSERT_TRUE(std::isfinite(scalar[q][k])) << q << " " << k;
          const Vec3d shear_in{rc.f[15][k], rc.f[16][k], rc.f[17][k]};
          const Vec3d shear_out{scalar[9][k], scalar[10][k], scalar[11][k]};
          sliding += update_history && std::memcmp(&shear_in, &shear_out, sizeof(Vec3d)) != 0 &&
                     std::fabs(dot(shear_out, shear_out) - dot(shear_in, shear_in)) > 0.5 * dot(shear_in, shear_in);
        }
        if (update_history) {
          EXPECT_GT(sliding, n / 20) << "too few sliding contacts in the sample";
        }
        ++settings_tried;
      }
  EXPECT_EQ(settings_tried, 8);
}

TEST(SimdScalar, HookeLawBitwise) { compare_law<dilatant::Hooke>(11); }
TEST(SimdScalar, HertzLawBitwise) { compare_law<dilatant::Hertz>(12); }

// ---- whole runs -------------------------------------------------------------------------

struct State {
  std::vector<double> bytes;  // x, v, w by id
};

State dense_run(bool use_simd, dilatant::ContactModel model, dilatant::HistoryMode history, int threads,
                bool two_sided = false) {
  // 600 particles, radii 0.32-0.48 mm, on a jittered 1 mm lattice in a periodic
  // 10 x 10 x 6 mm box with random velocities of up to 1 m/s: dense enough for
  // frequent collisions and a few multi-contact clusters, small enough to be quick.
  const uint64_t seed = 5;
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.01, 0.01, 0.006};
  d.periodic = {true, true, true};
  dilatant::SimulationSettings s = dtest::table1_settings(1e-6);
  s.model = model;
  s.contact.history = history;
  s.use_simd = use_simd;
  s.threads = threads;
  s.two_sided_periodic_pairs = two_sided;
  dilatant::Simulation sim(d, {dtest::table1()}, s);
  int64_t id = 0;
  for (int ix = 0; ix < 10; ++ix)
    for (int iy = 0; iy < 10; ++iy)
      for (int iz = 0; iz < 6; ++iz, ++id) {
        const auto k = static_cast<uint64_t>(id);
        const double r = dtest::uniform(seed, k, 0, 3.2e-4, 4.8e-4);
        const double slack = 0.5e-3 - r;  // jitter that keeps the lattice neighbours apart
        const Vec3d x{(ix + 0.5) * 1e-3 + dtest::uniform(seed, k, 1, -slack, slack),
                      (iy + 0.5) * 1e-3 + dtest::uniform(seed, k, 2, -slack, slack),
                      (iz + 0.5) * 1e-3 + dtest::uniform(seed, k, 3, -slack, slack)};
        const Vec3d v{dtest::uniform(seed, k, 4, -1, 1), dtest::uniform(seed, k, 5, -1, 1),
                      dtest::uniform(seed, k, 6, -1, 1)};
        const Vec3d w{dtest::uniform(seed, k, 7, -500, 500), dtest::uniform(seed, k, 8, -500, 500),
                      dtest::uniform(seed, k, 9, -500, 500)};
        sim.add_particle({id, x, v, w, r});
      }
  sim.run(400);
  State st;
  const auto& p = sim.particles();
  for (int64_t q = 0; q < id; ++q) {
    const std::size_t n = sim.index_of(q);
    for (const auto* f : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}) st.bytes.push_back((*f)[n]);
  }
  EXPECT_GT(sim.pair_contact_records().size(), 10u) << "the run should end with contacts";
  return st;
}

bool same_bytes(const State& a, const State& b) {
  return a.bytes.size() == b.bytes.size() &&
         std::memcmp(a.bytes.data(), b.bytes.data(), a.bytes.size() * sizeof(double)) == 0;
}

TEST(SimdScalar, WholeRunBitwise) {
  for (auto model : {dilatant::ContactModel::hooke, dilatant::ContactModel::hertz})
    for (auto history : {dilatant::HistoryMode::zero_on_separation, dilatant::HistoryMode::keep_until_rebuild}) {
      SCOPED_TRACE(std::string(dilatant::name_of(model)) + " history " + std::to_string(static_cast<int>(history)));
      const State scalar = dense_run(false, model, history, 1);
      const State vector = dense_run(true, model, history, 1);
      EXPECT_TRUE(same_bytes(scalar, vector));
    }
  // Periodic pairs evaluated from both sides (LIGGGHTS newton off), on 1 and 2 threads.
  for (auto model : {dilatant::ContactModel::hooke, dilatant::ContactModel::hertz}) {
    SCOPED_TRACE(std::string(dilatant::name_of(model)) + " two-sided periodic pairs");
    const auto keep = dilatant::HistoryMode::keep_until_rebuild;
    const State scalar = dense_run(false, model, keep, 1, true);
    EXPECT_TRUE(same_bytes(scalar, dense_run(true, model, keep, 1, true)));
    EXPECT_TRUE(same_bytes(scalar, dense_run(true, model, keep, 2, true)));
    EXPECT_FALSE(same_bytes(scalar, dense_run(false, model, keep, 1, false))) << "the two sides should differ";
  }
}

}  // namespace
