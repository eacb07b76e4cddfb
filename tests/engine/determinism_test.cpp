// Bitwise determinism (issue 2): a dense 7400-particle sheared bed run 1000 steps
// gives identical bytes (positions, velocities, angular velocities, compared by id)
// for 1, 2 and 4 threads and on a rerun. The scheduler cuts work into chunks fixed
// by the problem size, and per-particle sums run in a fixed order, so no tolerance
// applies: any difference is a bug.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <gtest/gtest.h>
#include <initializer_list>
#include <memory>
#include <string>
#include <tbb/global_control.h>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::Group;
using dilatant::Simulation;
using dilatant::Vec3d;

// A dense bed of 7400 spheres, built without a settling run: 52 square planes of
// 12 x 12 sites 0.8 mm apart (box 9.6 x 9.6 mm, periodic in x and y, bounded in z),
// successive planes shifted by half a site diagonally and stacked 0.8/sqrt(2) mm
// apart, i.e. an FCC lattice with nearest neighbours 0.8 mm apart (12 of them).
// Radii are drawn from 0.32-0.48 mm (diameters 0.64-0.96, the study's spread) and
// capped, site by site, so that no pair overlaps by more than 2 um (the cap never
// goes below 0.8 - 0.48 = 0.32 mm). Solid fraction 0.65, many pairs just touching.
// 88 free sites, picked by hash, stay empty, leaving exactly 7400 particles. The
// bottom plane is frozen, the top plane moves at +x 1 m/s (kinematic particle
// walls); free particles start on the linear shear profile plus random velocities
// of up to 0.1 m/s and spins. Table 1 hooke, dt = 1 us, skin 0.1 mm.
constexpr int nx = 12, ny = 12, nz = 52;
constexpr double spacing = 0.8e-3;
const double plane_gap = spacing / std::sqrt(2.0);
constexpr std::size_t particle_count = 7400;

struct BedRun {
  std::vector<double> bytes;  // x, v, w by id
  std::vector<double> contact_forces;  // id_i, id_j, force of each pair contact, by ids
  double record_mismatch;  // largest |f - sum of its contact records| / their sizes' sum (or |f|)
  double periodic_record_mismatch;  // largest |f - sum of its contact records| (N), particles in
                                    // pairs across a periodic boundary
  std::size_t contacts;
  double solid_fraction;  // between the wall planes' centres
  double seconds;
};

// Runs `steps` steps in calls of `per_call` steps (0: one call).
BedRun run_bed(int threads, int64_t steps, int64_t per_call = 0) {
  dilatant::Domain d;
  d.lo = {0, 0, -1e-3};
  d.hi = {nx * spacing, ny * spacing, nz * plane_gap + 1e-3};
  d.periodic = {true, true, false};
  dilatant::SimulationSettings s = dtest::table1_settings(1e-6);
  s.threads = threads;
  Simulation sim(d, {dtest::table1()}, s);
  const uint64_t seed = 7401;  // a bed of physics_support's stream with contacts for over half its particles
  const double top_speed = 1.0, height = (nz - 1) * plane_gap;
  const std::size_t sites = std::size_t{nx * ny * nz};
  std::vector<Vec3d> x(sites);
  std::vector<double> r(sites, 0.0);
  std::vector<char> empty(sites, 0);
  double volume = 0;
  for (std::size_t k = 0; k < sites; ++k) {
    const int ix = static_cast<int>(k % nx), iy = static_cast<int>(k / nx % ny), iz = static_cast<int>(k / (nx * ny));
    const double shift = iz % 2 ? 0.5 * spacing : 0.0;
    x[k] = {(ix + 0.25) * spacing + shift, (iy + 0.25) * spacing + shift, iz * plane_gap};
  }
  for (std::size_t holes = 0, t = 0; holes < sites - particle_count; ++t) {
    const std::size_t k = nx * ny + dtest::hash64(seed, t, 99) % (sites - 2 * nx * ny);  // free planes only
    if (!empty[k]) empty[k] = 1, ++holes;
  }
  for (std::size_t k = 0; k < sites; ++k) {
    double rk = dtest::uniform(seed, k, 0, 3.2e-4, 4.8e-4);
    // Already placed sites of this plane and the plane below (minimum image in x, y).
    const std::size_t first = k >= std::size_t{nx * ny} ? (k / (nx * ny) - 1) * nx * ny : 0;
    for (std::size_t q = first; q < k; ++q) {
      if (empty[q]) continue;
      const Vec3d dq = d.minimum_image(x[k], x[q]);
      rk = std::min(rk, std::sqrt(dot(dq, dq)) + 2e-6 - r[q]);
    }
    r[k] = empty[k] ? 0.0 : rk;
    volume += 4.0 / 3.0 * dtest::pi * r[k] * r[k] * r[k];
  }
  int64_t id = 0;
  for (std::size_t k = 0; k < sites; ++k) {
    if (empty[k]) continue;
    const int iz = static_cast<int>(k / (nx * ny));
    const bool wall = iz == 0 || iz == nz - 1;
    dilatant::ParticleInit p{id, x[k], {0, 0, 0}, {0, 0, 0}, r[k]};
    if (wall) {
      p.group = Group::kinematic;
      p.velocity = {iz == 0 ? 0.0 : top_speed, 0, 0};
    } else {
      p.velocity = {top_speed * x[k].z / height + dtest::uniform(seed, k, 4, -0.1, 0.1),
                    dtest::uniform(seed, k, 5, -0.1, 0.1), dtest::uniform(seed, k, 6, -0.1, 0.1)};
      p.angular_velocity = {dtest::uniform(seed, k, 7, -300, 300), dtest::uniform(seed, k, 8, -300, 300),
                            dtest::uniform(seed, k, 9, -300, 300)};
    }
    sim.add_particle(p);
    ++id;
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (per_call <= 0) per_call = steps;
  for (int64_t done = 0; done < steps; done += per_call) sim.run(std::min(per_call, steps - done));
  const auto t1 = std::chrono::steady_clock::now();
  BedRun out;
  out.seconds = std::chrono::duration<double>(t1 - t0).count();
  std::vector<dilatant::PairContactRecord> records = sim.pair_contact_records();
  out.contacts = records.size();
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) {
    return a.id_i != b.id_i ? a.id_i < b.id_i : a.id_j < b.id_j;
  });
  for (const auto& c : records)
    for (double v : {double(c.id_i), double(c.id_j), c.force_on_i.x, c.force_on_i.y, c.force_on_i.z})
      out.contact_forces.push_back(v);
  // Without gravity or walls, a particle's force is the sum of its contact records.
  std::vector<Vec3d> sum(static_cast<std::size_t>(id), Vec3d{0, 0, 0});
  // Except for pairs across a periodic boundary: LIGGGHTS (newton off) evaluates those
  // from each side against the other's ghost, and so does dilatant (pair_kernel.hpp):
  // j's force is its own side's, not -force_on_i.
  std::vector<double> size(static_cast<std::size_t>(id), 0.0);
  std::vector<char> periodic(static_cast<std::size_t>(id), 0);
  for (const auto& c : records) {
    const auto a = static_cast<std::size_t>(c.id_i), b = static_cast<std::size_t>(c.id_j);
    sum[a] = sum[a] + c.force_on_i, sum[b] = sum[b] - c.force_on_i;
    const Vec3d raw = sim.particles().position(sim.index_of(c.id_i)) - sim.particles().position(sim.index_of(c.id_j));
    if (std::abs(raw.x) > 0.5 * d.length(0) || std::abs(raw.y) > 0.5 * d.length(1)) periodic[a] = periodic[b] = 1;
    const double f = std::sqrt(dot(c.force_on_i, c.force_on_i));
    size[a] += f, size[b] += f;
  }
  out.record_mismatch = out.periodic_record_mismatch = 0;
  for (int64_t q = 0; q < id; ++q) {
    const std::size_t n = sim.index_of(q), k = static_cast<std::size_t>(q);
    const Vec3d f = sim.particles().force(n), miss = f - sum[k];
    const double scale = std::max(size[k], std::sqrt(dot(f, f)));
    if (!sim.particles().is_free(n) || scale == 0) continue;
    if (periodic[k])
      out.periodic_record_mismatch = std::max(out.periodic_record_mismatch, std::sqrt(dot(miss, miss)));
    else
      out.record_mismatch = std::max(out.record_mismatch, std::sqrt(dot(miss, miss)) / scale);
  }
  out.solid_fraction = volume / (d.length(0) * d.length(1) * (nz - 1) * plane_gap);
  const auto& p = sim.particles();
  out.bytes.reserve(static_cast<std::size_t>(id) * 9);
  for (int64_t q = 0; q < id; ++q) {
    const std::size_t n = sim.index_of(q);
    for (const auto* f : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}) out.bytes.push_back((*f)[n]);
  }
  return out;
}

std::size_t first_difference(const BedRun& a, const BedRun& b) {
  for (std::size_t k = 0; k < a.bytes.size(); ++k)
    if (std::memcmp(&a.bytes[k], &b.bytes[k], sizeof(double)) != 0) return k;
  return a.bytes.size();
}

TEST(Determinism, ShearedBed7400ThreadsAndRerun) {
  // TBB caps its workers at the core count (2 here); lift the cap so that
  // "4 threads" really runs 4 (oversubscribed) threads.
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 4);
  const int64_t steps = 1000;
  const BedRun one = run_bed(1, steps);
  ASSERT_EQ(one.bytes.size(), particle_count * 9);
  // A dense, sheared bed: contacts everywhere (measured: 2300 after 100 steps,
  // 4500 after 1000 as the shear band fills the bed).
  EXPECT_GT(one.contacts, particle_count / 2) << one.contacts << " contacts";
  RecordProperty("contacts", static_cast<int>(one.contacts));
  RecordProperty("solid_fraction", std::to_string(one.solid_fraction));
  EXPECT_GT(one.solid_fraction, 0.5);
  RecordProperty("seconds_1_thread", std::to_string(one.seconds));
  for (int threads : {2, 4, 1}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    const BedRun other = run_bed(threads, steps);
    RecordProperty("seconds_" + std::to_string(threads) + "_threads_rerun", std::to_string(other.seconds));
    ASSERT_EQ(other.bytes.size(), one.bytes.size());
    const std::size_t k = first_difference(one, other);
    EXPECT_EQ(k, one.bytes.size()) << "first difference: particle id " << k / 9 << ", field " << k % 9 << ": "
                                   << one.bytes[k < one.bytes.size() ? k : 0] << " vs "
                                   << other.bytes[k < one.bytes.size() ? k : 0];
  }
}

// A run split into calls of any length gives the same bytes as one call: nothing
// that run() keeps between its steps (rebuild decisions, health-check cadence, a
// pass shared by two steps, should one come back) may depend on where calls end.
// The contact forces kept for output too: a run records them on its last step
// only, so a stale record would differ from the step-by-step run's.
TEST(Determinism, OneCallAndStepByStepAgree) {
  const int64_t steps = 300;
  const BedRun together = run_bed(1, steps);
  const BedRun step_by_step = run_bed(1, steps, 1);
  const BedRun in_sevens = run_bed(2, steps, 7);
  for (const BedRun* other : {&together, &step_by_step, &in_sevens}) {
    const std::size_t k = first_difference(together, *other);
    EXPECT_EQ(k, together.bytes.size()) << "first difference: particle id " << k / 9 << ", field " << k % 9;
    // The same additions in another order: a few ulps of the largest term, far below
    // what the forces change in one step of this sheared bed.
    EXPECT_LT(other->record_mismatch, 1e-12);
    // The two sides of a periodic pair differ by kn times the ulps by which forming
    // x_j + L first moves the overlap (measured: up to 1.2e-14 N per pair here).
    EXPECT_LT(other->periodic_record_mismatch, 1e-13);
    ASSERT_EQ(together.contact_forces.size(), other->contact_forces.size());
    EXPECT_EQ(0, std::memcmp(together.contact_forces.data(), other->contact_forces.data(),
                             together.contact_forces.size() * sizeof(double)));
  }
}

}  // namespace
