// dilatant-analyze: frame files -> coarse-grained profiles, fits and (optionally) figures.
// Options are documented in docs/analysis.md: keys of the shared configuration schema
// (analysis_keys.hpp) from --config, then --set, then the flags that stand for keys,
// read by AnalyzeOptions (analyze_options.hpp).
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
#include <stdexcept>
#include <string>
#include <tbb/task_arena.h>
#include <vector>

#include "analyze_options.hpp"
#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/profile.hpp"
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
  AnalyzeOptions options(app, default_plot_script());
  app.set_version_flag("--version", dilatant::version_line("dilatant-analyze"));
  CLI11_PARSE(app, argc, argv);

  try {
    const AnalysisConfig config = options.resolve();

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
