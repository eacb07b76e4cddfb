#include "analyze_options.hpp"

#include <cmath>
#include <cstddef>
#include <exception>
#include <sstream>
#include <string>
#include <utility>
#include <variant>

#include "dilatant/analysis/analysis_keys.hpp"
#include "dilatant/common/error.hpp"
#include "dilatant/config/config.hpp"

namespace dilatant::analysis {

namespace {

// One finite number of --z-range, named in the message (std::stod alone says "stod").
double z_bound(const std::string& text, const std::string& whole, const char* key) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw ConfigError("--z-range '" + whole + "': '" + text + "' is not a finite number (want z_min:z_max in m)",
                      {"--z-range", key, 0, whole});
  return v;
}

// "z_min:z_max" in m into layered.z_min and layered.z_max.
void assign_z_range(Config& keys, const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
    throw ConfigError("--z-range '" + text + "' is not z_min:z_max (in m)", {"--z-range", "layered.z_min", 0, text});
  const double lo = z_bound(text.substr(0, colon), text, "layered.z_min");
  const double hi = z_bound(text.substr(colon + 1), text, "layered.z_max");
  keys.assign_value("layered.z_min", lo, "--z-range");
  keys.assign_value("layered.z_max", hi, "--z-range");
}

}  // namespace

AnalyzeOptions::AnalyzeOptions(CLI::App& app, std::string plot_script)
    : app_(app), plot_script_(std::move(plot_script)), flag_values_(key_flags().size()) {
  app.add_option("frames", given_.inputs, "frame files (HDF5) or LIGGGHTS/LAMMPS dump custom files to analyse")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--contacts", given_.contact_dumps,
                 "dump local files of compute pair/gran/local, one per dump input, in order")
      ->delimiter(',')
      ->check(CLI::ExistingFile);
  app.add_option("--contact-keywords", contact_keywords_,
                 "the compute pair/gran/local keywords, e.g. \"pos id force\" (default: from the column count)");
  app.add_option("--wall-types", given_.wall_types, "dump atom types that are wall particles")->delimiter(',');
  app.add_option("--out", given_.out_dir, "output directory")->required();
  app.add_option("--config", config_file_, "TOML file with [analysis], [layered], [hopper], [fit], [plot]")
      ->check(CLI::ExistingFile);
  app.add_option("--set", sets_, "override one key: --set section.key=value (repeatable)");
  app.add_option("--labels", given_.labels, "series labels, one per frame file")->delimiter(',');
  app.add_option("--z-range", z_range_, "layered: z_min:z_max in m (default: from the walls)");
  // The flags that stand for keys: each given one assigns its keys after the file and --set.
  for (std::size_t k = 0; k < key_flags().size(); ++k)
    app.add_option(key_flags()[k].flag, flag_values_[k], key_flags()[k].help);
  app.get_option("--plot-script")->default_str(plot_script_);
  app.add_flag("--overwrite", given_.overwrite, "replace existing outputs in --out");
  app.add_flag("--plot", plot_, "also draw the figures (runs plot_profiles.py)");
}

AnalysisConfig AnalyzeOptions::resolve() const {
  Config keys;
  add_analysis_keys(keys);
  keys.set_default("plot.script", plot_script_);
  if (!config_file_.empty()) keys.load_file(config_file_);
  for (const std::string& s : sets_) keys.assign(s, "--set");
  for (std::size_t k = 0; k < key_flags().size(); ++k) {
    const KeyFlag& f = key_flags()[k];
    if (app_.count(f.flag) == 0) continue;
    for (const std::string& key : f.keys) {
      // A text key takes the word as it is (a path may look like a number); the rest parse as TOML.
      if (std::holds_alternative<std::string>(keys.value(key)))
        keys.assign_value(key, flag_values_[k], f.flag);
      else
        keys.assign(key + "=" + flag_values_[k], f.flag);
    }
  }
  if (app_.count("--z-range") > 0) assign_z_range(keys, z_range_);
  if (plot_) keys.assign_value("plot.enabled", true, "--plot");

  AnalysisConfig config = given_;
  apply_keys(keys, config);
  std::istringstream words(contact_keywords_);
  for (std::string w; words >> w;) config.contact_keywords.push_back(w);
  validate(config);
  return config;
}

}  // namespace dilatant::analysis
