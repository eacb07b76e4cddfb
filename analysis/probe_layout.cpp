#include "dilatant/analysis/probe_layout.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace dilatant::analysis {

namespace {

std::string metres(double z) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g m", z);
  return text;
}

double evenly(double lo, double hi, std::size_t k, std::size_t n) {
  return n <= 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(n - 1);
}

}  // namespace

ProbeLayout layered_layout(const PeriodicBox& box, double z_min, double z_max, const LayeredOptions& o) {
  if (o.positions == 0 || o.points_x < 1 || o.points_y < 1) throw std::invalid_argument("layered layout: empty");
  if (!(z_max >= z_min)) {
    throw std::invalid_argument("layered layout: z_max (" + std::to_string(z_max) + " m) is below z_min (" +
                                std::to_string(z_min) + " m): give a z range whose z_min <= z_max");
  }
  ProbeLayout layout;
  layout.name = "layered";
  layout.position_count = o.positions;
  layout.points_per_position = static_cast<std::size_t>(o.points_x * o.points_y);
  for (std::size_t p = 0; p < o.positions; ++p) {
    const double z = evenly(z_min, z_max, p, o.positions);
    for (int j = 0; j < o.points_y; ++j) {
      for (int i = 0; i < o.points_x; ++i) {
        const double x = box.lo[0] + box.length[0] * (i + 0.5) / o.points_x;
        const double y = box.lo[1] + box.length[1] * (j + 0.5) / o.points_y;
        layout.points.emplace_back(x, y, z);
        layout.position_of_point.push_back(p);
      }
    }
  }
  return layout;
}

ProbeLayout hopper_layout(const PeriodicBox& box, const HopperOptions& o) {
  if (o.positions == 0 || o.points_y < 1) throw std::invalid_argument("hopper layout: empty");
  ProbeLayout layout;
  layout.name = "hopper";
  layout.position_count = o.positions;
  layout.points_per_position = static_cast<std::size_t>(o.points_y);
  for (std::size_t p = 0; p < o.positions; ++p) {
    const double z = o.outlet_z + evenly(o.z_from, o.z_to, p, o.positions);
    for (int j = 0; j < o.points_y; ++j) {
      layout.points.emplace_back(o.x_axis, box.lo[1] + box.length[1] * (j + 0.5) / o.points_y, z);
      layout.position_of_point.push_back(p);
    }
  }
  return layout;
}

void FreeExtent::include(const io::Frame& frame) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < frame.id.size(); ++i) {
    if (frame.group[i] != io::group_free) continue;
    lo = std::min(lo, frame.position[i][2]);
    hi = std::max(hi, frame.position[i][2]);
    max_radius = std::max(max_radius, frame.radius[i]);
  }
  z_lo = std::max(z_lo, lo);
  z_hi = std::min(z_hi, hi);
}

std::pair<double, double> layered_z_range(const FreeExtent& walls, double cutoff, const LayeredOptions& o) {
  const double margin = cutoff + o.wall_clearance_radii * walls.max_radius;
  const double z_min = o.z_min.value_or(walls.z_lo + margin), z_max = o.z_max.value_or(walls.z_hi - margin);
  if (!(z_max >= z_min) && !(o.z_min && o.z_max)) {
    // Names the options that fix it: the user did not choose the range, the cutoff made it.
    throw std::invalid_argument("layered layout: the free particles span z = " + metres(walls.z_lo) + " .. " +
                                metres(walls.z_hi) + " and the probes stay " + metres(margin) + " (cutoff " +
                                metres(cutoff) + " + wall clearance) inside each end: the cell is too thin for this cutoff "
                                "(lower --cutoff-diameters or --cutoff, or give --z-range)");
  }
  return {z_min, z_max};
}

}  // namespace dilatant::analysis
