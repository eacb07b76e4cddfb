#include "dilatant/analysis/profile_accumulator.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "dilatant/analysis/derived_fields.hpp"

namespace dilatant::analysis {

namespace {

std::vector<std::vector<double>> tabulate(const std::vector<PointFields>& positions, double particle_density) {
  const auto& columns = profile_columns();
  std::vector<std::vector<double>> table(columns.size(), std::vector<double>(positions.size()));
  for (std::size_t p = 0; p < positions.size(); ++p) {
    const DerivedFields d = derive(positions[p], particle_density);
    for (std::size_t c = 0; c < columns.size(); ++c) table[c][p] = columns[c].value(d);
  }
  return table;
}

}  // namespace

ProfileAccumulator::ProfileAccumulator(const ProbeLayout& layout, double particle_density)
    : layout_(layout), particle_density_(particle_density), sum_(layout.position_count) {}

void ProfileAccumulator::add_frame(const std::vector<PointFields>& point_fields) {
  if (point_fields.size() != layout_.points.size()) throw std::invalid_argument("one field per probe point expected");
  std::vector<PointFields> frame(layout_.position_count);
  for (std::size_t k = 0; k < point_fields.size(); ++k) frame[layout_.position_of_point[k]] += point_fields[k];
  for (PointFields& f : frame) f *= 1.0 / static_cast<double>(layout_.points_per_position);
  for (std::size_t p = 0; p < frame.size(); ++p) sum_[p] += frame[p];
  per_frame_.push_back(tabulate(frame, particle_density_));
}

Profile ProfileAccumulator::finish() const {
  Profile profile;
  const std::size_t n = per_frame_.size();
  if (n == 0) throw std::runtime_error("no frames in the averaging window");
  profile.frames = n;
  profile.points_per_position = layout_.points_per_position;
  profile.layout = layout_.name;
  profile.coordinate.assign(layout_.position_count, Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < layout_.points.size(); ++k) {
    profile.coordinate[layout_.position_of_point[k]] +=
        layout_.points[k] / static_cast<double>(layout_.points_per_position);
  }
  std::vector<PointFields> mean = sum_;
  for (PointFields& f : mean) f *= 1.0 / static_cast<double>(n);
  profile.mean = tabulate(mean, particle_density_);

  const std::size_t columns = profile.mean.size();
  profile.standard_error.assign(columns, std::vector<double>(layout_.position_count));
  for (std::size_t c = 0; c < columns; ++c) {
    for (std::size_t p = 0; p < layout_.position_count; ++p) {
      if (n < 2) {
        profile.standard_error[c][p] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      double average = 0.0;
      for (std::size_t f = 0; f < n; ++f) average += per_frame_[f][c][p];
      average /= static_cast<double>(n);
      double squares = 0.0;
      for (std::size_t f = 0; f < n; ++f) squares += (per_frame_[f][c][p] - average) * (per_frame_[f][c][p] - average);
      profile.standard_error[c][p] = std::sqrt(squares / static_cast<double>(n - 1) / static_cast<double>(n));
    }
  }
  profile.below_mu_s.assign(layout_.position_count, 0);
  return profile;
}

}  // namespace dilatant::analysis
