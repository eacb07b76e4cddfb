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

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/force_task_plan.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"
#include "dilatant/kernels/pair_kernel.hpp"

namespace {

using namespace dilatant;

// Deterministic uniform numbers in [0, 1) (64-bit LCG, top 53 bits).
struct Lcg {
  uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * 0x1.0p-53;
  }
};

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
  Lcg rng{seed};
  for (std::size_t k = 0; k < n; ++k) {
    ParticleInit p;
    p.id = static_cast<int64_t>(k);
    p.position = {rng.next() * c.domain.hi.x, rng.next() * c.domain.hi.y, rng.next() * c.domain.hi.z};
    p.radius = 0.5 * d * (0.8 + 0.4 * rng.next());
    p.group = rng.next() < 0.1 ? Group::kinematic : Group::free;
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

// The list of case c as the engine builds it: cells of 2 r_max + skin.
NeighborList built_list(const Case& c, int threads) {
  double rmax = 0;
  for (double r : c.store.radius) rmax = std::max(rmax, r);
  CellGrid grid;
  grid.bin(c.store, c.domain, 2 * rmax + c.skin);
  Scheduler sched(threads);
  NeighborList nl;
  nl.build(c.store, c.domain, grid, c.skin, sched);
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

// The skin check with a bound (moved_in_block) gives the measured answer
// (moved_beyond_half_skin) for every block at every step, while particles drift at
// speeds from 1 mm/s to 1 m/s, some of them speeding up. A bound that ever fell below
// a block's true displacement would show as a block reported unmoved that has moved.
TEST(NeighborList, SkinCheckBoundAgreesWithMeasurement) {
  Case c = random_case(1500, 13);
  ParticleStore& p = c.store;
  NeighborList nl = built_list(c, 1);
  Lcg rng{17};
  std::vector<Vec3d> v(p.size());
  for (std::size_t n = 0; n < p.size(); ++n) {
    const double speed = std::pow(10.0, -3 + 3 * rng.next());
    v[n] = {speed * (2 * rng.next() - 1), speed * (2 * rng.next() - 1), speed * (2 * rng.next() - 1)};
  }
  const double dt = 1e-6;
  const std::size_t block = NeighborList::check_block;
  int steps_with_a_move = 0;
  for (int step = 0; step < 400; ++step) {
    for (std::size_t begin = 0; begin < p.size(); begin += block) {
      const std::size_t end = std::min(p.size(), begin + block);
      double largest = 0;
      for (std::size_t n = begin; n < end; ++n) {
        if (n % 7 == 0) v[n] = 1.02 * v[n];  // speeding up
        p.x[n] += dt * v[n].x, p.y[n] += dt * v[n].y, p.z[n] += dt * v[n].z;
        largest = std::max(largest, std::sqrt(dot(v[n], v[n])));
      }
      // A valid bound on this step's displacement: dt |v|max plus rounding room.
      const bool bounded = nl.moved_in_block(p, begin, end, dt * largest * (1 + 1e-12) + 1e-15);
      const bool measured = nl.moved_beyond_half_skin(p, begin, end);
      ASSERT_EQ(bounded, measured) << "step " << step << ", block from particle " << begin;
      steps_with_a_move += measured;
    }
  }
  EXPECT_GT(steps_with_a_move, 0) << "some blocks should move beyond half the skin";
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
  Lcg rng{31};
  for (double& z : sorted.store.z) z = rng.next() * sorted.domain.hi.z;
  CellGrid grid;
  grid.bin(sorted.store, sorted.domain, 2 * rmax + sorted.skin);
  sorted.store.permute(std::vector<std::size_t>(grid.cell_order().begin(), grid.cell_order().end()));
  const std::size_t shared = expect_shared_blocks_match_readers(sorted);
  const std::size_t blocks = (sorted.store.size() + ForceTaskPlan::block - 1) / ForceTaskPlan::block;
  EXPECT_GT(shared, 0u);
  EXPECT_LT(shared, blocks) << "some blocks of a sorted store should be read by one task alone";
}
