// Pair state across a rebuild, carried both ways: by particle id (touching_histories
// before the build, adopt after it: what a reorder needs) and by merging each
// particle's old and new rows (adopt_same_indices: a rebuild where every particle kept
// its index). The two must give the same bytes in every per-slot array, shear
// histories, law constants and touch flags included, in both history modes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/force_settings.hpp"
#include "dilatant/engine/force_task_plan.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/engine/particle_rows.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/kernels/pair_kernel.hpp"
#include "physics_support.hpp"

namespace {

using namespace dilatant;

std::string saved_bytes(const PairContacts& pc, const std::string& name) {
  const std::string path = testing::TempDir() + "/" + name;
  {
    BinaryWriter w(path);
    pc.save(w);
    w.finish();
  }
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  std::string bytes(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

void expect_both_carries_agree(HistoryMode mode) {
  // A dense random gas of the study's size spread, periodic in x and y, moving at
  // random velocities up to 0.2 m/s, so that histories build up and pairs part and
  // meet between the two lists.
  const double d = 0.8e-3, skin = 0.125 * d, dt = 1e-6;
  Domain domain;
  domain.lo = {0, 0, 0};
  domain.hi = {8 * d, 8 * d, 8 * d};
  domain.periodic = {true, true, false};
  ParticleStore p;
  for (int64_t k = 0; k < 700; ++k) {
    const auto u = [k](uint64_t q, double lo, double hi) {
      return dtest::uniform(41, static_cast<uint64_t>(k), q, lo, hi);
    };
    ParticleInit q;
    q.id = k;
    q.position = {u(0, 0, domain.hi.x), u(1, 0, domain.hi.y), u(2, 0, domain.hi.z)};
    q.velocity = {u(3, -0.2, 0.2), u(4, -0.2, 0.2), u(5, -0.2, 0.2)};
    q.radius = 0.5 * d * u(6, 0.8, 1.2);
    p.add(q, 2500.0);
  }
  dilatant::IdIndex index_of_id;
  index_of_id.build(p.id.data(), p.size());

  const Material m = dtest::table1();
  ForceSettings s;
  s.contact.history = mode;
  s.timestep = dt;
  Scheduler sched(2);
  const MinimumImage box = domain.minimum_image();
  auto build = [&](NeighborList& nl) {
    CellGrid grid;
    grid.bin(p, domain, 1.2 * d + skin);
    nl.build(p, domain, grid, skin, sched);
  };
  auto drift = [&](int steps) {
    for (int step = 0; step < steps; ++step) {
      for (std::size_t n = 0; n < p.size(); ++n) p.x[n] += dt * p.vx[n], p.y[n] += dt * p.vy[n], p.z[n] += dt * p.vz[n];
    }
  };

  NeighborList nl;
  PairContacts pc;
  pc.set_materials({combine(m, m)}, 1);
  build(nl);
  ForceTaskPlan plan;
  plan.build(nl, sched);
  ParticleRows rows;
  rows.copy_all(p, sched);
  pc.adopt(nl, p, rows, box, s, {}, index_of_id, sched);
  for (int step = 0; step < 60; ++step) {  // 60 um at 1 m/s: many pairs part and meet
    drift(1);
    rows.copy_all(p, sched);
    pc.compute(nl, plan, p, rows, box, s, true, true, sched);
  }
  // As in a step, the particles drift between the last force evaluation and the
  // rebuild: some pairs touch now that did not then, and the other way round. Here
  // backwards for 20 steps: straight paths only part, so pairs that parted come back.
  for (std::size_t n = 0; n < p.size(); ++n) p.vx[n] = -p.vx[n], p.vy[n] = -p.vy[n], p.vz[n] = -p.vz[n];
  drift(20);
  rows.copy_all(p, sched);
  const CarriedHistories carried = pc.touching_histories(nl, p, mode, sched);
  build(nl);  // the same indices: the old rows are nl.previous_j()

  PairContacts by_id = pc, by_merge = pc;
  by_id.adopt(nl, p, rows, box, s, carried, index_of_id, sched);
  by_merge.adopt_same_indices(nl, p, rows, box, s, sched);
  std::size_t restored = 0, with_shear = 0, restored_separated = 0;
  for (std::size_t a = 0; a < nl.particle_count(); ++a)
    for (std::size_t k = nl.row_begin(a); k < nl.row_end(a); ++k) {
      if (!by_id.touching(k)) continue;
      ++restored;
      with_shear += by_id.shear(k).x != 0;
      for (std::size_t old = nl.previous_row_begin(a); old < nl.previous_row_end(a); ++old)
        if (nl.previous_j()[old] == nl.j()[k]) restored_separated += !pc.touching(old);
    }
  EXPECT_GT(restored, 100u) << "the case should carry many touching pairs";
  EXPECT_GT(with_shear, 100u);
  EXPECT_LT(restored, nl.pair_count()) << "and have pairs that do not touch";
  if (mode == HistoryMode::keep_until_rebuild) {
    EXPECT_GT(restored_separated, 0u) << "a separated pair's frozen shear, restored as it touches again";
  }
  EXPECT_EQ(saved_bytes(by_id, "by_id.bin"), saved_bytes(by_merge, "by_merge.bin"));
}

TEST(CarryHistories, MergingRowsMatchesCarryingByIdZeroOnSeparation) {
  expect_both_carries_agree(HistoryMode::zero_on_separation);
}

TEST(CarryHistories, MergingRowsMatchesCarryingByIdKeepUntilRebuild) {
  expect_both_carries_agree(HistoryMode::keep_until_rebuild);
}

}  // namespace
