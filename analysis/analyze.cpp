#include <cmath>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/frame_source.hpp"
#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/profile.hpp"

namespace dilatant::analysis {

std::string default_label(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string stem = p.stem().string();
  if (stem == "frames" && p.has_parent_path() && !p.parent_path().filename().empty()) {
    return p.parent_path().filename().string();
  }
  return stem;
}

AnalysisResult analyze(const AnalysisConfig& config) {
  if (config.inputs.empty()) throw std::invalid_argument("no frame files given");
  std::size_t text_inputs = 0;
  for (const std::string& input : config.inputs) text_inputs += is_hdf5_file(input) ? 0 : 1;
  if (config.contact_dumps.size() > text_inputs)
    throw std::invalid_argument(std::to_string(config.contact_dumps.size()) + " contact dumps (--contacts) for " +
                                std::to_string(text_inputs) +
                                " particle dump inputs: give at most one per LIGGGHTS/LAMMPS dump, in order");
  if (!config.labels.empty() && config.labels.size() != config.inputs.size()) {
    throw std::invalid_argument("give one label per input file");
  }
  AnalysisResult result;
  for (std::size_t k = 0; k < config.inputs.size(); ++k) {
    const std::string label = config.labels.empty() ? default_label(config.inputs[k]) : config.labels[k];
    result.profiles.push_back(analyze_file(config.inputs[k], label, config));
  }
  // Pool every position inside the fit's I range.
  std::vector<double> I, phi, mu;
  for (const Profile& p : result.profiles) {
    const auto& pi = p.values("I");
    for (std::size_t k = 0; k < p.positions(); ++k) {
      if (!(pi[k] >= config.fit_I_min && pi[k] <= config.fit_I_max)) continue;
      I.push_back(pi[k]);
      phi.push_back(p.values("phi")[k]);
      mu.push_back(p.values("mu")[k]);
    }
  }
  result.phi_fit = fit_linear_phi(I, phi, config.bootstrap);
  result.mu_fit = fit_mu_of_I(I, mu, config.bootstrap);

  if (!config.reference_fits.empty()) {
    result.reference = read_reference_fits(config.reference_fits);
  } else {
    result.reference = {"fit", result.phi_fit.phi_c.value, result.phi_fit.A.value, result.mu_fit.mu_s.value,
                        result.mu_fit.mu_2.value, result.mu_fit.I_0.value};
  }
  // A fitted mu_s classifies only when the fit pins it (status ok).
  const bool can_classify = !config.reference_fits.empty() || result.mu_fit.status == FitStatus::ok;
  for (Profile& p : result.profiles) {
    const auto& pm = p.values("mu");
    for (std::size_t k = 0; k < p.positions(); ++k) {
      p.below_mu_s[k] = can_classify && std::isfinite(pm[k]) && pm[k] < result.reference.mu_s ? 1 : 0;
    }
  }
  return result;
}

}  // namespace dilatant::analysis
