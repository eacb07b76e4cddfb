// The Verlet list against the definition, pair by pair: every i < j within
// r_i + r_j + skin (minimum image), no pair of two kinematic particles, rows sorted
// by j, and the transposed columns the exact inverse. The build tests candidates a
// SIMD batch at a time over runs of x-adjacent cells, with masks for the run's end,
// for i < j and for kinematic pairs; a brute-force O(N^2) check catches a pair any of
// them drops or adds.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <gtest/gtest.h>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/common/counter_rng.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/force_task_plan.hpp"
#include "dilatant/engine/integrator.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"
#include "dilatant/kernels/pair_kernel.hpp"

namespace {

using namespace dilatant;

struct Case {
  Domain domain;
  ParticleStore store;
  double skin;
};

// A random polydisperse gas at the study's size spread (0.8-1.2 d), periodic in x
// and y, bounded in z, a tenth of the particles kinematic. Overlaps are allowed: the
// list does not care.
Case random_case(std::size_t n, uint64_t seed) {
  Case c;
  const double d = 0.8e-3;
  c.domain.lo = {0, 0, 0};
  c.domain.hi = {9.7 * d, 7.3 * d, 8.1 * d};  // not whole cells: the last cell is wider
  c.domain.periodic = {true, true, false};
  c.skin = 0.125 * d;
  const CounterStreams rng(seed);  // particle k draws from stream k
  for (std::size_t k = 0; k < n; ++k) {
    const CounterRng r = rng.stream(k);
    ParticleInit p;
    p.id = static_cast<int64_t>(k);
    p.position = {r.uniform(0) * c.domain.hi.x, r.uniform(1) * c.domain.hi.y, r.uniform(2) * c.domain.hi.z};
    p.radius = 0.5 * d * (0.8 + 0.4 * r.uniform(3));
    p.group = r.uniform(4) < 0.1 ? Group::kinematic : Group::free;
    c.store.add(p, 2500.0);
  }
  return c;
}

double distance_sq(const Case& c, std::size_t a, std::size_t b) {
  const MinimumImage box = c.domain.minimum_image();
  const double d[3] = {c.store.x[a] - c.store.x[b], c.store.y[a] - c.store.y[b], c.store.z[a] - c.store.z[b]};
  double s = 0;
  for (int q = 0; q < 3; ++q) {
    const double e = d[q] - box.length[q] * std::nearbyint(d[q] * box.inverse[q]);
    s += e * e;
  }
  return s;
}

// The same gas with its particles in order of height, as the engine's cell order
// leaves a bed bounded in z: each check block is then a compact slab.
Case layered_case(std::size_t n, uint64_t seed) {
  const Case r = random_case(n, seed);
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r.store.z[a] < r.store.z[b]; });
  Case c;
  c.domain = r.domain, c.skin = r.skin;
  for (std::size_t k : order) {
    ParticleInit p;
    p.id = r.store.id[k];
    p.position = {r.store.x[k], r.store.y[k], r.store.z[k]};
    p.radius = r.store.radius[k];
    p.group = r.store.is_free(k) ? Group::free : Group::kinematic;
    c.store.add(p, 2500.0);
  }
  return c;
}

// The list of case c as the engine builds it: cells of 2 r_max + skin.
NeighborList built_list(const Case& c, int threads) {
  double rmax = 0;
  for (double r : c.store.radius) rmax = std::max(rmax, r);
  CellGrid grid;
  grid.bin(c.store, c.domain, 2 * rmax + c.skin);
  Scheduler sched(threads);
  NeighborList nl;
  nl.set_periodic(c.domain.periodic);
  nl.build(c.store, c.domain, grid, c.skin, sched);
  return nl;
}

NeighborList built_list(const Case& c, int threads, NeighborList::SkinRule rule) {
  NeighborList nl = built_list(c, threads);
  nl.set_skin_rule(rule);
  return nl;
}

// Checks the list built with `threads` threads; returns the number of pairs.
std::size_t expect_list_matches_definition(const Case& c, int threads) {
  const ParticleStore& p = c.store;
  const NeighborList nl = built_list(c, threads);

  std::set<std::pair<int32_t, int32_t>> expected;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b) {
      if (!p.is_free(a) && !p.is_free(b)) continue;
      const double cut = p.radius[a] + p.radius[b] + c.skin;
      if (distance_sq(c, a, b) <= cut * cut) expected.insert({static_cast<int32_t>(a), static_cast<int32_t>(b)});
    }

  std::set<std::pair<int32_t, int32_t>> listed;
  const int32_t *i = nl.i(), *j = nl.j();
  for (std::size_t k = 0; k < nl.pair_count(); ++k) {
    EXPECT_TRUE(listed.insert({i[k], j[k]}).second) << "pair listed twice: " << i[k] << ", " << j[k];
    if (k > 0 && i[k] == i[k - 1]) {
      EXPECT_LT(j[k - 1], j[k]) << "row " << i[k] << " not sorted";
    }
  }
  for (const auto& e : expected)
    EXPECT_TRUE(listed.count(e)) << "missing pair " << e.first << ", " << e.second;
  for (const auto& l : listed)
    EXPECT_TRUE(expected.count(l)) << "extra pair " << l.first << ", " << l.second;

  // Rows: particle a's slots are [row_begin(a), row_end(a)) and all have i = a.
  EXPECT_EQ(nl.particle_count(), p.size());
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t k = nl.row_begin(a); k < nl.row_end(a); ++k) EXPECT_EQ(i[k], static_cast<int32_t>(a));
  // Columns: particle b's entries are its slots as j, in increasing slot order, and
  // column_of_slot is the inverse.
  const int32_t *column_slots = nl.column_slots(), *column_of_slot = nl.column_of_slot();
  for (std::size_t b = 0; b < p.size(); ++b)
    for (std::size_t m = nl.column_begin(b); m < nl.column_end(b); ++m) {
      const auto k = static_cast<std::size_t>(column_slots[m]);
      EXPECT_EQ(j[k], static_cast<int32_t>(b));
      EXPECT_EQ(static_cast<std::size_t>(column_of_slot[k]), m);
      if (m > nl.column_begin(b)) {
        EXPECT_LT(column_slots[m - 1], column_slots[m]);
      }
    }
  EXPECT_EQ(nl.column_end(p.size() - 1), nl.pair_count());
  return expected.size();
}

TEST(NeighborList, MatchesTheDefinitionPairByPair) {
  // 1500 particles: about 5 per cell, so runs span several batches and end mid-batch.
  const Case c = random_case(1500, 7);
  EXPECT_GT(expect_list_matches_definition(c, 1), 2 * c.store.size()) << "the case should be dense";
  expect_list_matches_definition(c, 2);
}

TEST(NeighborList, MatchesTheDefinitionWhenSparse) {
  // A tenth of the density: most cells hold 0 or 1 particle, runs are shorter than a batch.
  const Case c = random_case(150, 11);
  EXPECT_GT(expect_list_matches_definition(c, 2), 0u);
}

// Positions that drifted out of the periodic box since they were last wrapped (by
// up to a box length, either way) are the same physical state: the list finds the
// same pairs. The cell grid wraps them on periodic axes (it clamped them once, and
// lost the pairs across the boundary).
TEST(NeighborList, MatchesTheDefinitionWithUnwrappedPositions) {
  Case c = random_case(500, 43);
  const std::size_t wrapped_pairs = expect_list_matches_definition(c, 1);
  const double lx = c.domain.length(0), ly = c.domain.length(1);
  for (std::size_t n = 0; n < c.store.size(); n += 3) c.store.x[n] += lx;
  for (std::size_t n = 1; n < c.store.size(); n += 3) c.store.x[n] -= lx, c.store.y[n] -= ly;
  EXPECT_EQ(expect_list_matches_definition(c, 2), wrapped_pairs);
}

// Velocities of a sheared, stirred packing: a flow along x growing with z up to
// `shear` (m/s), plus random speeds from 1 mm/s to `stir` in every direction.
std::vector<Vec3d> sheared_velocities(const Case& c, double shear, double stir, uint64_t seed) {
  const CounterStreams rng(seed);  // particle n draws from stream n
  std::vector<Vec3d> v(c.store.size());
  for (std::size_t n = 0; n < v.size(); ++n) {
    const CounterRng r = rng.stream(n);
    const double speed = stir > 0 ? std::pow(10.0, -3 + std::log10(stir / 1e-3) * r.uniform(0)) : 0.0;
    v[n] = {shear * c.store.z[n] / c.domain.hi.z + speed * (2 * r.uniform(1) - 1), speed * (2 * r.uniform(2) - 1),
            speed * (2 * r.uniform(3) - 1)};
  }
  return v;
}

// One drift of every block as a step does it, each block's bounds widened by it.
void drift_blocks(Case& c, NeighborList& nl, double dt) {
  for (std::size_t begin = 0; begin < c.store.size(); begin += NeighborList::check_block)
    nl.widen_block(begin, drift(c.store, dt, begin, std::min(c.store.size(), begin + NeighborList::check_block)));
}

// The skin check through the blocks' bounds (needs_rebuild) gives the measured
// answer (beyond_skin) at every step, while particles drift at speeds from 1 mm/s to
// 1 m/s over a shear flow, some of them speeding up, rebuilt whenever it says so. A
// bound that ever fell below a true displacement would show as a step reported
// unmoved that has moved.
// Each rule, on the random gas and on the layered one (where condition (c) of the
// local ranges compares only the blocks within reach of each other).
struct RuleCase {
  NeighborList::SkinRule rule;
  bool layered;
  std::size_t particles;
};
const RuleCase rule_cases[] = {{NeighborList::SkinRule::half_skin_or_ranges, false, 500},
                               {NeighborList::SkinRule::half_skin, false, 500},
                               {NeighborList::SkinRule::half_skin_or_ranges_or_local, false, 500},
                               {NeighborList::SkinRule::half_skin_or_ranges_or_local, true, 1500}};

TEST(NeighborList, SkinCheckBoundsAgreeWithMeasurement) {
  for (const RuleCase& rc : rule_cases) {
  Case c = rc.layered ? layered_case(1500, 13) : random_case(1500, 13);
  ParticleStore& p = c.store;
  NeighborList nl = built_list(c, 1, rc.rule);
  const std::vector<Vec3d> v = sheared_velocities(c, 1.0, 1.0, 17);
  for (std::size_t n = 0; n < p.size(); ++n) p.vx[n] = v[n].x, p.vy[n] = v[n].y, p.vz[n] = v[n].z;
  Scheduler sched(2);
  int rebuilds = 0;
  for (int step = 0; step < 600; ++step) {
    for (std::size_t n = 0; n < p.size(); n += 7) p.vx[n] *= 1.01, p.vy[n] *= 1.01, p.vz[n] *= 1.01;  // speeding up
    drift_blocks(c, nl, 1e-6);
    const bool measured = nl.beyond_skin(p);
    ASSERT_EQ(nl.needs_rebuild(p, sched), measured) << "rule " << static_cast<int>(rc.rule) << ", step " << step;
    if (measured) {
      nl = built_list(c, 1, rc.rule);
      ++rebuilds;
    }
  }
  EXPECT_GT(rebuilds, 3) << "the particles should move beyond the skin several times";
  }
}

// What the check is for: until it fails, every pair that touches (distance <=
// r_i + r_j, minimum image, not both kinematic) is in the list, checked against all
// pairs at every step of a stirred shear flow. Particles speed up so that steps
// near the limit occur for both conditions.
TEST(NeighborList, ListHoldsEveryTouchingPairUntilTheCheckFails) {
  for (const RuleCase& rc : rule_cases)
  for (double stir : {0.0, 0.3, 1.0}) {
    Case c = rc.layered ? layered_case(rc.particles, 29) : random_case(rc.particles, 29);
    ParticleStore& p = c.store;
    NeighborList nl = built_list(c, 1, rc.rule);
    const std::vector<Vec3d> v = sheared_velocities(c, 2.0, stir, 31);
    for (std::size_t n = 0; n < p.size(); ++n) p.vx[n] = v[n].x, p.vy[n] = v[n].y, p.vz[n] = v[n].z;
    Scheduler sched(1);
    int rebuilds = 0, kept_beyond_global = 0;
    for (int step = 0; step < 300; ++step) {
      drift_blocks(c, nl, 1e-6);
      const bool measured = nl.beyond_skin(p);
      const bool rebuild = nl.needs_rebuild(p, sched);
      ASSERT_EQ(rebuild, measured) << "rule " << static_cast<int>(rc.rule) << ", step " << step;
      nl.set_skin_rule(NeighborList::SkinRule::half_skin_or_ranges);
      kept_beyond_global += !rebuild && nl.beyond_skin(p);  // kept by condition (c) alone
      nl.set_skin_rule(rc.rule);
      if (rebuild) {
        nl = built_list(c, 1, rc.rule);
        ++rebuilds;
        continue;
      }
      std::set<std::pair<int32_t, int32_t>> listed;
      for (std::size_t k = 0; k < nl.pair_count(); ++k) listed.insert({nl.i()[k], nl.j()[k]});
      for (std::size_t a = 0; a < p.size(); ++a)
        for (std::size_t b = a + 1; b < p.size(); ++b) {
          if (!p.is_free(a) && !p.is_free(b)) continue;
          const double touch = p.radius[a] + p.radius[b];
          if (distance_sq(c, a, b) > touch * touch) continue;
          ASSERT_TRUE(listed.count({static_cast<int32_t>(a), static_cast<int32_t>(b)}))
              << "rule " << static_cast<int>(rc.rule) << (rc.layered ? " layered" : "") << ", stir " << stir
              << ", step " << step << ": touching pair " << a << "-" << b << " not listed";
        }
    }
    EXPECT_GT(rebuilds, 1) << "stir " << stir;
    // The layered gas is where condition (c) keeps lists that (b) would rebuild: the
    // pairs are checked on those steps too.
    if (rc.layered) {
      EXPECT_GT(kept_beyond_global, 20) << "stir " << stir;
    }
  }
}

// Condition (c) in a plain shear flow of the layered gas: neighbours move alike, so
// the list lives several times longer than by the global ranges (b), which wait for
// the fastest particle to move a skin; with the blocks too close to tell apart (the
// random gas: every block spans the height) it is no better than (b) without 0.
TEST(NeighborList, LocalRangesKeepAShearFlowsListLonger) {
  auto life = [](const Case& c0, NeighborList::SkinRule rule) {
    Case c = c0;
    NeighborList nl = built_list(c, 1, rule);
    for (std::size_t n = 0; n < c.store.size(); ++n)
      c.store.vx[n] = 1.0 * c.store.z[n] / c.domain.hi.z, c.store.vy[n] = 0, c.store.vz[n] = 0;
    Scheduler sched(1);
    int step = 0;
    while (!nl.needs_rebuild(c.store, sched) && step < 100000) drift_blocks(c, nl, 1e-6), ++step;
    return step;
  };
  const Case layered = layered_case(3000, 37);
  const int global = life(layered, NeighborList::SkinRule::half_skin_or_ranges);
  const int local = life(layered, NeighborList::SkinRule::half_skin_or_ranges_or_local);
  EXPECT_GT(local, 2 * global) << "global ranges " << global << " steps, local " << local;
}

// In a plain shear flow (x velocities from 0 at the bottom to Vw at the top) the
// displacements along x range over [0, Vw t]: condition (b) holds until Vw t
// reaches the skin, twice as long as the classic |dx| <= skin/2.
TEST(NeighborList, ShearFlowKeepsItsListForAFullSkin) {
  Case c = random_case(1000, 37);
  ParticleStore& p = c.store;
  NeighborList nl = built_list(c, 1);
  const double vw = 1.0, dt = 1e-6;
  double vmax = 0;
  for (std::size_t n = 0; n < p.size(); ++n) {
    p.vx[n] = vw * p.z[n] / c.domain.hi.z, p.vy[n] = 0, p.vz[n] = 0;
    vmax = std::max(vmax, p.vx[n]);
  }
  Scheduler sched(1);
  int step = 0;
  while (!nl.needs_rebuild(p, sched) && step < 10000) drift_blocks(c, nl, dt), ++step;
  // The fastest particle has moved a skin, within one step.
  EXPECT_NEAR(step * dt * vmax, c.skin, 1.5 * dt * vmax);
}

}  // namespace

// The blocks each force task reads, against a brute-force count over the slots: a
// task reads the blocks of its own particles and of both particles of each of its
// pairs. The integrator finishes a block when the last of its readers is done, so a
// reader left out would let a block move while a task still reads it.
// Returns the number of shared blocks.
std::size_t expect_shared_blocks_match_readers(const Case& c) {
  const ParticleStore& p = c.store;
  const NeighborList nl = built_list(c, 2);
  Scheduler sched(2);
  ForceTaskPlan plan;
  plan.build(nl, sched);

  const std::size_t block = ForceTaskPlan::block;
  const std::size_t blocks = (p.size() + block - 1) / block, tasks = plan.task_count();
  auto task_of = [&](std::size_t a) {
    std::size_t t = 0;
    while (plan.task_end(t) <= a) ++t;  // skips empty tasks
    return t;
  };
  const int32_t *i = nl.i(), *j = nl.j();
  std::vector<std::set<std::size_t>> readers(blocks);
  for (std::size_t a = 0; a < p.size(); ++a) readers[a / block].insert(task_of(a));
  for (std::size_t k = 0; k < nl.pair_count(); ++k) {
    const std::size_t t = task_of(static_cast<std::size_t>(i[k]));
    readers[static_cast<std::size_t>(i[k]) / block].insert(t);
    readers[static_cast<std::size_t>(j[k]) / block].insert(t);
  }

  std::vector<std::size_t> shared;
  for (std::size_t b = 0; b < blocks; ++b) {
    EXPECT_EQ(plan.block_shared(b), readers[b].size() > 1) << "block " << b;
    if (readers[b].size() > 1) shared.push_back(b);
  }
  std::vector<std::size_t> planned;
  for (std::size_t q = 0; q < plan.shared_block_count(); ++q) planned.push_back(plan.shared_block(q));
  EXPECT_EQ(planned, shared);
  for (std::size_t q = 0; q < std::min(shared.size(), plan.shared_block_count()); ++q)
    EXPECT_EQ(static_cast<std::size_t>(plan.shared_block_readers(q)), readers[shared[q]].size())
        << "shared block " << shared[q];
  std::vector<int> unshared_owners(blocks, 0);
  for (std::size_t t = 0; t < tasks; ++t) {
    std::set<std::size_t> listed, expected;
    for (std::size_t m = plan.task_shared_begin(t); m < plan.task_shared_end(t); ++m)
      listed.insert(plan.shared_block(plan.task_shared(m)));
    for (std::size_t b : shared)
      if (readers[b].count(t)) expected.insert(b);
    EXPECT_EQ(listed, expected) << "task " << t;
    // The unshared blocks of task t: read by t alone.
    const auto [first, end] = plan.task_blocks(t);
    for (std::size_t b = first; b < end; ++b)
      if (!plan.block_shared(b)) {
        EXPECT_EQ(readers[b], std::set<std::size_t>{t}) << "block " << b;
        ++unshared_owners[b];
      }
  }
  for (std::size_t b = 0; b < blocks; ++b)
    EXPECT_EQ(unshared_owners[b], readers[b].size() > 1 ? 0 : 1) << "block " << b << " finished once";
  return shared.size();
}

TEST(NeighborList, SharedBlocksListEveryReadingTask) {
  // In random index order nearly every block is read by several tasks.
  expect_shared_blocks_match_readers(random_case(1500, 19));
  // Tasks smaller than a block: blocks straddle several of them.
  expect_shared_blocks_match_readers(random_case(150, 23));
  // Sorted by cell, as the engine keeps the store: most blocks are read by one task.
  Case sorted = random_case(6000, 29);
  double rmax = 0;
  for (double r : sorted.store.radius) rmax = std::max(rmax, r);
  sorted.domain.hi.z *= 4;  // 4 times the height at the same density
  const CounterRng rng(31, 0);
  for (std::size_t n = 0; n < sorted.store.size(); ++n) sorted.store.z[n] = rng.uniform(n) * sorted.domain.hi.z;
  CellGrid grid;
  grid.bin(sorted.store, sorted.domain, 2 * rmax + sorted.skin);
  sorted.store.permute(std::vector<std::size_t>(grid.cell_order().begin(), grid.cell_order().end()));
  const std::size_t shared = expect_shared_blocks_match_readers(sorted);
  const std::size_t blocks = (sorted.store.size() + ForceTaskPlan::block - 1) / ForceTaskPlan::block;
  EXPECT_GT(shared, 0u);
  EXPECT_LT(shared, blocks) << "some blocks of a sorted store should be read by one task alone";
}
