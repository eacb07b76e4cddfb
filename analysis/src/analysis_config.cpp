#include "dilatant/analysis/analysis_config.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <toml++/toml.h>

namespace dilatant::analysis {

FrameWindow FrameWindow::parse(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) throw std::invalid_argument("window '" + text + "' is not first:last");
  FrameWindow w;
  const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  try {
    if (!a.empty()) w.first = std::stoll(a);
    if (!b.empty()) w.last = std::stoll(b);
  } catch (const std::exception&) {
    throw std::invalid_argument("window '" + text + "': first and last must be integers");
  }
  return w;
}

std::pair<std::size_t, std::size_t> FrameWindow::resolve(std::size_t frame_count) const {
  const auto n = static_cast<long long>(frame_count);
  auto clamp_index = [n](long long k) { return std::max(0LL, std::min(n, k < 0 ? n + k : k)); };
  const long long a = clamp_index(first), b = last ? clamp_index(*last) : n;
  return {static_cast<std::size_t>(a), static_cast<std::size_t>(std::max(a, b))};
}

ContactWeight parse_contact_weight(const std::string& text) {
  if (text == "line") return ContactWeight::line_integral;
  if (text == "point") return ContactWeight::contact_point;
  throw std::invalid_argument("contact stress weight '" + text + "' is not 'line' or 'point'");
}

namespace {

// Checks that a table has only known keys, so a typo is an error, not a silent default.
void check_keys(const toml::table& table, const std::string& where, const std::set<std::string>& known) {
  for (const auto& [key, value] : table) {
    if (known.count(std::string(key.str())) == 0) {
      throw std::invalid_argument("config: unknown key '" + std::string(key.str()) + "' in [" + where + "]");
    }
  }
}

template <class T>
void read(const toml::table& t, const char* key, T& into) {
  if (const auto v = t[key].value<T>()) into = *v;
}
template <class T>
void read(const toml::table& t, const char* key, std::optional<T>& into) {
  if (const auto v = t[key].value<T>()) into = *v;
}

}  // namespace

void load_toml_config(const std::string& path, AnalysisConfig& c) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument("config " + path + ": " + std::string(e.description()));
  }
  check_keys(root, "root", {"analysis", "layered", "hopper", "fit", "plot"});
  if (const toml::table* a = root["analysis"].as_table()) {
    check_keys(*a, "analysis", {"layout", "cutoff_diameters", "cutoff", "contact_stress", "window", "threads"});
    read(*a, "layout", c.layout);
    read(*a, "cutoff_diameters", c.cutoff_diameters);
    read(*a, "cutoff", c.cutoff);
    if (const auto w = (*a)["contact_stress"].value<std::string>()) c.contact_weight = parse_contact_weight(*w);
    if (const auto w = (*a)["window"].value<std::string>()) c.window = FrameWindow::parse(*w);
    read(*a, "threads", c.threads);
  }
  if (const toml::table* l = root["layered"].as_table()) {
    check_keys(*l, "layered", {"positions", "points_x", "points_y", "z_min", "z_max", "wall_clearance_radii"});
    if (const auto v = (*l)["positions"].value<std::int64_t>()) c.layered.positions = static_cast<std::size_t>(*v);
    read(*l, "points_x", c.layered.points_x);
    read(*l, "points_y", c.layered.points_y);
    read(*l, "z_min", c.layered.z_min);
    read(*l, "z_max", c.layered.z_max);
    read(*l, "wall_clearance_radii", c.layered.wall_clearance_radii);
  }
  if (const toml::table* h = root["hopper"].as_table()) {
    check_keys(*h, "hopper", {"positions", "points_y", "x_axis", "outlet_z", "z_from", "z_to"});
    if (const auto v = (*h)["positions"].value<std::int64_t>()) c.hopper.positions = static_cast<std::size_t>(*v);
    read(*h, "points_y", c.hopper.points_y);
    read(*h, "x_axis", c.hopper.x_axis);
    read(*h, "outlet_z", c.hopper.outlet_z);
    read(*h, "z_from", c.hopper.z_from);
    read(*h, "z_to", c.hopper.z_to);
  }
  if (const toml::table* f = root["fit"].as_table()) {
    check_keys(*f, "fit", {"I_min", "I_max", "bootstrap", "seed", "reference"});
    read(*f, "I_min", c.fit_I_min);
    read(*f, "I_max", c.fit_I_max);
    if (const auto v = (*f)["bootstrap"].value<std::int64_t>()) c.bootstrap.replicates = static_cast<std::size_t>(*v);
    if (const auto v = (*f)["seed"].value<std::int64_t>()) c.bootstrap.seed = static_cast<std::uint64_t>(*v);
    read(*f, "reference", c.reference_fits);
  }
  if (const toml::table* p = root["plot"].as_table()) {
    check_keys(*p, "plot", {"enabled", "python", "script"});
    read(*p, "enabled", c.plot);
    read(*p, "python", c.python);
    read(*p, "script", c.plot_script);
  }
}

namespace {
void check_count(const char* what, long double value, long double lo, long double hi) {
  if (value < lo || value > hi) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " = %.0Lf: allowed %.0Lf to %.0Lf", value, lo, hi);
    throw std::invalid_argument(std::string(what) + buf);
  }
}
void check_real(const char* what, double value, bool positive) {
  if (!std::isfinite(value) || (positive ? !(value > 0) : value < 0))
    throw std::invalid_argument(std::string(what) + " = " + std::to_string(value) + ": must be a finite " +
                                (positive ? "positive" : "non-negative") + " number");
}
}  // namespace

void validate(const AnalysisConfig& c) {
  // Each position costs a profile row and its points' kernel sums; 100,000 is far
  // beyond any resolution the kernel width allows, and keeps the arrays small.
  check_count("--positions ([layered] positions)", c.layered.positions, 1, 100000);
  check_count("--positions ([hopper] positions)", c.hopper.positions, 1, 100000);
  check_count("[layered] points_x", c.layered.points_x, 1, 1000);
  check_count("[layered] points_y", c.layered.points_y, 1, 1000);
  check_count("[hopper] points_y", c.hopper.points_y, 1, 1000);
  // Replicates are kept to take their spread: 1e6 is 1000 times the default.
  check_count("--bootstrap ([fit] bootstrap)", c.bootstrap.replicates, 0, 1000000);
  check_count("--threads", c.threads, 0, 1024);
  check_real("--cutoff-diameters", c.cutoff_diameters, true);
  if (c.cutoff) check_real("--cutoff", *c.cutoff, true);
  check_real("[layered] wall_clearance_radii", c.layered.wall_clearance_radii, false);
  for (const auto& z : {c.layered.z_min, c.layered.z_max})
    if (z && !std::isfinite(*z)) throw std::invalid_argument("--z-range ([layered] z_min, z_max) must be finite");
}

}  // namespace dilatant::analysis
