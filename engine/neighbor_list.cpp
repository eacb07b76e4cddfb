#include "dilatant/engine/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "dilatant/engine/error.hpp"
#include "dilatant/kernels/minimum_image.hpp"
#include "dilatant/kernels/simd.hpp"

namespace dilatant {

void NeighborList::build(const ParticleStore& p, const Domain& domain, const CellGrid& grid, double skin,
                         Scheduler& s) {
  previous_j_.swap(j_);
  previous_row_start_.swap(row_start_);
  copy_in_cell_order(p, grid, s);
  find_partners(p, domain, grid, skin, s);
  join_rows(p.size(), s);
  transpose(p.size());
  keep_build_positions(p, s);
  skin_ = skin;
  ++builds_;
}

void NeighborList::copy_in_cell_order(const ParticleStore& p, const CellGrid& grid, Scheduler& s) {
  // In cell order, a cell's candidates are read contiguously, as whole SIMD batches;
  // the index and whether free are doubles (exact) so the whole test runs in one
  // lane type. Padded by a batch: lanes past a cell's end are masked off, but read.
  const std::size_t n = p.size();
  const std::vector<int64_t>& order = grid.cell_order();
  Scratch& w = scratch_;
  for (auto* v : {&w.x, &w.y, &w.z, &w.r, &w.key, &w.free}) {
    v->resize(n + simd::width);
    std::fill(v->begin() + static_cast<std::ptrdiff_t>(n), v->end(), 0.0);  // the padding is read
  }
  w.index.resize(n + 8);
  s.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t m = begin; m < end; ++m) {
      const auto b = static_cast<std::size_t>(order[m]);
      w.x[m] = p.x[b], w.y[m] = p.y[b], w.z[m] = p.z[b], w.r[m] = p.radius[b];
      w.index[m] = static_cast<int32_t>(b);
      w.key[m] = static_cast<double>(b);
      w.free[m] = p.is_free(b) ? 1.0 : 0.0;
    }
  });
}

void NeighborList::find_partners(const ParticleStore& p, const Domain& domain, const CellGrid& grid, double skin,
                                 Scheduler& s) {
  const std::size_t n = p.size();
  const std::size_t chunks = (n + chunk - 1) / chunk;
  std::vector<std::vector<int32_t>>& chunk_j = scratch_.rows;
  chunk_j.resize(chunks);
  std::vector<int64_t>& count = scratch_.count;
  count.resize(n + 1);  // every entry but the first is set below
  count[0] = 0;
  const MinimumImage box = domain.minimum_image();

  using simd::Batch;
  constexpr std::size_t width = simd::width;
  // Raw pointers: the compressed stores below may alias anything, so the vectors'
  // data pointers would be reloaded after every store.
  const double *bx = scratch_.x.data(), *by = scratch_.y.data(), *bz = scratch_.z.data(), *br = scratch_.r.data(),
               *bkey = scratch_.key.data(), *bfree = scratch_.free.data();
  const int32_t* bindex = scratch_.index.data();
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
      const auto ai = static_cast<int32_t>(a);
      for (const CellGrid::Run* run = grid.runs_begin(cell); run != grid.runs_end(cell); ++run) {
        // The run's leading cells whose particles all come before a hold no partner
        // (j > a). In a store sorted by cell, that is about half the stencil.
        int32_t c = run->first;
        while (c <= run->last && grid.largest_index(static_cast<std::size_t>(c)) <= ai) ++c;
        if (c > run->last) continue;
        const std::size_t start = grid.first_of(static_cast<std::size_t>(c));
        const std::size_t last = grid.first_of(static_cast<std::size_t>(run->last) + 1);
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
      // Found in cell order, which follows index order in a sorted store: for the
      // short rows of a granular packing, insertion sort is about linear.
      if (found > 32)
        std::sort(row, row + found);
      else
        for (std::size_t q = 1; q < found; ++q)
          for (std::size_t r = q; r > 0 && row[r] < row[r - 1]; --r) std::swap(row[r], row[r - 1]);
      out.insert(out.end(), row, row + found);
      count[a + 1] = static_cast<int64_t>(found);
    }
  });
}

void NeighborList::join_rows(std::size_t n, Scheduler& s) {
  const std::vector<int64_t>& count = scratch_.count;
  row_start_.assign(n + 1, 0);
  for (std::size_t a = 0; a < n; ++a) row_start_[a + 1] = row_start_[a] + count[a + 1];
  const std::size_t pairs = static_cast<std::size_t>(row_start_[n]);
  i_.resize(pairs);
  j_.resize(pairs);
  s.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
    const std::vector<int32_t>& src = scratch_.rows[begin / chunk];
    std::copy(src.begin(), src.end(), j_.begin() + row_start_[begin]);
    for (std::size_t a = begin; a < end; ++a)
      for (std::size_t k = row_begin(a); k < row_end(a); ++k) i_[k] = static_cast<int32_t>(a);
  });
}

void NeighborList::transpose(std::size_t n) {
  // For each particle, its pairs as j, in increasing pair order. One serial counting
  // pass and one filling pass in slot order, which leaves every column sorted:
  // integer atomics in parallel cost more here, even on one thread, and bounce cache
  // lines between threads.
  const std::size_t pairs = pair_count();
  column_start_.assign(n + 1, 0);
  for (std::size_t k = 0; k < pairs; ++k) ++column_start_[static_cast<std::size_t>(j_[k]) + 1];
  for (std::size_t a = 0; a < n; ++a) column_start_[a + 1] += column_start_[a];
  column_slots_.resize(pairs);
  column_of_slot_.resize(pairs);
  std::vector<int64_t> fill(column_start_.begin(), column_start_.end() - 1);
  for (std::size_t k = 0; k < pairs; ++k) {
    const int64_t m = fill[static_cast<std::size_t>(j_[k])]++;
    column_slots_[static_cast<std::size_t>(m)] = static_cast<int32_t>(k);
    column_of_slot_[k] = static_cast<int32_t>(m);
  }
}

void NeighborList::keep_build_positions(const ParticleStore& p, Scheduler& s) {
  const std::size_t n = p.size();
  x0_.resize(n), y0_.resize(n), z0_.resize(n);
  s.for_chunks(n, chunk, [&](std::size_t begin, std::size_t end) {
    for (std::size_t a = begin; a < end; ++a) x0_[a] = p.x[a], y0_[a] = p.y[a], z0_[a] = p.z[a];
  });
  block_bound_.assign((n + check_block - 1) / check_block, DisplacementBound{{0, 0, 0}, {0, 0, 0}, 0});
  near_ready_ = false;
}

void NeighborList::find_near_pairs(const ParticleStore& p) const {
  near_ready_ = true;
  near_.clear();
  local_usable_ = false;
  const std::size_t n = x0_.size(), blocks = block_bound_.size();
  int axis = -1;  // the bounded axis the sweep sorts by
  for (int a = 2; a >= 0; --a)
    if (!periodic_[static_cast<std::size_t>(a)]) axis = a;
  if (axis < 0 || n == 0) return;  // periodic on every axis: no distance to bound
  double rmax = 0;
  for (std::size_t k = 0; k < n; ++k) rmax = std::max(rmax, p.radius[k]);
  const double reach = 2 * rmax + skin_ + 2 * local_reach * skin_;
  // Each block's bounding box over the bounded axes (the periodic ones are left
  // unbounded: a distance there may wrap).
  const double* x0[3] = {x0_.data(), y0_.data(), z0_.data()};
  std::vector<std::array<double, 6>> box(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    std::array<double, 6>& q = box[b];
    for (int a = 0; a < 3; ++a) q[static_cast<std::size_t>(a)] = 1e308, q[static_cast<std::size_t>(a) + 3] = -1e308;
    for (std::size_t k = b * check_block; k < std::min(n, (b + 1) * check_block); ++k)
      for (std::size_t a = 0; a < 3; ++a) q[a] = std::min(q[a], x0[a][k]), q[a + 3] = std::max(q[a + 3], x0[a][k]);
  }
  std::vector<int32_t> order(blocks);
  for (std::size_t b = 0; b < blocks; ++b) order[b] = static_cast<int32_t>(b);
  const auto s_axis = static_cast<std::size_t>(axis);
  std::sort(order.begin(), order.end(), [&](int32_t u, int32_t v) {
    return box[static_cast<std::size_t>(u)][s_axis] < box[static_cast<std::size_t>(v)][s_axis] ||
           (box[static_cast<std::size_t>(u)][s_axis] == box[static_cast<std::size_t>(v)][s_axis] && u < v);
  });
  const std::size_t limit = near_pairs_per_block * blocks;
  for (std::size_t u = 0; u < blocks; ++u) {
    const std::array<double, 6>& A = box[static_cast<std::size_t>(order[u])];
    for (std::size_t v = u; v < blocks; ++v) {
      const std::array<double, 6>& B = box[static_cast<std::size_t>(order[v])];
      if (B[s_axis] - A[s_axis + 3] > reach) break;  // sorted by the low edge: the rest are further
      double gap_sq = 0;
      for (std::size_t a = 0; a < 3; ++a) {
        if (periodic_[a]) continue;
        const double gap = std::max({0.0, B[a] - A[a + 3], A[a] - B[a + 3]});
        gap_sq += gap * gap;
      }
      if (gap_sq > reach * reach) continue;
      if (near_.size() == limit) {  // not compact: condition (c) would cost more than it saves
        near_.clear();
        return;
      }
      near_.emplace_back(std::min(order[u], order[v]), std::max(order[u], order[v]));
    }
  }
  local_usable_ = true;
}

bool NeighborList::local_holds(const std::vector<DisplacementBound>& blocks, double margin) const {
  if (!local_usable_ || blocks.size() != block_bound_.size()) return false;
  const double cap = local_reach * skin_ * (1 - margin);
  // Written so that NaN fails.
  for (const DisplacementBound& b : blocks)
    if (!(b.length <= cap)) return false;
  const double skin_sq = skin_ * skin_ * (1 - margin);
  for (const auto& [u, v] : near_) {
    const DisplacementBound &A = blocks[static_cast<std::size_t>(u)], &B = blocks[static_cast<std::size_t>(v)];
    double range_sq = 0;
    for (int a = 0; a < 3; ++a) {
      const double range = std::max(A.hi[a], B.hi[a]) - std::min(A.lo[a], B.lo[a]);
      range_sq += range * range;
    }
    if (!(range_sq <= skin_sq)) return false;
  }
  return true;
}

void NeighborList::widen_block(std::size_t begin, const DisplacementBound& step) {
  const std::size_t k = begin / check_block;
  if (k >= block_bound_.size()) return;  // not built for these particles: needs_rebuild says so
  DisplacementBound& b = block_bound_[k];
  for (int a = 0; a < 3; ++a) b.lo[a] += step.lo[a], b.hi[a] += step.hi[a];
  b.length += step.length;  // NaN stays NaN until measured
}

void NeighborList::include_displacements(const ParticleStore& p, const std::vector<std::size_t>& indices) {
  if (x0_.size() != p.size()) return;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t n : indices) {
    const double d[3] = {p.x[n] - x0_[n], p.y[n] - y0_[n], p.z[n] - z0_[n]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    DisplacementBound& b = block_bound_[n / check_block];
    if (d2 != d2) {
      b = {{nan, nan, nan}, {nan, nan, nan}, nan};  // measured at the next check, which reports it
      continue;
    }
    for (int a = 0; a < 3; ++a) b.lo[a] = std::min(b.lo[a], d[a]), b.hi[a] = std::max(b.hi[a], d[a]);
    // The sqrt only where it can raise the bound (the margin covers the rounding of
    // length * length).
    if (d2 * (1 + 1e-11) > b.length * b.length) b.length = std::max(b.length, std::sqrt(d2) * (1 + 1e-12));
  }
}

bool NeighborList::both_fail(const Displacements& d, double margin) const {
  // Written so that NaN fails both: the rebuild's health check then reports it.
  const double skin_sq = skin_ * skin_;
  const bool half_skin_holds = d.length_sq <= 0.25 * skin_sq * (1 - margin);  // (a)
  double range_sq = 0;
  for (int a = 0; a < 3; ++a) {
    const double range = std::max(0.0, d.hi[a]) - std::min(0.0, d.lo[a]);
    range_sq += range * range;
  }
  const bool ranges_hold = rule_ != SkinRule::half_skin && range_sq <= skin_sq * (1 - margin);  // (b)
  return !(half_skin_holds || ranges_hold);
}

NeighborList::Displacements NeighborList::measure(const ParticleStore& p, std::size_t begin, std::size_t end) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Displacements m{{inf, inf, inf}, {-inf, -inf, -inf}, 0};
  bool nan = false;
  for (std::size_t n = begin; n < end; ++n) {
    const double d[3] = {p.x[n] - x0_[n], p.y[n] - y0_[n], p.z[n] - z0_[n]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    nan |= d2 != d2;
    m.length_sq = std::max(m.length_sq, d2);
    for (int a = 0; a < 3; ++a) m.lo[a] = std::min(m.lo[a], d[a]), m.hi[a] = std::max(m.hi[a], d[a]);
  }
  if (nan) {
    const double q = std::numeric_limits<double>::quiet_NaN();
    m = {{q, q, q}, {q, q, q}, q};
  }
  return m;
}

bool NeighborList::needs_rebuild(const ParticleStore& p, Scheduler& s) {
  if (x0_.size() != p.size()) return true;
  const std::size_t blocks = block_bound_.size();
  // The bounds, joined: 0 is in every range (condition (b)).
  Displacements joined{{0, 0, 0}, {0, 0, 0}, 0};
  double length = 0;
  bool nan = false;
  for (const DisplacementBound& b : block_bound_) {
    for (int a = 0; a < 3; ++a) {
      nan |= !(b.lo[a] == b.lo[a] && b.hi[a] == b.hi[a]);
      joined.lo[a] = std::min(joined.lo[a], b.lo[a]), joined.hi[a] = std::max(joined.hi[a], b.hi[a]);
    }
    nan |= b.length != b.length;
    length = std::max(length, b.length);
  }
  joined.length_sq = length * length;
  // Margin: the rounding of the sums above, so that the bounds never answer
  // differently from the measurement.
  if (!nan && !both_fail(joined, 1e-9)) return false;
  const bool local = rule_ == SkinRule::half_skin_or_ranges_or_local;
  if (local && !near_ready_) find_near_pairs(p);
  if (!nan && local && local_holds(block_bound_, 1e-9)) return false;

  // Undecided: measure every block, which also makes the bounds exact again.
  std::vector<Displacements> measured(blocks);
  const std::size_t n = p.size();
  s.for_chunks(blocks, 16, [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) {
      const Displacements m = measure(p, k * check_block, std::min(n, (k + 1) * check_block));
      measured[k] = m;
      block_bound_[k] = bound_of(m);
    }
  });
  return beyond_skin(measured);
}

bool NeighborList::beyond_skin(const ParticleStore& p) const {
  if (x0_.size() != p.size()) return true;
  if (rule_ == SkinRule::half_skin_or_ranges_or_local && !near_ready_) find_near_pairs(p);
  std::vector<Displacements> measured(block_bound_.size());
  for (std::size_t k = 0; k < measured.size(); ++k)
    measured[k] = measure(p, k * check_block, std::min(p.size(), (k + 1) * check_block));
  return beyond_skin(measured);
}

DisplacementBound NeighborList::bound_of(const Displacements& m) {
  return {{m.lo[0], m.lo[1], m.lo[2]}, {m.hi[0], m.hi[1], m.hi[2]}, std::sqrt(m.length_sq) * (1 + 1e-12)};
}

bool NeighborList::beyond_skin(const std::vector<Displacements>& measured) const {
  Displacements all{{0, 0, 0}, {0, 0, 0}, 0};  // 0 is in every range (condition (b))
  for (const Displacements& m : measured) {
    if (m.length_sq != m.length_sq) return true;
    for (int a = 0; a < 3; ++a) all.lo[a] = std::min(all.lo[a], m.lo[a]), all.hi[a] = std::max(all.hi[a], m.hi[a]);
    all.length_sq = std::max(all.length_sq, m.length_sq);
  }
  if (!both_fail(all, 0)) return false;
  if (rule_ != SkinRule::half_skin_or_ranges_or_local) return true;
  std::vector<DisplacementBound> bounds(measured.size());
  for (std::size_t k = 0; k < measured.size(); ++k) bounds[k] = bound_of(measured[k]);
  return !local_holds(bounds, 0);
}

}  // namespace dilatant

namespace dilatant {

void NeighborList::save(BinaryWriter& w) const {
  w.array(i_), w.array(j_), w.array(row_start_);
  w.array(column_start_), w.array(column_slots_), w.array(column_of_slot_);
  w.array(x0_), w.array(y0_), w.array(z0_);
  w.value(skin_), w.value(builds_);
}

namespace {
// Offsets of `rows` rows into `slots` slots: rows + 1 of them, from 0 to slots, never decreasing.
bool offsets_consistent(const std::vector<int64_t>& start, std::size_t rows, std::size_t slots) {
  if (start.size() != rows + 1 || start.front() != 0 || static_cast<uint64_t>(start.back()) != slots) return false;
  for (std::size_t n = 0; n < rows; ++n)
    if (start[n] > start[n + 1]) return false;
  return true;
}
template <class V> bool indices_below(const V& v, std::size_t bound) {
  for (auto x : v)
    if (x < 0 || static_cast<std::size_t>(x) >= bound) return false;
  return true;
}
}  // namespace

void NeighborList::load(BinaryReader& r, std::size_t particles) {
  r.array(i_), r.array(j_), r.array(row_start_);
  r.array(column_start_), r.array(column_slots_), r.array(column_of_slot_);
  r.array(x0_), r.array(y0_), r.array(z0_);
  r.value(skin_), r.value(builds_);
  const std::size_t slots = i_.size();
  bool consistent = j_.size() == slots && column_slots_.size() == slots && column_of_slot_.size() == slots &&
                    x0_.size() == particles && y0_.size() == particles && z0_.size() == particles &&
                    offsets_consistent(row_start_, particles, slots) &&
                    offsets_consistent(column_start_, particles, slots) && indices_below(i_, particles) &&
                    indices_below(j_, particles) && indices_below(column_slots_, slots) &&
                    indices_below(column_of_slot_, slots) && std::isfinite(skin_) && skin_ >= 0;
  for (std::size_t n = 0; consistent && n < particles; ++n)
    for (int64_t k = row_start_[n]; consistent && k < row_start_[n + 1]; ++k)
      consistent = static_cast<std::size_t>(i_[static_cast<std::size_t>(k)]) == n;
  if (!consistent) throw SimulationError(r.source() + ": corrupt checkpoint (the neighbour list is inconsistent)");
  // Not stored: unknown until measured, so the first check measures.
  constexpr double inf = std::numeric_limits<double>::infinity();
  block_bound_.assign((x0_.size() + check_block - 1) / check_block,
                      DisplacementBound{{-inf, -inf, -inf}, {inf, inf, inf}, inf});
  near_ready_ = false;
}

}  // namespace dilatant
