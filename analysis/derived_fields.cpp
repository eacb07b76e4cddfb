#include "dilatant/analysis/derived_fields.hpp"

#include <cmath>
#include <limits>

namespace dilatant::analysis {

DerivedFields derive(const PointFields& f, double particle_density) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  DerivedFields d;
  d.phi = f.phi;
  d.rho = f.rho;
  if (f.rho > 0.0) {
    d.velocity = f.momentum / f.rho;
    d.velocity_gradient = (f.grad_momentum - d.velocity * f.grad_rho.transpose()) / f.rho;
    // Fluctuations about the mean velocity V: sum m v'v' W = sum m v v W - rho V V.
    d.kinetic_stress = f.momentum_flux - f.rho * d.velocity * d.velocity.transpose();
  }
  d.strain_rate = d.velocity_gradient + d.velocity_gradient.transpose();
  d.shear_rate = std::sqrt(0.5 * d.strain_rate.squaredNorm());

  const Eigen::Matrix3d total = d.kinetic_stress + f.contact_stress + f.wall_stress;
  // The antisymmetric part (couple stresses) does not enter P or the shear stress.
  d.stress = 0.5 * (total + total.transpose());
  d.pressure = d.stress.trace() / 3.0;
  d.pressure_kinetic = d.kinetic_stress.trace() / 3.0;
  d.pressure_contact = f.contact_stress.trace() / 3.0;
  d.pressure_wall = f.wall_stress.trace() / 3.0;
  const Eigen::Matrix3d deviator = d.stress - d.pressure * Eigen::Matrix3d::Identity();
  d.shear_stress = std::sqrt(0.5 * deviator.squaredNorm());
  d.diameter = f.weight > 0.0 ? f.diameter_weight / f.weight : nan;
  d.volume_diameter = f.phi > 0.0 ? f.volume_diameter / f.phi : nan;
  if (d.pressure > 0.0) {
    d.mu = d.shear_stress / d.pressure;
    d.inertial_number = d.shear_rate * d.diameter * std::sqrt(particle_density / d.pressure);
  } else {
    d.mu = nan;
    d.inertial_number = nan;
  }
  return d;
}

}  // namespace dilatant::analysis
