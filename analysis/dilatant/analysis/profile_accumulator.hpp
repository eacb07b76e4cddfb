#pragma once
// Averages the linear fields over each position's points and over frames; the profile's
// means are derived from the averaged fields, its standard errors from the scatter of
// the per-frame derived values (std / sqrt(frames); frames treated as independent).
#include <vector>

#include "dilatant/analysis/point_fields.hpp"
#include "dilatant/analysis/probe_layout.hpp"
#include "dilatant/analysis/profile.hpp"

namespace dilatant::analysis {

class ProfileAccumulator {
 public:
  ProfileAccumulator(const ProbeLayout& layout, double particle_density);

  // point_fields[k] belongs to layout.points[k].
  void add_frame(const std::vector<PointFields>& point_fields);

  // Fills coordinate, mean, standard_error and frames; the caller sets the labels.
  Profile finish() const;

 private:
  const ProbeLayout& layout_;
  double particle_density_;
  std::vector<PointFields> sum_;                      // per position, over frames
  std::vector<std::vector<std::vector<double>>> per_frame_;  // [frame][column][position]
};

}  // namespace dilatant::analysis
