#pragma once
// From frame files to profiles, fits and output files: what `dilatant-analyze` runs.
#include <string>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/profile.hpp"

namespace dilatant::analysis {

// The constants a run is classified and compared against.
struct ReferenceConstants {
  std::string source;  // "fit" or the reference file
  double phi_c = 0.0, A = 0.0, mu_s = 0.0, mu_2 = 0.0, I_0 = 0.0;
};

struct AnalysisResult {
  std::vector<Profile> profiles;
  LinearPhiFit phi_fit;
  MuIFit mu_fit;
  ReferenceConstants reference;  // mu_s used for below_mu_s
};

// Coarse grains one file over its window into a time-averaged profile.
Profile analyze_file(const std::string& path, const std::string& label, const AnalysisConfig& config);

// All inputs, fits over the pooled positions with fit_I_min <= I <= fit_I_max,
// classification by mu < mu_s.
AnalysisResult analyze(const AnalysisConfig& config);

// profiles.csv, profiles.h5, fits.json in config.out_dir.
void write_outputs(const AnalysisResult& result, const AnalysisConfig& config);

// Runs the plot script on out_dir; returns its exit status.
int run_plot_script(const AnalysisConfig& config);

// Reads phi_c, A, mu_s, mu_2, I_0 from a fits.json written by write_outputs.
ReferenceConstants read_reference_fits(const std::string& path);

// Default label: the file's stem, or its directory's name for a generic "frames.h5".
std::string default_label(const std::string& path);

}  // namespace dilatant::analysis
