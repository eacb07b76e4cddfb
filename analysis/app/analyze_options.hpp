#pragma once
// The command line of dilatant-analyze (docs/analysis.md): the options it declares on
// a CLI11 app and, once the app has parsed, the AnalysisConfig they give (the --config
// TOML file first, each flag given over it), validated. Apart from main() so that the
// fuzz target (fuzz/fuzz_analysis_options.cpp) reads options exactly as the program does.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

#include "dilatant/analysis/analysis_config.hpp"

namespace dilatant::analysis {

class AnalyzeOptions {
 public:
  /// Declares every option on `app`; `plot_script` is --plot-script's default.
  AnalyzeOptions(CLI::App& app, std::string plot_script);

  /// After app.parse: the configuration. Throws std::invalid_argument naming the
  /// option (flag or TOML key), the value and what is allowed.
  AnalysisConfig resolve() const;

 private:
  const CLI::App& app_;
  AnalysisConfig given_;  // what the options write straight into
  std::string config_file_, window_, contact_stress_, z_range_, contact_keywords_;
  double cutoff_diameters_ = 0, cutoff_ = 0, fit_i_min_ = 0, fit_i_max_ = 0;
  std::size_t bootstrap_ = 0, positions_ = 0;
  std::uint64_t seed_ = 0;
  int threads_ = 0;
  std::string layout_, reference_, python_, plot_script_;
};

}  // namespace dilatant::analysis
