#include "dilatant/analysis/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dilatant::analysis {

CellList::CellList(const std::vector<Eigen::Vector3d>& points, const PeriodicBox& box, double search_radius)
    : points_(&points), box_(box), radius_(search_radius) {
  if (!(search_radius > 0.0)) throw std::invalid_argument("cell list: search radius must be positive");
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    double lo = 0.0, extent = 0.0;
    if (box.is_periodic(a)) {
      lo = box.lo[a];
      extent = box.length[a];
    } else if (!points.empty()) {
      double hi = points.front()[a];
      lo = hi;
      for (const Eigen::Vector3d& p : points) {
        lo = std::min(lo, p[a]);
        hi = std::max(hi, p[a]);
      }
      extent = hi - lo;
    }
    // Cap the cell count so a few far-flung points cannot blow up memory.
    const double cells = std::min(std::floor(extent / search_radius), 4096.0);
    count_[ua] = std::max(1, static_cast<int>(cells));
    origin_[a] = lo;
    width_[a] = extent > 0.0 ? extent / count_[ua] : 1.0;
    if (box.is_periodic(a)) {
      all_cells_[ua] = count_[ua] < 3;
      image_reach_[ua] = all_cells_[ua] ? static_cast<int>(std::ceil(search_radius / extent)) : 0;
    }
  }
  const std::size_t cell_count = static_cast<std::size_t>(count_[0]) * count_[1] * count_[2];
  std::vector<std::uint32_t> cell_of(points.size());
  cell_start_.assign(cell_count + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = box.wrap(points[i]);
    const int cx = cell_coordinate(p[0], 0), cy = cell_coordinate(p[1], 1), cz = cell_coordinate(p[2], 2);
    cell_of[i] = static_cast<std::uint32_t>((cz * count_[1] + cy) * count_[0] + cx);
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
  // Counting sort, stable: items of a cell stay in increasing index order.
  items_.resize(points.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) items_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

int CellList::cell_coordinate(double x, int axis) const {
  const auto ua = static_cast<std::size_t>(axis);
  const int i = static_cast<int>(std::floor((x - origin_[axis]) / width_[axis]));
  return std::clamp(i, 0, count_[ua] - 1);
}

int CellList::wrap_coordinate(int i, int axis) const {
  const int n = count_[static_cast<std::size_t>(axis)];
  return ((i % n) + n) % n;
}

CellList::AxisRange CellList::range_on_axis(const Eigen::Vector3d& probe, int axis) const {
  const auto ua = static_cast<std::size_t>(axis);
  if (all_cells_[ua]) return {0, count_[ua] - 1};
  if (box_.is_periodic(axis)) {
    const int centre = cell_coordinate(box_.wrap(probe)[axis], axis);
    return {centre - 1, centre + 1};
  }
  // Non-periodic: a probe outside the points' extent is clamped to the edge cells; points
  // in range are still within one cell of the clamped coordinate.
  const int centre = cell_coordinate(probe[axis], axis);
  return {std::max(0, centre - 1), std::min(count_[ua] - 1, centre + 1)};
}

}  // namespace dilatant::analysis
