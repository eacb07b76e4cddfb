// Closed form of the Lucy kernel's integral along a segment u(s) = u0 + s b, s in [0,1].
// With beta = |b|, t = s - s* measured from the point of closest approach at distance m,
// |u|^2 = q^2 = m^2 + beta^2 t^2 and every term of W is an elementary integral in t:
//   int q^2 dt = m^2 t + beta^2 t^3 / 3
//   int q^4 dt = m^4 t + 2 m^2 beta^2 t^3 / 3 + beta^4 t^5 / 5
//   int q^3 dt = t q^3 / 4 + 3 m^2 t q / 8 + 3 m^4 / (8 beta) asinh(beta t / m)
// integrated over the part of the segment inside the cutoff sphere (|t| < sqrt(c^2-m^2)/beta).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "dilatant/analysis/lucy_kernel.hpp"

namespace dilatant::analysis {

namespace {

struct SegmentTerms {
  double m2;    // squared closest distance
  double beta;  // segment length
};

// Antiderivative of (1 - 6x^2 + 8x^3 - 3x^4) dt with x = q/c.
double antiderivative(const SegmentTerms& g, double t, double c) {
  const double m2 = g.m2;
  const double b2 = g.beta * g.beta;
  const double t2 = t * t;
  const double q = std::sqrt(m2 + b2 * t2);
  const double int_q2 = m2 * t + b2 * t2 * t / 3.0;
  const double int_q4 = m2 * m2 * t + 2.0 * m2 * b2 * t2 * t / 3.0 + b2 * b2 * t2 * t2 * t / 5.0;
  // m^4 asinh(beta t / m) -> 0 as m -> 0 (the segment passes through the probe).
  const double m = std::sqrt(m2);
  const double log_term = m > 0.0 ? 3.0 * m2 * m2 / (8.0 * g.beta) * std::asinh(g.beta * t / m) : 0.0;
  const double int_q3 = t * q * q * q / 4.0 + 3.0 * m2 * t * q / 8.0 + log_term;
  const double c2 = c * c;
  return t - 6.0 * int_q2 / c2 + 8.0 * int_q3 / (c2 * c) - 3.0 * int_q4 / (c2 * c2);
}

}  // namespace

double LucyKernel::line_integral(const Eigen::Vector3d& u0, const Eigen::Vector3d& b) const {
  const double b2 = b.squaredNorm();
  const double c2 = c_ * c_;
  // A branch much shorter than the cutoff: W at the point is exact to round-off.
  if (b2 < 1e-24 * c2) return weight(u0.squaredNorm());
  const double beta = std::sqrt(b2);
  const double s_closest = -u0.dot(b) / b2;
  const double m2 = std::max(0.0, u0.squaredNorm() - u0.dot(b) * u0.dot(b) / b2);
  if (m2 >= c2) return 0.0;
  const double half_chord = std::sqrt(c2 - m2) / beta;  // in units of s
  const double t_begin = std::max(-s_closest, -half_chord);
  const double t_end = std::min(1.0 - s_closest, half_chord);
  if (t_end <= t_begin) return 0.0;
  const SegmentTerms g{m2, beta};
  return norm_ * (antiderivative(g, t_end, c_) - antiderivative(g, t_begin, c_));
}

}  // namespace dilatant::analysis
