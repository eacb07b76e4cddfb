// dilatant-analyze: frame files -> coarse-grained profiles, fits and (optionally) figures.
// Options are documented in docs/analysis.md: keys of the shared configuration schema
// (analysis_keys.hpp) from --config, then --set, then the flags that stand for keys.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tbb/task_arena.h>
#include <variant>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/analysis_keys.hpp"
#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/profile.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/version.hpp"
#include "plot_script_path.hpp"

using namespace dilatant::analysis;

namespace {

// "; status: reason" after a fit's numbers when its status is not ok (fit_status.cpp).
template <class Fit>
std::string status_note(const Fit& fit) {
  if (fit.status == FitStatus::ok) return "";
  return std::string("; ") + name_of(fit.status) + ": " + fit.status_reason;
}

void print_summary(const AnalysisResult& r, double seconds) {
  for (const Profile& p : r.profiles) {
    std::printf("%s: %zu frames (steps %lld-%lld), %zu positions x %zu points, cutoff %.3g m\n", p.series.c_str(),
                p.frames, static_cast<long long>(p.first_step), static_cast<long long>(p.last_step), p.positions(),
                p.points_per_position, p.cutoff);
  }
  if (r.phi_fit.ok) {
    std::printf("phi(I): phi_c = %.4f +- %.4f, A = %.4f +- %.4f (%zu points, bootstrap errors%s)\n",
                r.phi_fit.phi_c.value, r.phi_fit.phi_c.bootstrap_error, r.phi_fit.A.value,
                r.phi_fit.A.bootstrap_error, r.phi_fit.points, status_note(r.phi_fit).c_str());
  } else {
    std::printf("phi(I): failed: %s\n", r.phi_fit.status_reason.c_str());
  }
  if (r.mu_fit.ok) {
    std::printf("mu(I): mu_s = %.4f +- %.4f, mu_2 = %.4f +- %.4f, I_0 = %.4g +- %.4g (%zu points%s)\n",
                r.mu_fit.mu_s.value, r.mu_fit.mu_s.bootstrap_error, r.mu_fit.mu_2.value,
                r.mu_fit.mu_2.bootstrap_error, r.mu_fit.I_0.value, r.mu_fit.I_0.bootstrap_error, r.mu_fit.points,
                status_note(r.mu_fit).c_str());
  } else {
    std::printf("mu(I): failed: %s\n", r.mu_fit.status_reason.c_str());
  }
  std::printf("analysis took %.2f s\n", seconds);
}

// "z_min:z_max" in m into layered.z_min and layered.z_max.
void assign_z_range(dilatant::Config& keys, const std::string& text) {
  const std::size_t colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    std::size_t used_lo = 0, used_hi = 0;
    const std::string lo = text.substr(0, colon), hi = text.substr(colon + 1);
    const double z_lo = std::stod(lo, &used_lo), z_hi = std::stod(hi, &used_hi);
    if (used_lo != lo.size() || used_hi != hi.size()) throw std::invalid_argument("trailing text");
    keys.assign_value("layered.z_min", z_lo, "--z-range");
    keys.assign_value("layered.z_max", z_hi, "--z-range");
  } catch (const std::logic_error&) {  // std::stod's invalid_argument and out_of_range
    throw dilatant::ConfigError("--z-range '" + text + "': expected z_min:z_max, two numbers in m");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Coarse-grain dilatant frame files into phi, mu and I profiles, fit phi(I) and mu(I), plot"};
  AnalysisConfig config;
  std::string config_file, z_range, contact_keywords;
  std::vector<std::string> sets;

  app.add_option("frames", config.inputs, "frame files (HDF5) or LIGGGHTS/LAMMPS dump custom files to analyse")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--contacts", config.contact_dumps,
                 "dump local files of compute pair/gran/local, one per dump input, in order")
      ->delimiter(',')
      ->check(CLI::ExistingFile);
  app.add_option("--contact-keywords", contact_keywords,
                 "the compute pair/gran/local keywords, e.g. \"pos id force\" (default: from the column count)");
  app.add_option("--wall-types", config.wall_types, "dump atom types that are wall particles")->delimiter(',');
  app.add_option("--out", config.out_dir, "output directory")->required();
  app.add_option("--config", config_file, "TOML file with [analysis], [layered], [hopper], [fit], [plot]")
      ->check(CLI::ExistingFile);
  app.add_option("--set", sets, "override one key: --set section.key=value (repeatable)");
  app.add_option("--labels", config.labels, "series labels, one per frame file")->delimiter(',');
  app.add_option("--z-range", z_range, "layered: z_min:z_max in m (default: from the walls)");
  // The flags that stand for keys: each given one assigns its keys after the file and --set.
  std::vector<std::string> flag_values(key_flags().size());
  for (std::size_t k = 0; k < key_flags().size(); ++k)
    app.add_option(key_flags()[k].flag, flag_values[k], key_flags()[k].help);
  app.get_option("--plot-script")->default_str(default_plot_script());
  app.add_flag("--overwrite", config.overwrite, "replace existing outputs in --out");
  bool plot = false;
  app.add_flag("--plot", plot, "also draw the figures (runs plot_profiles.py)");
  app.set_version_flag("--version", dilatant::version_line("dilatant-analyze"));
  CLI11_PARSE(app, argc, argv);

  try {
    dilatant::Config keys;
    add_analysis_keys(keys);
    keys.set_default("plot.script", default_plot_script());
    if (!config_file.empty()) keys.load_file(config_file);
    for (const std::string& s : sets) keys.assign(s, "--set");
    for (std::size_t k = 0; k < key_flags().size(); ++k) {
      const KeyFlag& f = key_flags()[k];
      if (app.count(f.flag) == 0) continue;
      for (const std::string& key : f.keys) {
        // A text key takes the word as it is (a path may look like a number); the rest parse as TOML.
        if (std::holds_alternative<std::string>(keys.value(key)))
          keys.assign_value(key, flag_values[k], f.flag);
        else
          keys.assign(key + "=" + flag_values[k], f.flag);
      }
    }
    if (!z_range.empty()) assign_z_range(keys, z_range);
    if (plot) keys.assign_value("plot.enabled", true, "--plot");
    apply_keys(keys, config);
    std::istringstream words(contact_keywords);
    for (std::string w; words >> w;) config.contact_keywords.push_back(w);
    validate(config);

    const auto start = std::chrono::steady_clock::now();
    tbb::task_arena arena(config.threads > 0 ? config.threads : tbb::task_arena::automatic);
    AnalysisResult result;
    arena.execute([&] { result = analyze(config); });
    write_outputs(result, config);
    print_summary(result, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::printf("wrote %s/profiles.csv, profiles.h5, fits.json\n", config.out_dir.c_str());
    if (config.plot) {
      if (!std::filesystem::exists(config.plot_script))
        throw std::runtime_error("--plot: no plot script at " + config.plot_script +
                                 " (give its path with --plot-script or [plot] script)");
      std::fflush(stdout);  // keep our summary ahead of the script's output
      const int status = run_plot_script(config);
      if (status != 0) {
        std::fprintf(stderr, "plotting failed (exit status %d); the numbers are written\n", status);
        return 2;
      }
    }
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "dilatant-analyze: out of memory (the frames or options ask for more than this machine has)\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dilatant-analyze: %s\n", e.what());
    return 1;
  }
  return 0;
}
