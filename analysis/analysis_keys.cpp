#include "dilatant/analysis/analysis_keys.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include "dilatant/analysis/fits.hpp"
#include "dilatant/analysis/probe_layout.hpp"

namespace dilatant::analysis {

void add_analysis_keys(Config& c) {
  const AnalysisConfig d;
  c.add_text("analysis.layout", name_of(d.layout), "probe layout", {"layered", "hopper"});
  c.add_real("analysis.cutoff_diameters", d.cutoff_diameters, "1", "Lucy cutoff in mean diameters of the file",
             Range::positive());
  c.add_real("analysis.cutoff", 0.0, "m", "Lucy cutoff; 0: cutoff_diameters x the mean diameter",
             Range::non_negative());
  c.add_text("analysis.contact_stress", "line", "contact stress weight: the exact branch integral or the contact point",
             {"line", "point"});
  c.add_text("analysis.window", ":", "frames first:last (indices, last exclusive, negative from the end)");
  c.add_integer("analysis.threads", d.threads, "worker threads (0: all cores)", Range::closed(0, 1024));
  // Each position costs a profile row and its points' kernel sums; 100,000 is far
  // beyond any resolution the kernel width allows, and keeps the arrays small.
  c.add_integer("layered.positions", static_cast<int64_t>(d.layered.positions), "probe positions along z",
                Range::closed(1, 100000));
  c.add_integer("layered.points_x", d.layered.points_x, "probe points per position along x", Range::closed(1, 1000));
  c.add_integer("layered.points_y", d.layered.points_y, "probe points per position along y", Range::closed(1, 1000));
  const double unset = std::numeric_limits<double>::quiet_NaN();
  c.add_real("layered.z_min", unset, "m", "lowest probe position; nan: from the walls", Range::any());
  c.add_real("layered.z_max", unset, "m", "highest probe position; nan: from the walls", Range::any());
  c.add_real("layered.wall_clearance_radii", d.layered.wall_clearance_radii, "1",
             "the kernel's edge is kept this many largest radii inside the walls", Range::non_negative());
  c.add_integer("hopper.positions", static_cast<int64_t>(d.hopper.positions), "probe positions along z",
                Range::closed(1, 100000));
  c.add_integer("hopper.points_y", d.hopper.points_y, "probe points per position along y", Range::closed(1, 1000));
  c.add_real("hopper.x_axis", d.hopper.x_axis, "m", "x of the probe line");
  c.add_real("hopper.outlet_z", d.hopper.outlet_z, "m", "z of the outlet");
  c.add_real("hopper.z_from", d.hopper.z_from, "m", "lowest probe, above the outlet");
  c.add_real("hopper.z_to", d.hopper.z_to, "m", "highest probe, above the outlet");
  c.add_real("fit.I_min", d.fit_I_min, "1", "fit only positions with I >= this");
  c.add_real("fit.I_max", d.fit_I_max, "1", "fit only positions with I <= this");
  // Replicates are kept to take their spread: 1e6 is 1000 times the default.
  c.add_integer("fit.bootstrap", static_cast<int64_t>(d.bootstrap.replicates), "bootstrap replicates",
                Range::closed(0, 1000000));
  c.add_integer("fit.seed", static_cast<int64_t>(d.bootstrap.seed), "bootstrap seed", Range::non_negative());
  c.add_text("fit.reference", d.reference_fits,
             "fits.json whose mu_s classifies points and whose lines are drawn (empty: none)");
  c.add_bool("plot.enabled", d.plot, "also draw the figures (runs the plot script)");
  c.add_text("plot.python", d.python, "Python with matplotlib");
  c.add_text("plot.script", d.plot_script, "path to plot_profiles.py");
}

const std::vector<KeyFlag>& key_flags() {
  static const std::vector<KeyFlag> flags{
      {"--layout", {"analysis.layout"}, "probe layout: layered or hopper"},
      {"--cutoff-diameters", {"analysis.cutoff_diameters"}, "Lucy cutoff in mean diameters (default 3)"},
      {"--cutoff", {"analysis.cutoff"}, "Lucy cutoff in m (overrides --cutoff-diameters)"},
      {"--contact-stress", {"analysis.contact_stress"}, "line (exact branch integral, default) or point"},
      {"--window", {"analysis.window"}, "frames first:last (indices, last exclusive, negative from the end)"},
      {"--threads", {"analysis.threads"}, "worker threads (default: all cores)"},
      {"--positions", {"layered.positions", "hopper.positions"}, "probe positions along z (default 30)"},
      {"--fit-I-min", {"fit.I_min"}, "fit only positions with I >= this"},
      {"--fit-I-max", {"fit.I_max"}, "fit only positions with I <= this"},
      {"--bootstrap", {"fit.bootstrap"}, "bootstrap replicates (default 1000)"},
      {"--seed", {"fit.seed"}, "bootstrap seed (default 1)"},
      {"--reference-fits", {"fit.reference"}, "fits.json whose mu_s classifies points and whose lines are drawn"},
      {"--python", {"plot.python"}, "Python with matplotlib (default /usr/bin/python3)"},
      {"--plot-script", {"plot.script"}, "path to plot_profiles.py"},
  };
  return flags;
}

void apply_keys(const Config& c, AnalysisConfig& out) {
  out.layout = layout_kind_from_name(c.text("analysis.layout"));
  out.cutoff_diameters = c.real("analysis.cutoff_diameters");
  out.cutoff.reset();
  if (c.real("analysis.cutoff") > 0) out.cutoff = c.real("analysis.cutoff");
  out.contact_weight = parse_contact_weight(c.text("analysis.contact_stress"));
  try {
    out.window = FrameWindow::parse(c.text("analysis.window"));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.describe("analysis.window") + e.what() + "; allowed: first:last, e.g. -200:");
  }
  out.threads = static_cast<int>(c.integer("analysis.threads"));
  out.layered.positions = static_cast<std::size_t>(c.integer("layered.positions"));
  out.layered.points_x = static_cast<int>(c.integer("layered.points_x"));
  out.layered.points_y = static_cast<int>(c.integer("layered.points_y"));
  out.layered.z_min.reset();
  out.layered.z_max.reset();
  if (!std::isnan(c.real("layered.z_min"))) out.layered.z_min = c.real("layered.z_min");
  if (!std::isnan(c.real("layered.z_max"))) out.layered.z_max = c.real("layered.z_max");
  out.layered.wall_clearance_radii = c.real("layered.wall_clearance_radii");
  out.hopper.positions = static_cast<std::size_t>(c.integer("hopper.positions"));
  out.hopper.points_y = static_cast<int>(c.integer("hopper.points_y"));
  out.hopper.x_axis = c.real("hopper.x_axis");
  out.hopper.outlet_z = c.real("hopper.outlet_z");
  out.hopper.z_from = c.real("hopper.z_from");
  out.hopper.z_to = c.real("hopper.z_to");
  out.fit_I_min = c.real("fit.I_min");
  out.fit_I_max = c.real("fit.I_max");
  out.bootstrap.replicates = static_cast<std::size_t>(c.integer("fit.bootstrap"));
  out.bootstrap.seed = static_cast<std::uint64_t>(c.integer("fit.seed"));
  out.reference_fits = c.text("fit.reference");
  out.plot = c.boolean("plot.enabled");
  out.python = c.text("plot.python");
  out.plot_script = c.text("plot.script");
}

}  // namespace dilatant::analysis
