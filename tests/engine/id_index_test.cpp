// Particle ids of any non-negative 64-bit value (issue 15): the id index is a table
// by id for dense ids and a sorted table for sparse ones, so 2^63 - 1 costs no more
// memory than 0; a run with sparse ids gives the bytes of the same run with dense ids
// (the index is internal: ids name particles, they change no arithmetic).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "dilatant/engine/error.hpp"
#include "dilatant/engine/id_index.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::IdIndex;
using dilatant::SimulationError;

std::string build_error(const std::vector<int64_t>& ids) {
  IdIndex index;
  try {
    index.build(ids.data(), ids.size());
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

TEST(IdIndex, DenseIdsUseTheDirectTable) {
  const std::vector<int64_t> ids{3, 1, 2, 0, 7};
  IdIndex index;
  index.build(ids.data(), ids.size());
  EXPECT_FALSE(index.is_sorted_table());
  for (std::size_t n = 0; n < ids.size(); ++n) EXPECT_EQ(index.find(ids[n]), static_cast<int64_t>(n));
  for (int64_t absent : {int64_t{4}, int64_t{8}, int64_t{-1}, std::numeric_limits<int64_t>::max()})
    EXPECT_EQ(index.find(absent), -1) << absent;
}

TEST(IdIndex, SparseIdsUseTheSortedTable) {
  const int64_t top = std::numeric_limits<int64_t>::max();
  const std::vector<int64_t> ids{top, 5, int64_t{1} << 31, 1000000000000000, 0, top - 1};
  IdIndex index;
  index.build(ids.data(), ids.size());
  EXPECT_TRUE(index.is_sorted_table());
  for (std::size_t n = 0; n < ids.size(); ++n) EXPECT_EQ(index.find(ids[n]), static_cast<int64_t>(n));
  for (int64_t absent : {int64_t{1}, int64_t{6}, top - 2, int64_t{-5}}) EXPECT_EQ(index.find(absent), -1) << absent;
}

TEST(IdIndex, EmptySetFindsNothing) {
  IdIndex index;
  index.build(nullptr, 0);
  EXPECT_EQ(index.find(0), -1);
}

TEST(IdIndex, NegativeAndRepeatedIdsAreErrors) {
  EXPECT_EQ(build_error({1, -3, 2}), "particle ids must not be negative (got -3)");
  EXPECT_EQ(build_error({4, 2, 4}), "particle id 4 is used twice");                            // direct
  EXPECT_EQ(build_error({4, int64_t{1} << 60, 9, int64_t{1} << 60}), "particle id 1152921504606846976 is used twice");  // sorted
}

// A gas of 400 spheres in a periodic box, 600 steps with a reorder at every rebuild
// (pair histories then move by id): positions, velocities and spins by particle.
std::vector<double> run_gas(int64_t (*id_of)(int64_t)) {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.008, 0.008, 0.008};
  d.periodic = {true, true, true};
  dilatant::SimulationSettings s = dtest::table1_settings();
  s.reorder_every = 1;
  dilatant::Simulation sim(d, {dtest::table1()}, s);
  constexpr int64_t count = 400;
  for (int64_t k = 0; k < count; ++k) {  // a lattice of 0.8 mm sites, radii 0.3-0.4 mm: some touch
    const auto u = [k](uint64_t q, double lo, double hi) { return dtest::uniform(15, static_cast<uint64_t>(k), q, lo, hi); };
    const dilatant::Vec3d x{0.0004 + 0.0008 * static_cast<double>(k % 10), 0.0004 + 0.0008 * static_cast<double>(k / 10 % 10),
                            0.0004 + 0.002 * static_cast<double>(k / 100)};
    sim.add_particle({id_of(k), x, {u(0, -0.5, 0.5), u(1, -0.5, 0.5), u(2, -0.5, 0.5)}, {0, 0, u(3, -50, 50)},
                      u(4, 3.9e-4, 4.2e-4)});
  }
  sim.run(600);
  EXPECT_GT(sim.neighbors().builds(), 3) << "the run must reorder (histories carried by id)";
  std::vector<double> out;
  const dilatant::ParticleStore& p = sim.particles();
  for (int64_t k = 0; k < count; ++k) {
    const std::size_t n = sim.index_of(id_of(k));
    for (double v : {p.x[n], p.y[n], p.z[n], p.vx[n], p.vy[n], p.vz[n], p.wx[n], p.wy[n], p.wz[n]}) out.push_back(v);
  }
  return out;
}

int64_t dense_id(int64_t k) { return k + 1; }
// Spread over the whole positive range, out of order: an odd multiplier is a
// bijection modulo 2^63.
int64_t sparse_id(int64_t k) {
  return static_cast<int64_t>((static_cast<uint64_t>(k + 1) * 0x9E3779B97F4A7C15ull) & 0x7FFFFFFFFFFFFFFFull);
}

TEST(IdIndex, SparseIdsRunToTheBytesOfDenseOnes) {
  const std::vector<double> dense = run_gas(dense_id), sparse = run_gas(sparse_id);
  ASSERT_EQ(dense.size(), sparse.size());
  for (std::size_t k = 0; k < dense.size(); ++k) ASSERT_EQ(dense[k], sparse[k]) << "value " << k;
}

}  // namespace
