#pragma once
// Where the fields are measured (docs/study.md "Measurement"): probe points grouped into
// positions; each position's value is the average over its points.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/io/frame.hpp"

namespace dilatant::analysis {

struct ProbeLayout {
  std::string name;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::size_t> position_of_point;
  std::size_t position_count = 0;
  std::size_t points_per_position = 0;
};

// Shear cells and chute: `positions` layers from z_min to z_max (inclusive), each a
// points_x x points_y grid at cell centres of the x-y extent of the box.
struct LayeredOptions {
  std::size_t positions = 30;
  int points_x = 4;
  int points_y = 4;
  std::optional<double> z_min;  // m; default from the walls, see layered_z_range
  std::optional<double> z_max;
  double wall_clearance_radii = 1.5;  // kernel edge kept this many r_max from the walls
};

// Hopper: `positions` heights on the line x = x_axis from outlet_z + z_from to
// outlet_z + z_to, each averaging points_y points evenly over the periodic y width.
struct HopperOptions {
  std::size_t positions = 30;
  int points_y = 4;
  double x_axis = 0.0;
  double outlet_z = 0.0;
  double z_from = 1.2e-3;
  double z_to = 15e-3;
};

ProbeLayout layered_layout(const PeriodicBox& box, double z_min, double z_max, const LayeredOptions& options);
ProbeLayout hopper_layout(const PeriodicBox& box, const HopperOptions& options);

// The z extent of the free particles (group 0) that every frame of a window shares, and
// their largest radius: the walls, when they are not given explicitly.
struct FreeExtent {
  double z_lo = -1e300;  // highest lowest free-particle centre over the frames
  double z_hi = 1e300;   // lowest highest one
  double max_radius = 0.0;
  void include(const io::Frame& frame);
};

// z range keeping the kernel's edge wall_clearance_radii * r_max inside the walls.
std::pair<double, double> layered_z_range(const FreeExtent& walls, double cutoff, const LayeredOptions& options);

}  // namespace dilatant::analysis
