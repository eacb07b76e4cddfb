// The Lucy kernel: normalisation, gradient, and the closed-form line integral.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <memory>

#include "dilatant/analysis/lucy_kernel.hpp"
#include "dilatant/common/constants.hpp"
#include "dilatant/common/counter_rng.hpp"

namespace dilatant::analysis {
namespace {

constexpr double c = 2.4e-3;  // 3 d for d = 0.8 mm

TEST(LucyKernel, RadialIntegralIsOne) {
  // 4 pi int_0^c W r^2 dr: W r^2 is a polynomial of degree 6 in r, so 5-point
  // Gauss-Legendre is exact and only round-off (~1e-15) remains.
  const LucyKernel w(c);
  const double nodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                           0.9061798459386640};
  const double weights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                             0.2369268850561891};
  double integral = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double r = 0.5 * c * (nodes[k] + 1.0);
    integral += 0.5 * c * weights[k] * 4.0 * pi * r * r * w.weight(r * r);
  }
  EXPECT_NEAR(integral, 1.0, 1e-13);
}

TEST(LucyKernel, CartesianIntegralIsOne) {
  // Midpoint rule on a 3D grid over the cube around the support. W is C^2 across the
  // cutoff sphere, so the error falls like h^3 or faster; with 120^3 cells it is
  // measured at 2e-10; tolerance 1e-8.
  const LucyKernel w(c);
  const int n = 120;
  const double h = 2.0 * c / n;
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const double x = -c + (i + 0.5) * h, y = -c + (j + 0.5) * h, z = -c + (k + 0.5) * h;
        integral += w.weight(x * x + y * y + z * z);
      }
    }
  }
  EXPECT_NEAR(integral * h * h * h, 1.0, 1e-8);
}

TEST(LucyKernel, GradientMatchesFiniteDifference) {
  // Central differences with step 1e-7 c: truncation ~1e-14 relative, round-off ~1e-9
  // relative to |grad W| ~ W(0)/c.
  const LucyKernel w(c);
  const CounterStreams rng(7);
  for (std::uint64_t k = 0; k < 50; ++k) {
    const Eigen::Vector3d u(c * (2 * rng.uniform(0, 3 * k) - 1), c * (2 * rng.uniform(0, 3 * k + 1) - 1),
                            c * (2 * rng.uniform(0, 3 * k + 2) - 1));
    const Eigen::Vector3d g = w.gradient(u);
    const double h = 1e-7 * c;
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d up = u, down = u;
      up[a] += h;
      down[a] -= h;
      const double fd = (w.weight(up.squaredNorm()) - w.weight(down.squaredNorm())) / (2 * h);
      EXPECT_NEAR(g[a], fd, 1e-7 * w.norm() / c) << "sample " << k << " axis " << a;
    }
  }
}

// Reference: composite Simpson over s with many panels. The integrand has a kink only
// in its third derivative (at the cutoff), so 20000 panels give ~1e-12 relative error.
double simpson_line_integral(const LucyKernel& w, const Eigen::Vector3d& u0, const Eigen::Vector3d& b) {
  const int n = 20000;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const double factor = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += factor * w.weight((u0 + s * b).squaredNorm());
  }
  return sum / (3.0 * n);
}

TEST(LucyKernel, LineIntegralMatchesQuadrature) {
  const LucyKernel w(c);
  const CounterStreams rng(11);
  for (std::uint64_t k = 0; k < 400; ++k) {
    // Starts anywhere within 1.5 c, branches up to 1.2 mm: inside, crossing the cutoff,
    // or outside the support.
    Eigen::Vector3d u0, b;
    for (int a = 0; a < 3; ++a) {
      u0[a] = 1.5 * c * (2 * rng.uniform(1, 6 * k + static_cast<std::uint64_t>(a)) - 1);
      b[a] = 0.7e-3 * (2 * rng.uniform(1, 6 * k + 3 + static_cast<std::uint64_t>(a)) - 1);
    }
    EXPECT_NEAR(w.line_integral(u0, b), simpson_line_integral(w, u0, b), 1e-10 * w.norm()) << "sample " << k;
  }
}

TEST(LucyKernel, LineIntegralThroughTheProbeAndDegenerateCases) {
  const LucyKernel w(c);
  // Segment passing exactly through the probe (closest distance 0).
  const Eigen::Vector3d b(0.8e-3, 0.0, 0.0);
  const Eigen::Vector3d through(-0.3e-3, 0.0, 0.0);
  EXPECT_NEAR(w.line_integral(through, b), simpson_line_integral(w, through, b), 1e-10 * w.norm());
  // Zero-length branch: psi is W at the point.
  const Eigen::Vector3d point(0.5e-3, 0.2e-3, -0.1e-3);
  EXPECT_DOUBLE_EQ(w.line_integral(point, Eigen::Vector3d::Zero()), w.weight(point.squaredNorm()));
  // Entirely outside the cutoff.
  EXPECT_EQ(w.line_integral(Eigen::Vector3d(3 * c, 0, 0), b), 0.0);
  // Additive over a split segment.
  const Eigen::Vector3d u0(-1.0e-3, 0.4e-3, 0.1e-3), long_b(2.0e-3, -0.5e-3, 0.3e-3);
  const double whole = w.line_integral(u0, long_b);
  const double halves = 0.5 * (w.line_integral(u0, 0.5 * long_b) + w.line_integral(u0 + 0.5 * long_b, 0.5 * long_b));
  EXPECT_NEAR(whole, halves, 1e-13 * w.norm());
}

}  // namespace
}  // namespace dilatant::analysis
