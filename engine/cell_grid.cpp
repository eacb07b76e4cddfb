#include "dilatant/engine/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "dilatant/engine/aligned_vector.hpp"

namespace dilatant {

void CellGrid::bin(const ParticleStore& p, const Domain& domain, double min_cell) {
  Scheduler serial(1);
  bin(p, domain, min_cell, serial);
}

void CellGrid::bin(const ParticleStore& p, const Domain& domain, double min_cell, Scheduler& s) {
  const std::size_t n = p.size();
  std::array<double, 3>& lo = lo_;
  std::array<double, 3>& width = width_;
  const std::array<int, 3> old_dims = dims_;
  const std::array<bool, 3> old_periodic = periodic_;
  for (int a = 0; a < 3; ++a) {
    const double l = domain.length(a);
    dims_[a] = std::max(1, static_cast<int>(std::floor(l / min_cell)));
    width[a] = l / dims_[a];
    lo[a] = domain.lo_of(a);
    periodic_[a] = domain.periodic[a];
  }
  if (dims_ != old_dims || periodic_ != old_periodic) tabulate_runs();
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  particle_cell_.resize(n);
  const double* coord[3] = {p.x.data(), p.y.data(), p.z.data()};
  s.for_chunks(n, 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      std::size_t c = 0;
      for (int a = 2; a >= 0; --a) {
        // Bounded axes clamp: a particle slightly outside still finds its neighbours.
        // Periodic axes wrap a particle that drifted beyond the box since it was last
        // wrapped (a list built from such positions, as in tests, is still complete);
        // the one at hi exactly (rounding) stays in the last cell, as when clamped.
        const double t = (coord[a][i] - lo[a]) / width[a];
        const int d = dims_[a];
        int k = static_cast<int>(std::floor(t));
        k = periodic_[a] && (t < 0 || t > d) ? ((k % d) + d) % d : std::clamp(k, 0, d - 1);
        c = c * static_cast<std::size_t>(dims_[a]) + static_cast<std::size_t>(k);
      }
      particle_cell_[i] = c;  // x fastest
    }
  });
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[particle_cell_[i] + 1];
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[particle_cell_[i]]++] = static_cast<int64_t>(i);
  largest_index_.resize(cells);
  for (std::size_t c = 0; c < cells; ++c)  // a cell lists its particles in increasing order
    largest_index_[c] = cell_start_[c + 1] > cell_start_[c] ? static_cast<int32_t>(sorted_[cell_start_[c + 1] - 1]) : -1;
}

void CellGrid::tabulate_runs() {
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  run_start_.assign(cells + 1, 0);
  runs_.clear();
  runs_.reserve(9 * cells);
  std::array<std::size_t, 27> list{};
  for (std::size_t c = 0; c < cells; ++c) {
    const int n = neighbor_cells(c, list);
    for (int k = 0; k < n; ++k) {
      const auto cell = static_cast<int32_t>(list[static_cast<std::size_t>(k)]);
      if (k > 0 && cell == runs_.back().last + 1)
        runs_.back().last = cell;
      else
        runs_.push_back({cell, cell});
    }
    run_start_[c + 1] = static_cast<uint32_t>(runs_.size());
  }
}

int CellGrid::neighbor_cells(std::size_t c, std::array<std::size_t, 27>& out) const {
  const int cx = static_cast<int>(c % static_cast<std::size_t>(dims_[0]));
  const int cy = static_cast<int>((c / static_cast<std::size_t>(dims_[0])) % static_cast<std::size_t>(dims_[1]));
  const int cz = static_cast<int>(c / (static_cast<std::size_t>(dims_[0]) * dims_[1]));
  const int centre[3] = {cx, cy, cz};
  int count = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int off[3] = {dx, dy, dz};
        int k[3];
        bool inside = true;
        for (int a = 0; a < 3; ++a) {
          k[a] = centre[a] + off[a];
          if (k[a] < 0 || k[a] >= dims_[a]) {
            if (!periodic_[a]) inside = false;
            k[a] = (k[a] + dims_[a]) % dims_[a];
          }
        }
        if (!inside) continue;
        const std::size_t n = (static_cast<std::size_t>(k[2]) * dims_[1] + k[1]) * dims_[0] + k[0];
        // Periodic axes with fewer than 3 cells map two offsets to one cell.
        if (std::find(out.begin(), out.begin() + count, n) == out.begin() + count) out[count++] = n;
      }
  std::sort(out.begin(), out.begin() + count);
  return count;
}

}  // namespace dilatant
