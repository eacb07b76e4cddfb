#include "analyze_options.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dilatant::analysis {

namespace {

// One finite number of --z-range, named in the message (std::stod alone says "stod").
double z_bound(const std::string& text, const std::string& whole) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw std::invalid_argument("--z-range '" + whole + "': '" + text + "' is not a finite number (want z_min:z_max in m)");
  return v;
}

}  // namespace

AnalyzeOptions::AnalyzeOptions(CLI::App& app, std::string plot_script) : app_(app), plot_script_(std::move(plot_script)) {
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
  app.add_option("--labels", given_.labels, "series labels, one per frame file")->delimiter(',');
  app.add_option("--window", window_, "frames first:last (indices, last exclusive, negative from the end)");
  app.add_option("--layout", layout_, "probe layout: layered or hopper");
  app.add_option("--cutoff-diameters", cutoff_diameters_, "Lucy cutoff in mean diameters (default 3)");
  app.add_option("--cutoff", cutoff_, "Lucy cutoff in m (overrides --cutoff-diameters)");
  app.add_option("--contact-stress", contact_stress_, "line (exact branch integral, default) or point");
  app.add_option("--positions", positions_, "probe positions along z (default 30)");
  app.add_option("--z-range", z_range_, "layered: z_min:z_max in m (default: from the walls)");
  app.add_option("--fit-I-min", fit_i_min_, "fit only positions with I >= this");
  app.add_option("--fit-I-max", fit_i_max_, "fit only positions with I <= this");
  app.add_option("--bootstrap", bootstrap_, "bootstrap replicates (default 1000)");
  app.add_option("--seed", seed_, "bootstrap seed (default 1)");
  app.add_option("--reference-fits", reference_, "fits.json whose mu_s classifies points and whose lines are drawn");
  app.add_option("--threads", threads_, "worker threads (default: all cores)");
  app.add_flag("--overwrite", given_.overwrite, "replace existing outputs in --out");
  app.add_flag("--plot", given_.plot, "also draw the figures (runs plot_profiles.py)");
  app.add_option("--python", python_, "Python with matplotlib (default /usr/bin/python3)");
  app.add_option("--plot-script", plot_script_, "path to plot_profiles.py")->capture_default_str();
}

AnalysisConfig AnalyzeOptions::resolve() const {
  AnalysisConfig config = given_;
  const auto given = [this](const char* option) { return app_.count(option) > 0; };
  config.plot_script = plot_script_;
  if (!config_file_.empty()) load_toml_config(config_file_, config);
  if (given("--window")) config.window = FrameWindow::parse(window_);
  if (given("--layout")) config.layout = layout_;
  if (given("--cutoff-diameters")) config.cutoff_diameters = cutoff_diameters_;
  if (given("--cutoff")) config.cutoff = cutoff_;
  if (given("--contact-stress")) config.contact_weight = parse_contact_weight(contact_stress_);
  if (given("--positions")) config.layered.positions = config.hopper.positions = positions_;
  if (given("--z-range")) {
    const std::size_t colon = z_range_.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("--z-range '" + z_range_ + "' is not z_min:z_max (in m)");
    config.layered.z_min = z_bound(z_range_.substr(0, colon), z_range_);
    config.layered.z_max = z_bound(z_range_.substr(colon + 1), z_range_);
  }
  if (given("--fit-I-min")) config.fit_I_min = fit_i_min_;
  if (given("--fit-I-max")) config.fit_I_max = fit_i_max_;
  if (given("--bootstrap")) config.bootstrap.replicates = bootstrap_;
  if (given("--seed")) config.bootstrap.seed = seed_;
  if (given("--reference-fits")) config.reference_fits = reference_;
  if (given("--threads")) config.threads = threads_;
  if (given("--contact-keywords")) {
    std::istringstream words(contact_keywords_);
    for (std::string w; words >> w;) config.contact_keywords.push_back(w);
  }
  if (given("--python")) config.python = python_;
  if (given("--plot-script")) config.plot_script = plot_script_;
  validate(config);
  return config;
}

}  // namespace dilatant::analysis
