#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dilatant/analysis/coarse_grainer.hpp"
#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/probe_layout.hpp"

namespace dilatant::analysis {

// Frame indices [first, last) into a file's complete frames; negative counts from the end.
struct FrameWindow {
  long long first = 0;
  std::optional<long long> last;
  static FrameWindow parse(const std::string& text);  // "first:last", either side may be empty
  std::pair<std::size_t, std::size_t> resolve(std::size_t frame_count) const;
};

// Which probe layout measures the fields (probe_layout.hpp).
enum class LayoutKind { layered, hopper };
const char* name_of(LayoutKind kind);                  // "layered", "hopper"
LayoutKind layout_kind_from_name(const std::string& name);  // throws std::invalid_argument

struct AnalysisConfig {
  std::vector<std::string> inputs;
  std::vector<std::string> labels;  // one per input, default from the file name
  std::string out_dir;
  bool overwrite = false;

  // Inputs that are not HDF5 are LIGGGHTS/LAMMPS `dump custom` particle files
  // (frame_source.hpp): the k-th of them takes the k-th contact dump (`dump local` of
  // compute pair/gran/local; fewer given: no contacts).
  std::vector<std::string> contact_dumps;
  std::vector<std::string> contact_keywords;  // the compute's keywords; empty: from the column count
  std::vector<int> wall_types;                // atom types of wall particles (kinematic)

  LayoutKind layout = LayoutKind::layered;
  double cutoff_diameters = 3.0;   // c = cutoff_diameters * mean_diameter of the file
  std::optional<double> cutoff;    // m, overrides cutoff_diameters
  ContactWeight contact_weight = ContactWeight::line_integral;
  FrameWindow window;
  LayeredOptions layered;
  HopperOptions hopper;
  int threads = 0;  // 0: all cores

  double fit_I_min = 0.0;
  double fit_I_max = 1e300;
  BootstrapOptions bootstrap;
  std::string reference_fits;  // fits.json of another run: its mu_s classifies, its lines are drawn

  bool plot = false;
  std::string python = "/usr/bin/python3";
  std::string plot_script;  // default: plot_profiles.py next to the sources
};

ContactWeight parse_contact_weight(const std::string& text);

// Every count and number in its allowed range before anything is allocated; throws
// std::invalid_argument naming the option (flag and TOML key), the value and the range.
void validate(const AnalysisConfig& config);

}  // namespace dilatant::analysis
