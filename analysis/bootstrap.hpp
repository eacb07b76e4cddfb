#pragma once
// Bootstrap over points: replicate r resamples the n points with replacement using
// CounterStreams(seed) draws (stream r), so results are reproducible and thread-independent.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <tbb/parallel_for.h>

#include "dilatant/common/counter_rng.hpp"
#include "dilatant/analysis/fits.hpp"

namespace dilatant::analysis::detail {

// fit(indices) returns the parameters, or an empty vector when the replicate fails.
inline void bootstrap_errors(std::size_t n, const BootstrapOptions& options,
                             const std::function<std::vector<double>(const std::vector<std::size_t>&)>& fit,
                             std::vector<Estimate*> estimates) {
  const CounterStreams rng(options.seed);
  std::vector<std::vector<double>> replicates(options.replicates);
  tbb::parallel_for(std::size_t{0}, options.replicates, [&](std::size_t r) {
    std::vector<std::size_t> sample(n);
    for (std::size_t k = 0; k < n; ++k) sample[k] = static_cast<std::size_t>(rng.below(n, r, k));
    replicates[r] = fit(sample);
  });
  for (std::size_t p = 0; p < estimates.size(); ++p) {
    std::vector<double> values;
    for (const auto& rep : replicates) {
      if (rep.size() == estimates.size() && std::isfinite(rep[p])) values.push_back(rep[p]);
    }
    if (values.size() < 2) continue;
    double mean = 0.0;
    for (double v : values) mean += v / static_cast<double>(values.size());
    double squares = 0.0;
    for (double v : values) squares += (v - mean) * (v - mean);
    estimates[p]->bootstrap_error = std::sqrt(squares / static_cast<double>(values.size() - 1));
    std::sort(values.begin(), values.end());
    const auto quantile = [&](double q) {
      return values[static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)))];
    };
    estimates[p]->ci_low = quantile(0.025);
    estimates[p]->ci_high = quantile(0.975);
  }
}

}  // namespace dilatant::analysis::detail
