// mu(I) = mu_s + (mu_2 - mu_s) I / (I_0 + I). The model is linear in (mu_s, mu_2) for a
// fixed I_0, so a scan over log I_0 with a 2x2 least-squares solve gives a start that
// Levenberg-Marquardt then refines in (mu_s, mu_2, ln I_0) (ln keeps I_0 > 0).
#include <Eigen/Core>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "bootstrap.hpp"
#include "dilatant/analysis/fits.hpp"

namespace dilatant::analysis {

double mu_of_I(double I, double mu_s, double mu_2, double I_0) { return mu_s + (mu_2 - mu_s) * I / (I_0 + I); }

namespace {

struct Solution {
  Eigen::Vector3d p;  // mu_s, mu_2, ln I_0
  double ssr = std::numeric_limits<double>::infinity();
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
  int iterations = 0;
  bool ok = false;
};

struct Data {
  const std::vector<double>& I;
  const std::vector<double>& mu;
  const std::vector<std::size_t>& use;
};

double sum_squares(const Data& d, const Eigen::Vector3d& p) {
  const double i0 = std::exp(p[2]);
  double ssr = 0.0;
  for (std::size_t k : d.use) {
    const double r = d.mu[k] - mu_of_I(d.I[k], p[0], p[1], i0);
    ssr += r * r;
  }
  return ssr;
}

// Best (mu_s, mu_2) for each I_0 on a log grid from 1e-4 to 1e2.
Eigen::Vector3d starting_point(const Data& d) {
  Eigen::Vector3d best(0.0, 0.0, 0.0);
  double best_ssr = std::numeric_limits<double>::infinity();
  for (int g = 0; g <= 120; ++g) {
    const double ln_i0 = std::log(10.0) * (-4.0 + 6.0 * g / 120.0);
    const double i0 = std::exp(ln_i0);
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (std::size_t k : d.use) {
      const Eigen::Vector2d basis(i0 / (i0 + d.I[k]), d.I[k] / (i0 + d.I[k]));
      a += basis * basis.transpose();
      b += basis * d.mu[k];
    }
    const Eigen::Vector2d coef = a.ldlt().solve(b);
    const Eigen::Vector3d p(coef[0], coef[1], ln_i0);
    const double ssr = sum_squares(d, p);
    if (std::isfinite(ssr) && ssr < best_ssr) {
      best_ssr = ssr;
      best = p;
    }
  }
  return best;
}

void jacobian_terms(const Data& d, const Eigen::Vector3d& p, Eigen::Matrix3d& jtj, Eigen::Vector3d& jtr) {
  const double i0 = std::exp(p[2]);
  jtj.setZero();
  jtr.setZero();
  for (std::size_t k : d.use) {
    const double I = d.I[k];
    const double s = I / (i0 + I);
    // d mu / d ln I_0 = I_0 * d mu / d I_0 = -(mu_2 - mu_s) I I_0 / (I_0 + I)^2
    const Eigen::Vector3d grad(1.0 - s, s, -(p[1] - p[0]) * s * i0 / (i0 + I));
    const double r = d.mu[k] - mu_of_I(I, p[0], p[1], i0);
    jtj += grad * grad.transpose();
    jtr += grad * r;
  }
}

Solution levenberg_marquardt(const Data& d) {
  Solution s;
  if (d.use.size() < 4) return s;
  s.p = starting_point(d);
  s.ssr = sum_squares(d, s.p);
  double lambda = 1e-3;
  Eigen::Matrix3d jtj;
  Eigen::Vector3d jtr;
  for (s.iterations = 0; s.iterations < 200; ++s.iterations) {
    jacobian_terms(d, s.p, jtj, jtr);
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::Matrix3d damped = jtj;
      damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-300);
      const Eigen::Vector3d step = damped.ldlt().solve(jtr);
      const Eigen::Vector3d trial = s.p + step;
      const double ssr = sum_squares(d, trial);
      if (std::isfinite(ssr) && ssr <= s.ssr) {
        const double gain = s.ssr - ssr;
        s.p = trial;
        s.ssr = ssr;
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
        if (gain <= 1e-14 * (ssr + 1e-300) || step.norm() < 1e-12) lambda = 1e13;  // converged
        break;
      }
      lambda *= 4.0;
    }
    if (!improved || lambda >= 1e12) break;
  }
  jacobian_terms(d, s.p, s.jtj, jtr);
  s.ok = std::isfinite(s.ssr);
  return s;
}

}  // namespace

MuIFit fit_mu_of_I(const std::vector<double>& I_all, const std::vector<double>& mu_all,
                   const BootstrapOptions& bootstrap) {
  std::vector<double> I, mu;
  for (std::size_t k = 0; k < I_all.size(); ++k) {
    if (std::isfinite(I_all[k]) && std::isfinite(mu_all[k]) && I_all[k] > 0.0) {
      I.push_back(I_all[k]);
      mu.push_back(mu_all[k]);
    }
  }
  MuIFit fit;
  fit.points = I.size();
  if (!I.empty()) {
    fit.I_min = *std::min_element(I.begin(), I.end());
    fit.I_max = *std::max_element(I.begin(), I.end());
  }
  std::vector<std::size_t> all(I.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  const Solution s = levenberg_marquardt({I, mu, all});
  if (!s.ok) {
    classify(fit);
    return fit;
  }
  fit.ok = true;
  fit.iterations = s.iterations;
  const double n = static_cast<double>(I.size());
  fit.rms_residual = std::sqrt(s.ssr / n);
  const Eigen::Matrix3d covariance = (s.ssr / (n - 3.0)) * s.jtj.inverse();
  const double i0 = std::exp(s.p[2]);
  fit.mu_s = {s.p[0], std::sqrt(covariance(0, 0)), 0, 0, 0};
  fit.mu_2 = {s.p[1], std::sqrt(covariance(1, 1)), 0, 0, 0};
  fit.I_0 = {i0, i0 * std::sqrt(covariance(2, 2)), 0, 0, 0};  // delta method from ln I_0
  detail::bootstrap_errors(
      I.size(), bootstrap,
      [&](const std::vector<std::size_t>& sample) -> std::vector<double> {
        const Solution r = levenberg_marquardt({I, mu, sample});
        if (!r.ok) return {};
        return {r.p[0], r.p[1], std::exp(r.p[2])};
      },
      {&fit.mu_s, &fit.mu_2, &fit.I_0});
  classify(fit);
  return fit;
}

}  // namespace dilatant::analysis
