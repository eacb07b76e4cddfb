// The status of a fit: whether its constants are determined by the points it was given.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <utility>

#include "dilatant/analysis/fits.hpp"

namespace dilatant::analysis {

const char* name_of(FitStatus status) {
  switch (status) {
    case FitStatus::ok: return "ok";
    case FitStatus::poorly_constrained: return "poorly_constrained";
    case FitStatus::failed: return "failed";
  }
  return "failed";
}

namespace {

// A constant is pinned when its 95 % interval (+- 2 errors) excludes zero: an error
// larger than half the magnitude leaves even its sign undetermined. The larger of the
// covariance and the bootstrap error counts: the covariance one assumes a locally
// linear model, which fails exactly where the points do not constrain the fit.
constexpr double max_relative_error = 0.5;

// mu(I) bends between its two plateaus around I = I_0: at I_0/10 it has moved 9 % of
// the way from mu_s to mu_2, at 10 I_0 91 %. With I_0 more than a factor 10 outside
// the points' range only one plateau (or a straight piece) is sampled, and mu_s, mu_2
// and I_0 trade off against each other however small the noise.
constexpr double knee_margin = 10.0;

double error_of(const Estimate& e) { return std::max(e.standard_error, e.bootstrap_error); }

bool all_finite(std::initializer_list<const Estimate*> estimates) {
  for (const Estimate* e : estimates)
    if (!std::isfinite(e->value) || !std::isfinite(e->standard_error)) return false;
  return true;
}

// "" when every constant is pinned, else which is not.
std::string unpinned(std::initializer_list<std::pair<const char*, const Estimate*>> estimates) {
  for (const auto& [name, e] : estimates) {
    if (!(error_of(*e) <= max_relative_error * std::abs(e->value))) {
      char text[160];
      std::snprintf(text, sizeof(text), "%s = %.4g +- %.3g: its error exceeds half its magnitude", name, e->value,
                    error_of(*e));
      return text;
    }
  }
  return "";
}

template <class Fit>
void set(Fit& fit, FitStatus status, std::string reason) {
  fit.status = status;
  fit.status_reason = std::move(reason);
}

}  // namespace

static std::string failure(bool ok, std::size_t points, std::size_t needed) {
  if (points < needed)
    return "too few usable points (" + std::to_string(points) + ", need " + std::to_string(needed) + ")";
  if (!ok) return "no solution (degenerate points, e.g. all at one I)";
  return "a constant or its error is not finite (degenerate points, e.g. I ~ 0)";
}

void classify(LinearPhiFit& fit) {
  if (!fit.ok || !all_finite({&fit.phi_c, &fit.A}))
    return set(fit, FitStatus::failed, failure(fit.ok, fit.points, 3));
  const std::string why = unpinned({{"phi_c", &fit.phi_c}, {"A", &fit.A}});
  if (!why.empty()) return set(fit, FitStatus::poorly_constrained, why + " (run longer or widen the range of I)");
  set(fit, FitStatus::ok, "");
}

void classify(MuIFit& fit) {
  if (!fit.ok || !all_finite({&fit.mu_s, &fit.mu_2, &fit.I_0}))
    return set(fit, FitStatus::failed, failure(fit.ok, fit.points, 4));
  std::string why = unpinned({{"mu_s", &fit.mu_s}, {"mu_2", &fit.mu_2}, {"I_0", &fit.I_0}});
  if (why.empty() && !(fit.I_0.value >= fit.I_min / knee_margin && fit.I_0.value <= fit.I_max * knee_margin)) {
    char text[200];
    std::snprintf(text, sizeof(text), "I_0 = %.3g is more than 10x outside the data's I range [%.3g, %.3g]",
                  fit.I_0.value, fit.I_min, fit.I_max);
    why = text;
  }
  if (!why.empty()) return set(fit, FitStatus::poorly_constrained, why + " (run longer or widen the range of I)");
  set(fit, FitStatus::ok, "");
}

}  // namespace dilatant::analysis
