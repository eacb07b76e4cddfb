// The fits recover known constants from synthetic noisy data, and their error bars
// match the actual scatter of the estimates.
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "dilatant/analysis/fits.hpp"
#include "dilatant/common/counter_rng.hpp"

namespace dilatant::analysis {
namespace {

// The paper's constants (docs/study.md, Figs. 2 and 4).
constexpr double phi_c = 0.592, A = 0.127, mu_s = 0.374, I_0 = 0.767, mu_2 = 1.075;

TEST(Fits, LinearPhiRecoversConstants) {
  const CounterStreams rng(42);
  std::vector<double> I, phi;
  for (std::uint64_t k = 0; k < 120; ++k) {
    const double i = 0.01 + 0.5 * static_cast<double>(k) / 119.0;
    I.push_back(i);
    phi.push_back(phi_c - A * i + 0.002 * rng.normal(0, k));
  }
  const LinearPhiFit fit = fit_linear_phi(I, phi, {500, 7});
  ASSERT_TRUE(fit.ok);
  EXPECT_EQ(fit.points, 120u);
  // Within 4 standard errors of the truth (a 1-in-15000 miss for a correct fit).
  EXPECT_NEAR(fit.phi_c.value, phi_c, 4 * fit.phi_c.standard_error);
  EXPECT_NEAR(fit.A.value, A, 4 * fit.A.standard_error);
  // Bootstrap and analytic errors agree to within the bootstrap's own scatter
  // (~1/sqrt(2*500) = 3 %) plus the analytic estimate's (~7 % for 118 dof): 30 %.
  EXPECT_NEAR(fit.A.bootstrap_error / fit.A.standard_error, 1.0, 0.3);
  EXPECT_NEAR(fit.phi_c.bootstrap_error / fit.phi_c.standard_error, 1.0, 0.3);
  EXPECT_NEAR(fit.rms_residual, 0.002, 0.0004);
  EXPECT_LT(fit.A.ci_low, fit.A.value);
  EXPECT_GT(fit.A.ci_high, fit.A.value);
}

TEST(Fits, MuOfIRecoversConstants) {
  const CounterStreams rng(43);
  std::vector<double> I, mu;
  for (std::uint64_t k = 0; k < 150; ++k) {
    const double i = std::pow(10.0, -2.5 + 3.0 * static_cast<double>(k) / 149.0);  // 3e-3 .. 3
    I.push_back(i);
    mu.push_back(mu_of_I(i, mu_s, mu_2, I_0) + 0.005 * rng.normal(1, k));
  }
  const MuIFit fit = fit_mu_of_I(I, mu, {300, 8});
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.mu_s.value, mu_s, 4 * fit.mu_s.standard_error);
  EXPECT_NEAR(fit.mu_2.value, mu_2, 4 * fit.mu_2.standard_error);
  EXPECT_NEAR(fit.I_0.value, I_0, 4 * fit.I_0.standard_error);
  EXPECT_LT(fit.mu_s.standard_error, 0.005);
  // Bootstrap errors: same size as the analytic ones (nonlinear model: 50 %).
  EXPECT_NEAR(fit.mu_s.bootstrap_error / fit.mu_s.standard_error, 1.0, 0.5);
  EXPECT_NEAR(fit.I_0.bootstrap_error / fit.I_0.standard_error, 1.0, 0.5);
  EXPECT_NEAR(fit.rms_residual, 0.005, 0.001);
}

TEST(Fits, NoiseFreeDataIsFitExactly) {
  std::vector<double> I, mu, phi;
  for (int k = 0; k < 30; ++k) {
    const double i = std::pow(10.0, -3.0 + 3.0 * k / 29.0);
    I.push_back(i);
    mu.push_back(mu_of_I(i, mu_s, mu_2, I_0));
    phi.push_back(phi_c - A * i);
  }
  const MuIFit m = fit_mu_of_I(I, mu, {20, 1});
  ASSERT_TRUE(m.ok);
  EXPECT_NEAR(m.mu_s.value, mu_s, 1e-8);
  EXPECT_NEAR(m.mu_2.value, mu_2, 1e-8);
  EXPECT_NEAR(m.I_0.value, I_0, 1e-7);
  const LinearPhiFit l = fit_linear_phi(I, phi, {20, 1});
  EXPECT_NEAR(l.phi_c.value, phi_c, 1e-12);
  EXPECT_NEAR(l.A.value, A, 1e-12);
}

TEST(Fits, BadPointsAreLeftOutAndTooFewPointsFail) {
  std::vector<double> I = {0.1, 0.2, NAN, -1.0, 0.3}, phi = {0.58, 0.57, 0.5, 0.6, 0.555};
  const LinearPhiFit l = fit_linear_phi(I, phi, {10, 1});
  EXPECT_TRUE(l.ok);
  EXPECT_EQ(l.points, 3u);
  EXPECT_FALSE(fit_mu_of_I(I, phi, {10, 1}).ok);  // 3 parameters need more than 3 points
}

TEST(FitStatus, WellSampledFitsAreOk) {
  std::vector<double> I, mu, phi;
  const CounterStreams rng(11);
  for (std::uint64_t k = 0; k < 60; ++k) {
    const double i = std::pow(10.0, -2.5 + 3.0 * static_cast<double>(k) / 59.0);
    I.push_back(i);
    mu.push_back(mu_of_I(i, mu_s, mu_2, I_0) + 0.005 * rng.normal(0, k));
    phi.push_back(phi_c - A * i + 0.002 * rng.normal(1, k));
  }
  const MuIFit m = fit_mu_of_I(I, mu, {200, 3});
  EXPECT_EQ(m.status, FitStatus::ok) << m.status_reason;
  EXPECT_EQ(m.status_reason, "");
  const LinearPhiFit l = fit_linear_phi(I, phi, {200, 3});
  EXPECT_EQ(l.status, FitStatus::ok) << l.status_reason;
  EXPECT_DOUBLE_EQ(l.I_min, I.front());
  EXPECT_DOUBLE_EQ(l.I_max, I.back());
}

// The main job's case: one short shear cell covers I in a factor ~2 with a noise of
// 0.01 in mu; the fit converges (mu_2 = -266 +- 10^3 once), but pins nothing.
TEST(FitStatus, NarrowRangeOfIIsPoorlyConstrained) {
  std::vector<double> I, mu, phi;
  const CounterStreams rng(12);
  for (std::uint64_t k = 0; k < 30; ++k) {
    const double i = 0.01 + 0.01 * static_cast<double>(k) / 29.0;
    I.push_back(i);
    mu.push_back(mu_of_I(i, mu_s, mu_2, I_0) + 0.01 * rng.normal(0, k));
    phi.push_back(phi_c - A * i + 0.003 * rng.normal(1, k));
  }
  const MuIFit m = fit_mu_of_I(I, mu, {200, 3});
  ASSERT_TRUE(m.ok);  // it converged ...
  EXPECT_EQ(m.status, FitStatus::poorly_constrained) << m.mu_2.value << " +- " << m.mu_2.bootstrap_error;
  EXPECT_NE(m.status_reason.find("run longer"), std::string::npos) << m.status_reason;
  // A over a range of 0.01 in I with 0.003 noise: error ~ 0.003/(0.01*sqrt(30/12)) = 0.2 > A/2.
  const LinearPhiFit l = fit_linear_phi(I, phi, {200, 3});
  EXPECT_EQ(l.status, FitStatus::poorly_constrained) << l.A.value << " +- " << l.A.standard_error;
}

// Noise-free points on one plateau only (I_0 far above the data): the residuals are
// zero, so the errors are small, yet the knee is outside the data.
TEST(FitStatus, KneeOutsideTheDataIsPoorlyConstrained) {
  MuIFit fit;
  fit.ok = true;
  fit.points = 20;
  fit.I_min = 1e-3;
  fit.I_max = 1e-2;
  fit.mu_s = {0.37, 1e-4, 1e-4, 0, 0};
  fit.mu_2 = {1.1, 1e-3, 1e-3, 0, 0};
  fit.I_0 = {0.5, 1e-3, 1e-3, 0, 0};  // 50 x the largest I
  classify(fit);
  EXPECT_EQ(fit.status, FitStatus::poorly_constrained);
  EXPECT_NE(fit.status_reason.find("I_0"), std::string::npos) << fit.status_reason;
  fit.I_0.value = 0.09;  // within 10 x: ok
  classify(fit);
  EXPECT_EQ(fit.status, FitStatus::ok) << fit.status_reason;
  fit.mu_2.bootstrap_error = 0.6;  // > |mu_2|/2, though the covariance error is small
  classify(fit);
  EXPECT_EQ(fit.status, FitStatus::poorly_constrained);
  fit.mu_2.value = NAN;
  classify(fit);
  EXPECT_EQ(fit.status, FitStatus::failed);
}

TEST(FitStatus, TooFewPointsFail) {
  const MuIFit m = fit_mu_of_I({0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}, {10, 1});
  EXPECT_EQ(m.status, FitStatus::failed);
  EXPECT_STREQ(name_of(m.status), "failed");
  EXPECT_EQ(fit_linear_phi({0.1, 0.1, 0.1}, {0.5, 0.6, 0.7}, {10, 1}).status, FitStatus::failed);
}

TEST(Fits, BootstrapIsReproducible) {
  std::vector<double> I, phi;
  const CounterStreams rng(5);
  for (std::uint64_t k = 0; k < 40; ++k) {
    I.push_back(0.02 * static_cast<double>(k + 1));
    phi.push_back(0.6 - 0.1 * I.back() + 0.003 * rng.normal(2, k));
  }
  const LinearPhiFit a = fit_linear_phi(I, phi, {200, 9}), b = fit_linear_phi(I, phi, {200, 9});
  EXPECT_EQ(a.A.bootstrap_error, b.A.bootstrap_error);
  EXPECT_EQ(a.A.ci_low, b.A.ci_low);
}

TEST(CounterStreams, UniformAndNormalMoments) {
  // 1e5 draws: standard errors of the mean are 1e-3 (uniform) and 3e-3 (normal).
  const CounterStreams rng(1);
  double su = 0.0, sn = 0.0, sn2 = 0.0;
  const int n = 100000;
  for (std::uint64_t k = 0; k < n; ++k) {
    su += rng.uniform(0, k);
    const double z = rng.normal(1, k);
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 4e-3);
  EXPECT_NEAR(sn / n, 0.0, 1.3e-2);
  EXPECT_NEAR(sn2 / n, 1.0, 2e-2);
  EXPECT_EQ(rng.bits(3, 4), CounterStreams(1).bits(3, 4));
  EXPECT_NE(rng.bits(3, 4), rng.bits(4, 3));
}

}  // namespace
}  // namespace dilatant::analysis
