#pragma once
// dilatant-analyze's options as keys of the shared configuration schema
// (config/dilatant/config/config.hpp), so that its TOML file, --set and its flags are
// read, checked and reported as the scenario executables' are: every rejection names
// the source (file, --set or the flag), the key, the value and what is allowed.
// Sections: [analysis], [layered], [hopper], [fit], [plot] (docs/analysis.md).
#include <string>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/config/config.hpp"

namespace dilatant::analysis {

/// Declares every key with the defaults of AnalysisConfig.
void add_analysis_keys(Config& config);

/// A flag that sets configuration keys: `--positions 40` sets layered.positions and
/// hopper.positions, each as `key=40` with the flag as its source.
struct KeyFlag {
  std::string flag;
  std::vector<std::string> keys;
  std::string help;
};
/// The flags of dilatant-analyze that stand for keys (the rest name inputs and outputs).
const std::vector<KeyFlag>& key_flags();

/// The configured values into `out` (its inputs, labels, out_dir, contact files and
/// wall types are left as they are). Throws ConfigError for a window or z range the
/// keys cannot express.
void apply_keys(const Config& config, AnalysisConfig& out);

}  // namespace dilatant::analysis
