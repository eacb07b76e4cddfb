#pragma once
// The command line of dilatant-analyze (docs/analysis.md): the options it declares on
// a CLI11 app and, once the app has parsed, the AnalysisConfig they give, validated.
// The values are keys of the shared configuration schema (analysis_keys.hpp): the
// --config TOML file first, then each --set, then the flags that stand for keys.
// Apart from main() so that the fuzz target (fuzz/fuzz_analysis_options.cpp) reads
// options exactly as the program does.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"

namespace dilatant::analysis {

class AnalyzeOptions {
 public:
  /// Declares every option on `app`; `plot_script` is --plot-script's (and
  /// [plot] script's) default.
  AnalyzeOptions(CLI::App& app, std::string plot_script);

  /// After app.parse: the configuration. Throws dilatant::ConfigError (an InputError)
  /// naming the source (the file, --set or the flag), the key, the value and what is
  /// allowed; std::invalid_argument from validate() for what the keys cannot check.
  AnalysisConfig resolve() const;

 private:
  const CLI::App& app_;
  AnalysisConfig given_;  // what the options write straight into (inputs, outputs)
  std::string config_file_, z_range_, contact_keywords_, plot_script_;
  std::vector<std::string> sets_;
  std::vector<std::string> flag_values_;  // one per key_flags() entry
  bool plot_ = false;
};

}  // namespace dilatant::analysis
