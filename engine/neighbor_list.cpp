#include "dilatant/engine/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dilatant/kernels/simd.hpp"

namespace dilatant {

void NeighborList::build(const ParticleStore& p, const Domain& domain, const CellGrid& grid, double skin,
                         Scheduler& s) {
  previous_j.swap(j);
  previous_row_start.swap(row_start);
  const std::size_t n = p.size();
  const std::size_t chunks = (n + chunk - 1) / chunk;
  std::vector<std::vector<int32_t>>& chunk_j = scratch_.rows;
  chunk_j.resize(chunks);
  std::vector<int64_t>& count = scratch_.count;
  count.resize(n + 1);  // every entry but the first is set below
  count[0] = 0;
  const MinimumImage box = domain.minimum_image();

  // The particles in cell order, so that a cell's candidates are read contiguously,
  // as whole SIMD batches; the index and whether free are doubles (exact) so the
  // whole test runs in one lane type. Padded by a batch: lanes past a cell's end
  // are masked off, but read.
  using simd::Batch;
  constexpr std::size_t width = simd::width;
  const std::vector<int64_t>& order = grid.cell_order();
  Scratch& w = scratch_;
  for (auto* v : {&w.x, &w.y, &w.z, &w.r, &w.key, &w.free}) {
    v->resize(n + width);
    std::fill(v->begin() + static_cast<std::ptrdiff_t>(n), v->end(), 0.0);  // the padding is read
  }
  w.index.resize(n + 8);
  AlignedVector<double>&bx = w.x, &by = w.y, &bz = w.z, &br = w.r, &bkey = w.key, &bfree = w.free;
  AlignedVector<int32_t>& bindex = w.index;
  s.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t m = begin; m < end; ++m) {
      const auto b = static_cast<std::size_t>(order[m]);
      bx[m] = p.x[b], by[m] = p.y[b], bz[m] = p.z[b], br[m] = p.radius[b];
      bindex[m] = static_cast<int32_t>(b);
      bkey[m] = static_cast<double>(b);
      bfree[m] = p.is_free(b) ? 1.0 : 0.0;
    }
  });
  alignas(64) double lane_of[width];
  for (std::size_t l = 0; l < width; ++l) lane_of[l] = static_cast<double>(l);
  const Batch lane = Batch::load_aligned(lane_of);

  // A row has at most 27 cells' worth of candidates.
  std::size_t fullest = 0;
  for (std::size_t c = 0; c < grid.cell_count(); ++c) fullest = std::max(fullest, grid.particles_in(c));
  s.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
    std::vector<int32_t>& out = chunk_j[begin / chunk];
    out.clear();
    std::vector<int32_t> row_buffer(27 * fullest + 8);  // compress_store8 writes 8
    for (std::size_t a = begin; a < end; ++a) {
      const std::size_t cell = grid.cell_of_particle(a);
      int32_t* row = row_buffer.data();
      std::size_t found = 0;
      const Batch xa(p.x[a]), ya(p.y[a]), za(p.z[a]), ra(p.radius[a]), skin_b(skin), self(static_cast<double>(a));
      const Batch a_free(p.is_free(a) ? 1.0 : 0.0), zero(0.0);
      const Batch lx(box.length[0]), ly(box.length[1]), lz(box.length[2]);
      const Batch ix(box.inverse[0]), iy(box.inverse[1]), iz(box.inverse[2]);
      // Adjacent cells with consecutive indices (x neighbours) hold one contiguous run
      // of candidates: 9 runs instead of 27 cells, and fuller batches.
      const int32_t* cells_end = grid.neighbours_end(cell);
      for (const int32_t* c = grid.neighbours_begin(cell); c != cells_end;) {
        const int32_t* run_end = c + 1;
        while (run_end != cells_end && *run_end == run_end[-1] + 1) ++run_end;
        const std::size_t last = grid.first_of(static_cast<std::size_t>(run_end[-1]) + 1);
        // The run's leading cells whose particles all come before a hold no partner
        // (j > a): a cell lists its particles in increasing index order, so its last
        // is its largest. In a store sorted by cell, that is about half the stencil.
        while (c != run_end && (grid.particles_in(static_cast<std::size_t>(*c)) == 0 ||
                                bindex[grid.first_of(static_cast<std::size_t>(*c) + 1) - 1] <= static_cast<int32_t>(a)))
          ++c;
        const std::size_t start = c == run_end ? last : grid.first_of(static_cast<std::size_t>(*c));
        c = run_end;
        for (std::size_t m = start; m < last; m += width) {
          Batch dx = xa - Batch::load_unaligned(&bx[m]);
          Batch dy = ya - Batch::load_unaligned(&by[m]);
          Batch dz = za - Batch::load_unaligned(&bz[m]);
          dx = dx - lx * simd::nearest(dx * ix);
          dy = dy - ly * simd::nearest(dy * iy);
          dz = dz - lz * simd::nearest(dz * iz);
          const Batch cut = (ra + Batch::load_unaligned(&br[m])) + skin_b;
          const auto keep = (lane < Batch(static_cast<double>(last - m))) & (Batch::load_unaligned(&bkey[m]) > self) &
                            ((a_free + Batch::load_unaligned(&bfree[m])) > zero) &
                            (dx * dx + dy * dy + dz * dz <= cut * cut);
          found += simd::compress_store8(row + found, &bindex[m], simd::Lanes<Batch>::bits(keep));
        }
      }
      // Rows sorted by j: a canonical order that does not depend on the cell layout.
      std::sort(row, row + found);
      out.insert(out.end(), row, row + found);
      count[a + 1] = static_cast<int64_t>(found);
    }
  });

  row_start.assign(n + 1, 0);
  for (std::size_t a = 0; a < n; ++a) row_start[a + 1] = row_start[a] + count[a + 1];
  const std::size_t pairs = static_cast<std::size_t>(row_start[n]);
  i.resize(pairs);
  j.resize(pairs);
  s.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
    const std::vector<int32_t>& src = chunk_j[begin / chunk];
    std::size_t k = static_cast<std::size_t>(row_start[begin]);
    std::copy(src.begin(), src.end(), j.begin() + static_cast<std::ptrdiff_t>(k));
    for (std::size_t a = begin; a < end; ++a)
      for (int64_t m = row_start[a]; m < row_start[a + 1]; ++m) i[static_cast<std::size_t>(m)] = static_cast<int32_t>(a);
  });

  // Transpose: for each particle, its pairs as j, in increasing pair order. One
  // serial counting pass and one filling pass in slot order, which leaves every
  // column sorted: integer atomics in parallel cost more here, even on one thread,
  // and bounce cache lines between threads.
  column_start.assign(n + 1, 0);
  for (std::size_t k = 0; k < pairs; ++k) ++column_start[static_cast<std::size_t>(j[k]) + 1];
  for (std::size_t a = 0; a < n; ++a) column_start[a + 1] += column_start[a];
  column_slots.resize(pairs);
  column_of_slot.resize(pairs);
  std::vector<int64_t> fill(column_start.begin(), column_start.end() - 1);
  for (std::size_t k = 0; k < pairs; ++k) {
    const int64_t m = fill[static_cast<std::size_t>(j[k])]++;
    column_slots[static_cast<std::size_t>(m)] = static_cast<int32_t>(k);
    column_of_slot[k] = static_cast<int32_t>(m);
  }

  // Tasks of whole rows, cut where the running slot count passes t * pairs / tasks.
  const std::size_t tasks =
      std::max<std::size_t>(1, (pairs + task_slots * task_multiple - 1) / (task_slots * task_multiple)) * task_multiple;
  // At most `tasks` of them: the particles after the last pair (often a kinematic
  // wall's, which have no pairs among themselves) join the last task rather than make
  // a task without pairs, which would leave one thread of two a task short.
  task_start.assign(1, 0);
  for (std::size_t a = 0; a < n && task_start.size() < tasks; ++a) {
    const auto cut = static_cast<int64_t>(pairs * task_start.size() / tasks);
    if (row_start[a + 1] >= cut && row_start[a + 1] > row_start[task_start.back()] && a + 1 < n)
      task_start.push_back(a + 1);
  }
  task_start.push_back(n);

  // Columns are in slot order, i.e. by increasing i: the pairs whose i lies in an
  // earlier task than n come first.
  column_remote_end.resize(n);
  s.for_chunks(task_start.size() - 1, 1, [&](std::size_t t, std::size_t) {
    const int64_t first_slot = row_start[task_start[t]];
    for (std::size_t a = task_start[t]; a < task_start[t + 1]; ++a) {
      int64_t m = column_start[a];
      while (m < column_start[a + 1] && column_slots[static_cast<std::size_t>(m)] < first_slot) ++m;
      column_remote_end[a] = m;
    }
  });

  mark_shared_blocks(s);

  x0_.resize(n), y0_.resize(n), z0_.resize(n);
  s.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t a = begin; a < end; ++a) x0_[a] = p.x[a], y0_[a] = p.y[a], z0_[a] = p.z[a];
  });
  block_bound_.assign((n + check_block - 1) / check_block, 0.0);
  skin_ = skin;
  ++builds_;
}

void NeighborList::mark_shared_blocks(Scheduler& s) {
  const std::size_t n = column_remote_end.size();
  const std::size_t blocks = (n + check_block - 1) / check_block;
  const std::size_t tasks = task_start.size() - 1;
  auto task_of = [&](std::size_t a) {
    return static_cast<int32_t>(std::upper_bound(task_start.begin(), task_start.end(), a) - task_start.begin() - 1);
  };
  // Per block, the tasks that read it, ascending: the tasks of its particles, and
  // the tasks of the i of each pair where one of them is a remote j.
  std::vector<std::vector<int32_t>> readers(blocks);
  s.for_chunks(blocks, 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) {
      const std::size_t first = b * check_block, last = std::min(n, first + check_block);
      std::vector<int32_t>& r = readers[b];
      r.clear();
      for (auto t = static_cast<std::size_t>(task_of(first)); t < tasks && task_start[t] < last; ++t)
        r.push_back(static_cast<int32_t>(t));  // more than one if it straddles tasks
      for (std::size_t a = first; a < last; ++a)
        for (int64_t m = column_start[a]; m < column_remote_end[a]; ++m) {
          const auto slot = static_cast<std::size_t>(column_slots[static_cast<std::size_t>(m)]);
          r.push_back(task_of(static_cast<std::size_t>(i[slot])));
        }
      std::sort(r.begin(), r.end());
      r.erase(std::unique(r.begin(), r.end()), r.end());
    }
  });
  block_shared.assign(blocks, 0);
  shared_blocks.clear();
  shared_readers.clear();
  task_shared_start.assign(tasks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    if (readers[b].size() < 2) continue;
    block_shared[b] = 1;
    shared_blocks.push_back(b);
    shared_readers.push_back(static_cast<int32_t>(readers[b].size()));
    for (int32_t t : readers[b]) ++task_shared_start[static_cast<std::size_t>(t) + 1];
  }
  for (std::size_t t = 0; t < tasks; ++t) task_shared_start[t + 1] += task_shared_start[t];
  task_shared.resize(task_shared_start[tasks]);
  std::vector<std::size_t> fill(task_shared_start.begin(), task_shared_start.end() - 1);
  for (std::size_t q = 0; q < shared_blocks.size(); ++q)
    for (int32_t t : readers[shared_blocks[q]])
      task_shared[fill[static_cast<std::size_t>(t)]++] = static_cast<int32_t>(q);
}

bool NeighborList::moved_in_block(const ParticleStore& p, std::size_t begin, std::size_t end, double step) {
  if (x0_.size() != p.size()) return true;
  double& bound = block_bound_[begin / check_block];
  // NaN in `step` goes on to the measurement, which reports it as moved.
  const double grown = bound + step;
  const double half_skin = 0.5 * skin_;
  if (grown < half_skin * (1 - 1e-9)) {  // margin: the measurement's own rounding
    bound = grown;
    return false;
  }
  const double d2 = largest_displacement_sq(p, begin, end);
  bound = std::sqrt(d2) * (1 + 1e-12);  // NaN stays NaN: measured again next step
  return !(d2 <= 0.25 * skin_ * skin_);
}

bool NeighborList::moved_beyond_half_skin(const ParticleStore& p, std::size_t begin, std::size_t end) const {
  if (x0_.size() != p.size()) return true;
  // Written so that NaN also triggers a rebuild, where the health check reports it.
  return !(largest_displacement_sq(p, begin, end) <= 0.25 * skin_ * skin_);  // (skin/2)^2
}

bool NeighborList::moved_after_block_check(const ParticleStore& p, const std::vector<std::size_t>& indices) {
  if (x0_.size() != p.size()) return true;
  bool moved = false;
  for (std::size_t a : indices) {
    const double dx = p.x[a] - x0_[a], dy = p.y[a] - y0_[a], dz = p.z[a] - z0_[a];
    const double d2 = dx * dx + dy * dy + dz * dz;
    moved |= !(d2 <= 0.25 * skin_ * skin_);  // NaN: moved
    double& bound = block_bound_[a / check_block];
    bound = std::max(bound, std::sqrt(d2) * (1 + 1e-12));  // NaN leaves it: moved is set
  }
  return moved;
}

double NeighborList::largest_displacement_sq(const ParticleStore& p, std::size_t begin, std::size_t end) const {
  double largest = 0;
  bool nan = false;
  for (std::size_t a = begin; a < end; ++a) {
    const double dx = p.x[a] - x0_[a], dy = p.y[a] - y0_[a], dz = p.z[a] - z0_[a];
    const double d2 = dx * dx + dy * dy + dz * dz;
    nan |= d2 != d2;
    largest = std::max(largest, d2);
  }
  return nan ? std::numeric_limits<double>::quiet_NaN() : largest;
}

}  // namespace dilatant

namespace dilatant {

void NeighborList::save(BinaryWriter& w) const {
  w.array(i), w.array(j), w.array(row_start), w.array(column_start), w.array(column_slots), w.array(column_of_slot), w.array(column_remote_end), w.array(task_start);
  w.array(x0_), w.array(y0_), w.array(z0_);
  w.value(skin_), w.value(builds_);
}

void NeighborList::load(BinaryReader& r) {
  r.array(i), r.array(j), r.array(row_start), r.array(column_start), r.array(column_slots), r.array(column_of_slot), r.array(column_remote_end), r.array(task_start);
  r.array(x0_), r.array(y0_), r.array(z0_);
  r.value(skin_), r.value(builds_);
  Scheduler serial(1);
  mark_shared_blocks(serial);
  // Not stored: unknown until measured, so the first check of each block measures.
  block_bound_.assign((x0_.size() + check_block - 1) / check_block, std::numeric_limits<double>::infinity());
}

}  // namespace dilatant
