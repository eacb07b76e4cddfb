#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dilatant/analysis/derived_fields.hpp"
#include "dilatant/analysis/profile.hpp"

namespace dilatant::analysis {

const std::vector<ProfileColumn>& profile_columns() {
  using D = DerivedFields;
  static const std::vector<ProfileColumn> columns = {
      {"phi", "1", [](const D& d) { return d.phi; }},
      {"rho", "kg/m^3", [](const D& d) { return d.rho; }},
      {"vx", "m/s", [](const D& d) { return d.velocity[0]; }},
      {"vy", "m/s", [](const D& d) { return d.velocity[1]; }},
      {"vz", "m/s", [](const D& d) { return d.velocity[2]; }},
      {"dvx_dz", "1/s", [](const D& d) { return d.velocity_gradient(0, 2); }},
      {"dvz_dx", "1/s", [](const D& d) { return d.velocity_gradient(2, 0); }},
      {"gdot", "1/s", [](const D& d) { return d.shear_rate; }},
      {"sigma_xx", "Pa", [](const D& d) { return d.stress(0, 0); }},
      {"sigma_yy", "Pa", [](const D& d) { return d.stress(1, 1); }},
      {"sigma_zz", "Pa", [](const D& d) { return d.stress(2, 2); }},
      {"sigma_xy", "Pa", [](const D& d) { return d.stress(0, 1); }},
      {"sigma_xz", "Pa", [](const D& d) { return d.stress(0, 2); }},
      {"sigma_yz", "Pa", [](const D& d) { return d.stress(1, 2); }},
      {"P", "Pa", [](const D& d) { return d.pressure; }},
      {"P_kinetic", "Pa", [](const D& d) { return d.pressure_kinetic; }},
      {"P_contact", "Pa", [](const D& d) { return d.pressure_contact; }},
      {"P_wall", "Pa", [](const D& d) { return d.pressure_wall; }},
      {"tau", "Pa", [](const D& d) { return d.shear_stress; }},
      {"mu", "1", [](const D& d) { return d.mu; }},
      {"d", "m", [](const D& d) { return d.diameter; }},
      {"I", "1", [](const D& d) { return d.inertial_number; }},
      // After I, so that the columns before keep their places in older files' readers.
      {"d_volume", "m", [](const D& d) { return d.volume_diameter; }},
  };
  return columns;
}

std::size_t profile_column_index(const std::string& name) {
  const auto& columns = profile_columns();
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (name == columns[k].name) return k;
  }
  throw std::invalid_argument("unknown profile column '" + name + "'");
}

}  // namespace dilatant::analysis
