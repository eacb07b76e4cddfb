#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "bootstrap.hpp"
#include "dilatant/analysis/fits.hpp"

namespace dilatant::analysis {

namespace {

struct Line {
  double intercept, slope, var_intercept, var_slope, rms;
  bool ok;
};

Line least_squares_line(const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<std::size_t>& use) {
  const auto n = static_cast<double>(use.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t k : use) {
    mx += x[k] / n;
    my += y[k] / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k : use) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  Line line{};
  if (use.size() < 3 || !(sxx > 0.0)) return line;
  line.slope = sxy / sxx;
  line.intercept = my - line.slope * mx;
  double ssr = 0.0;
  for (std::size_t k : use) {
    const double r = y[k] - line.intercept - line.slope * x[k];
    ssr += r * r;
  }
  const double s2 = ssr / (n - 2.0);
  line.var_slope = s2 / sxx;
  line.var_intercept = s2 * (1.0 / n + mx * mx / sxx);
  line.rms = std::sqrt(ssr / n);
  line.ok = true;
  return line;
}

}  // namespace

LinearPhiFit fit_linear_phi(const std::vector<double>& I, const std::vector<double>& phi,
                            const BootstrapOptions& bootstrap) {
  std::vector<double> x, y;
  for (std::size_t k = 0; k < I.size(); ++k) {
    if (std::isfinite(I[k]) && std::isfinite(phi[k]) && I[k] > 0.0) {
      x.push_back(I[k]);
      y.push_back(phi[k]);
    }
  }
  LinearPhiFit fit;
  fit.points = x.size();
  if (!x.empty()) {
    fit.I_min = *std::min_element(x.begin(), x.end());
    fit.I_max = *std::max_element(x.begin(), x.end());
  }
  std::vector<std::size_t> all(x.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  const Line line = least_squares_line(x, y, all);
  if (!line.ok) {
    classify(fit);
    return fit;
  }
  fit.ok = true;
  fit.phi_c = {line.intercept, std::sqrt(line.var_intercept), 0, 0, 0};
  fit.A = {-line.slope, std::sqrt(line.var_slope), 0, 0, 0};
  fit.rms_residual = line.rms;
  detail::bootstrap_errors(
      x.size(), bootstrap,
      [&](const std::vector<std::size_t>& sample) -> std::vector<double> {
        const Line l = least_squares_line(x, y, sample);
        if (!l.ok) return {};
        return {l.intercept, -l.slope};
      },
      {&fit.phi_c, &fit.A});
  classify(fit);
  return fit;
}

}  // namespace dilatant::analysis
