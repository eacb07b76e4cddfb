#pragma once
// The coarse-grained fields that are linear in the particle data. Averages over probe
// points and frames are taken of these; velocity, strain rate, kinetic stress, P, mu and
// I are derived afterwards from the averages (derived_fields.hpp).
#include <Eigen/Core>

namespace dilatant::analysis {

struct PointFields {
  double phi = 0.0;                                             // sum V_i W
  double rho = 0.0;                                             // sum m_i W, kg/m^3
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();           // j = sum m_i v_i W
  Eigen::Vector3d grad_rho = Eigen::Vector3d::Zero();           // d rho / d r_b
  Eigen::Matrix3d grad_momentum = Eigen::Matrix3d::Zero();      // (a,b) = d j_a / d r_b
  Eigen::Matrix3d momentum_flux = Eigen::Matrix3d::Zero();      // sum m_i v_i (x) v_i W
  Eigen::Matrix3d contact_stress = Eigen::Matrix3d::Zero();     // sum f_ij (x) r_ij psi_ij
  Eigen::Matrix3d wall_stress = Eigen::Matrix3d::Zero();        // sum f_ik (x) a_ik psi_ik
  double weight = 0.0;                                          // sum W
  double diameter_weight = 0.0;                                 // sum d_i W
  double volume_diameter = 0.0;                                 // sum V_i d_i W

  PointFields& operator+=(const PointFields& o) {
    phi += o.phi;
    rho += o.rho;
    momentum += o.momentum;
    grad_rho += o.grad_rho;
    grad_momentum += o.grad_momentum;
    momentum_flux += o.momentum_flux;
    contact_stress += o.contact_stress;
    wall_stress += o.wall_stress;
    weight += o.weight;
    diameter_weight += o.diameter_weight;
    volume_diameter += o.volume_diameter;
    return *this;
  }
  PointFields& operator*=(double s) {
    phi *= s;
    rho *= s;
    momentum *= s;
    grad_rho *= s;
    grad_momentum *= s;
    momentum_flux *= s;
    contact_stress *= s;
    wall_stress *= s;
    weight *= s;
    diameter_weight *= s;
    volume_diameter *= s;
    return *this;
  }
};

}  // namespace dilatant::analysis
