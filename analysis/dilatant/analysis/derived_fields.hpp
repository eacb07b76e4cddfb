#pragma once
// Quantities derived from (averaged) linear fields, with the conventions of
// docs/analysis.md: compression positive, |gdot| = sqrt(gdot:gdot / 2) with
// gdot = grad V + grad V^T, |tau| = sqrt(tau:tau / 2) of the symmetric deviatoric stress.
#include <Eigen/Core>

#include "dilatant/analysis/point_fields.hpp"

namespace dilatant::analysis {

struct DerivedFields {
  double phi = 0.0;
  double rho = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();        // V = j / rho
  Eigen::Matrix3d velocity_gradient = Eigen::Matrix3d::Zero();  // (a,b) = dV_a/dr_b
  Eigen::Matrix3d strain_rate = Eigen::Matrix3d::Zero();     // gdot_ab = dV_a/dr_b + dV_b/dr_a
  double shear_rate = 0.0;                                   // |gdot|
  Eigen::Matrix3d kinetic_stress = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();          // symmetric part of the total
  double pressure = 0.0;
  double pressure_kinetic = 0.0;
  double pressure_contact = 0.0;
  double pressure_wall = 0.0;
  double shear_stress = 0.0;  // |tau|
  double mu = 0.0;
  double diameter = 0.0;       // CG-weighted mean particle diameter (each particle counts once)
  double volume_diameter = 0.0;  // the same weighted by particle volume (I does not use it)
  double inertial_number = 0.0;
};

// rho_s: particle material density. Where rho == 0 the velocity fields are zero, and
// quantities needing P > 0 (mu, I) are NaN.
DerivedFields derive(const PointFields& f, double particle_density);

}  // namespace dilatant::analysis
