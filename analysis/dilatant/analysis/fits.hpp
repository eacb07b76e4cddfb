#pragma once
// The study's fits (docs/study.md "Results"): the linear dilatancy law phi = phi_c - A I by
// ordinary least squares, and mu(I) = mu_s + (mu_2 - mu_s)/(I_0/I + 1) by nonlinear
// least squares (Levenberg-Marquardt). Each constant gets an analytic standard error
// and a bootstrap one (resampling the positions with a counter-based RNG).
#include <cstdint>
#include <string>
#include <vector>

namespace dilatant::analysis {

struct Estimate {
  double value = 0.0;
  double standard_error = 0.0;    // from the fit's covariance (residual variance)
  double bootstrap_error = 0.0;   // std of bootstrap replicates
  double ci_low = 0.0;            // bootstrap 2.5 % and 97.5 % quantiles
  double ci_high = 0.0;
};

// What a fit's numbers are worth (fit_status.cpp gives the criteria):
// ok                  every constant is pinned by the points;
// poorly_constrained  it converged, but a constant is not determined by the data
//                     (its 95 % interval includes zero, or mu(I)'s knee lies outside the data);
// failed              too few points, no convergence, or non-finite results.
enum class FitStatus { ok, poorly_constrained, failed };
const char* name_of(FitStatus status);

struct BootstrapOptions {
  std::size_t replicates = 1000;
  std::uint64_t seed = 1;
};

struct LinearPhiFit {
  bool ok = false;  // converged with finite constants; `status` says whether they mean anything
  FitStatus status = FitStatus::failed;
  std::string status_reason;  // why, for fits.json and the summary line
  double I_min = 0.0, I_max = 0.0;  // range of the points used
  std::size_t points = 0;
  Estimate phi_c;
  Estimate A;
  double rms_residual = 0.0;
};

struct MuIFit {
  bool ok = false;  // converged with finite constants; `status` says whether they mean anything
  FitStatus status = FitStatus::failed;
  std::string status_reason;
  double I_min = 0.0, I_max = 0.0;
  std::size_t points = 0;
  Estimate mu_s;
  Estimate mu_2;
  Estimate I_0;
  double rms_residual = 0.0;
  int iterations = 0;
};

double mu_of_I(double I, double mu_s, double mu_2, double I_0);

// Sets status and status_reason from the fit's errors and data range.
void classify(LinearPhiFit& fit);
void classify(MuIFit& fit);

// Points with non-finite values or I <= 0 are left out. Both set the status.
LinearPhiFit fit_linear_phi(const std::vector<double>& I, const std::vector<double>& phi,
                            const BootstrapOptions& bootstrap);
MuIFit fit_mu_of_I(const std::vector<double>& I, const std::vector<double>& mu, const BootstrapOptions& bootstrap);

}  // namespace dilatant::analysis
