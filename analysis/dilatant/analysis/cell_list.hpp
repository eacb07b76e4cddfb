#pragma once
// Uniform cell grid over points (particles, or contact-branch midpoints) for finding
// everything within a search radius of a probe. Items of a cell are kept in index
// order, so the visiting order -- and every sum built from it -- is deterministic.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dilatant/analysis/periodic_box.hpp"

namespace dilatant::analysis {

class CellList {
 public:
  // Cells are at least `search_radius` wide, so a probe's items lie in the 3x3x3 block
  // of cells around it. Non-periodic axes span the points' extent.
  CellList(const std::vector<Eigen::Vector3d>& points, const PeriodicBox& box, double search_radius);

  // Calls visit(index, u) for every point within the search radius of `probe`, where
  // u = probe - point (periodic images included, one call per image in range).
  template <class Visit>
  void for_each_near(const Eigen::Vector3d& probe, Visit&& visit) const;

  double search_radius() const { return radius_; }

 private:
  struct AxisRange {
    int first;
    int last;  // inclusive; may run past the grid on periodic axes (wrapped on use)
  };
  AxisRange range_on_axis(const Eigen::Vector3d& probe, int axis) const;
  int cell_coordinate(double x, int axis) const;
  int wrap_coordinate(int i, int axis) const;

  const std::vector<Eigen::Vector3d>* points_;
  PeriodicBox box_;
  double radius_;
  Eigen::Vector3d origin_;
  Eigen::Vector3d width_;
  std::array<int, 3> count_{1, 1, 1};
  std::array<bool, 3> all_cells_{false, false, false};  // periodic axis with < 3 cells
  std::array<int, 3> image_reach_{0, 0, 0};             // periodic images to try per side
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> items_;
};

template <class Visit>
void CellList::for_each_near(const Eigen::Vector3d& probe, Visit&& visit) const {
  const double r2 = radius_ * radius_;
  const AxisRange rx = range_on_axis(probe, 0), ry = range_on_axis(probe, 1), rz = range_on_axis(probe, 2);
  const std::vector<Eigen::Vector3d>& points = *points_;
  for (int iz = rz.first; iz <= rz.last; ++iz) {
    const int cz = wrap_coordinate(iz, 2);
    for (int iy = ry.first; iy <= ry.last; ++iy) {
      const int cy = wrap_coordinate(iy, 1);
      for (int ix = rx.first; ix <= rx.last; ++ix) {
        const int cx = wrap_coordinate(ix, 0);
        const std::size_t cell = static_cast<std::size_t>((cz * count_[1] + cy) * count_[0] + cx);
        for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const std::uint32_t index = items_[k];
          const Eigen::Vector3d u = box_.minimum_image(probe - points[index]);
          if (image_reach_[0] == 0 && image_reach_[1] == 0 && image_reach_[2] == 0) {
            if (u.squaredNorm() < r2) visit(index, u);
            continue;
          }
          // Box shorter than ~3 search radii: several images of a point can be in range.
          for (int kz = -image_reach_[2]; kz <= image_reach_[2]; ++kz) {
            for (int ky = -image_reach_[1]; ky <= image_reach_[1]; ++ky) {
              for (int kx = -image_reach_[0]; kx <= image_reach_[0]; ++kx) {
                const Eigen::Vector3d image =
                    u + Eigen::Vector3d(kx * box_.length[0], ky * box_.length[1], kz * box_.length[2]);
                if (image.squaredNorm() < r2) visit(index, image);
              }
            }
          }
        }
      }
    }
  }
}

}  // namespace dilatant::analysis
