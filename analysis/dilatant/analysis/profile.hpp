#pragma once
// Time-averaged profile of one run: one row per probe position, a mean and a standard
// error for every column of profile_columns().
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "dilatant/analysis/derived_fields.hpp"

namespace dilatant::analysis {

struct ProfileColumn {
  const char* name;
  const char* units;
  double (*value)(const DerivedFields&);
};

// phi, rho, velocity, strain rate, stresses, P parts, |tau|, mu, d, I (docs/analysis.md).
const std::vector<ProfileColumn>& profile_columns();
std::size_t profile_column_index(const std::string& name);  // throws if unknown

struct Profile {
  std::string series;    // label in tables and figures
  std::string source;    // frame file
  std::string scenario;
  std::string layout;
  double cutoff = 0.0;   // m
  std::size_t frames = 0;
  std::int64_t first_step = 0;
  std::int64_t last_step = 0;
  std::size_t points_per_position = 0;
  std::vector<Eigen::Vector3d> coordinate;        // mean probe point of each position
  std::vector<std::vector<double>> mean;          // [column][position]
  std::vector<std::vector<double>> standard_error;  // [column][position], NaN for 1 frame
  std::vector<int> below_mu_s;                    // 1 where mu < mu_s (set by classify)

  std::size_t positions() const { return coordinate.size(); }
  const std::vector<double>& values(const std::string& column) const {
    return mean[profile_column_index(column)];
  }
};

}  // namespace dilatant::analysis
