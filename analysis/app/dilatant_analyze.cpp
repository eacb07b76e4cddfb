// dilatant-analyze: frame files -> coarse-grained profiles, fits and (optionally) figures.
// Options are documented in docs/analysis.md; flags override the TOML file's values.
#include <CLI/CLI.hpp>
#include <tbb/task_arena.h>

#include <chrono>
#include <filesystem>
#include <cmath>
#include <string>
#include <cstdio>
#include <new>
#include <iostream>
#include <sstream>

#include "dilatant/analysis/pipeline.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Coarse-grain dilatant frame files into phi, mu and I profiles, fit phi(I) and mu(I), plot"};
  AnalysisConfig config;
  std::string config_file, window, contact_stress, z_range;
  double cutoff_diameters = 0, cutoff = 0, fit_i_min = 0, fit_i_max = 0;
  std::size_t bootstrap = 0, positions = 0;
  std::uint64_t seed = 0;
  int threads = 0;
  std::string layout, reference, python, plot_script = default_plot_script();

  app.add_option("frames", config.inputs, "frame files (HDF5) or LIGGGHTS/LAMMPS dump custom files to analyse")
      ->required()
      ->check(CLI::ExistingFile);
  std::string contact_keywords;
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
  app.add_option("--labels", config.labels, "series labels, one per frame file")->delimiter(',');
  app.add_option("--window", window, "frames first:last (indices, last exclusive, negative from the end)");
  app.add_option("--layout", layout, "probe layout: layered or hopper");
  app.add_option("--cutoff-diameters", cutoff_diameters, "Lucy cutoff in mean diameters (default 3)");
  app.add_option("--cutoff", cutoff, "Lucy cutoff in m (overrides --cutoff-diameters)");
  app.add_option("--contact-stress", contact_stress, "line (exact branch integral, default) or point");
  app.add_option("--positions", positions, "probe positions along z (default 30)");
  app.add_option("--z-range", z_range, "layered: z_min:z_max in m (default: from the walls)");
  app.add_option("--fit-I-min", fit_i_min, "fit only positions with I >= this");
  app.add_option("--fit-I-max", fit_i_max, "fit only positions with I <= this");
  app.add_option("--bootstrap", bootstrap, "bootstrap replicates (default 1000)");
  app.add_option("--seed", seed, "bootstrap seed (default 1)");
  app.add_option("--reference-fits", reference, "fits.json whose mu_s classifies points and whose lines are drawn");
  app.add_option("--threads", threads, "worker threads (default: all cores)");
  app.add_flag("--overwrite", config.overwrite, "replace existing outputs in --out");
  app.add_flag("--plot", config.plot, "also draw the figures (runs plot_profiles.py)");
  app.add_option("--python", python, "Python with matplotlib (default /usr/bin/python3)");
  app.add_option("--plot-script", plot_script, "path to plot_profiles.py")->capture_default_str();
  app.set_version_flag("--version", dilatant::version_line("dilatant-analyze"));
  CLI11_PARSE(app, argc, argv);

  try {
    config.plot_script = plot_script;
    if (!config_file.empty()) load_toml_config(config_file, config);
    if (app.count("--window")) config.window = FrameWindow::parse(window);
    if (app.count("--layout")) config.layout = layout;
    if (app.count("--cutoff-diameters")) config.cutoff_diameters = cutoff_diameters;
    if (app.count("--cutoff")) config.cutoff = cutoff;
    if (app.count("--contact-stress")) config.contact_weight = parse_contact_weight(contact_stress);
    if (app.count("--positions")) config.layered.positions = config.hopper.positions = positions;
    if (app.count("--z-range")) {
      const std::size_t colon = z_range.find(':');
      if (colon == std::string::npos) throw std::invalid_argument("--z-range must be z_min:z_max");
      config.layered.z_min = std::stod(z_range.substr(0, colon));
      config.layered.z_max = std::stod(z_range.substr(colon + 1));
    }
    if (app.count("--fit-I-min")) config.fit_I_min = fit_i_min;
    if (app.count("--fit-I-max")) config.fit_I_max = fit_i_max;
    if (app.count("--bootstrap")) config.bootstrap.replicates = bootstrap;
    if (app.count("--seed")) config.bootstrap.seed = seed;
    if (app.count("--reference-fits")) config.reference_fits = reference;
    if (app.count("--threads")) config.threads = threads;
    if (app.count("--contact-keywords")) {
      std::istringstream words(contact_keywords);
      for (std::string w; words >> w;) config.contact_keywords.push_back(w);
    }
    if (app.count("--python")) config.python = python;
    if (app.count("--plot-script")) config.plot_script = plot_script;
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
