#pragma once
// Lucy kernel (docs/physics.md section 8): W(u) = 105/(16 pi c^3) (1 - 6x^2 + 8x^3 - 3x^4),
// x = |u|/c < 1, normalised so that its integral over space is 1.
#include <Eigen/Core>
#include <cmath>

#include "dilatant/common/constants.hpp"

namespace dilatant::analysis {

class LucyKernel {
 public:
  explicit LucyKernel(double cutoff)
      : c_(cutoff),
        norm_(105.0 / (16.0 * pi * cutoff * cutoff * cutoff)),
        gradient_norm_(-315.0 / (4.0 * pi * std::pow(cutoff, 5))) {}

  double cutoff() const { return c_; }
  double norm() const { return norm_; }  // W(0)

  // W as a function of the squared distance; zero outside the cutoff.
  double weight(double distance_squared) const {
    if (distance_squared >= c_ * c_) return 0.0;
    const double x = std::sqrt(distance_squared) / c_;
    const double x2 = x * x;
    return norm_ * (1.0 - 6.0 * x2 + 8.0 * x2 * x - 3.0 * x2 * x2);
  }

  // grad_u W(u) = -315/(4 pi c^4) x (1-x)^2 u/|u| = g(x) u with g = -315/(4 pi c^5)(1-x)^2
  // (no division by |u|, so the gradient is well defined at u = 0).
  Eigen::Vector3d gradient(const Eigen::Vector3d& u) const {
    const double d2 = u.squaredNorm();
    if (d2 >= c_ * c_) return Eigen::Vector3d::Zero();
    const double one_minus_x = 1.0 - std::sqrt(d2) / c_;
    return (gradient_norm_ * one_minus_x * one_minus_x) * u;
  }

  // psi = int_0^1 W(u0 + s b) ds, the weight of a contact whose branch b runs through
  // the kernel (docs/physics.md section 8), evaluated in closed form: exact, not quadrature.
  double line_integral(const Eigen::Vector3d& u0, const Eigen::Vector3d& b) const;

 private:
  double c_;
  double norm_;
  double gradient_norm_;
};

}  // namespace dilatant::analysis
