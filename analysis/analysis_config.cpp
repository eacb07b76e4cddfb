#include "dilatant/analysis/analysis_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <initializer_list>
#include <stdexcept>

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

const char* name_of(LayoutKind kind) { return kind == LayoutKind::hopper ? "hopper" : "layered"; }

LayoutKind layout_kind_from_name(const std::string& name) {
  for (LayoutKind k : {LayoutKind::layered, LayoutKind::hopper})
    if (name == name_of(k)) return k;
  throw std::invalid_argument("layout '" + name + "' is not layered or hopper");
}

ContactWeight parse_contact_weight(const std::string& text) {
  if (text == "line") return ContactWeight::line_integral;
  if (text == "point") return ContactWeight::contact_point;
  throw std::invalid_argument("contact stress weight '" + text + "' is not 'line' or 'point'");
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
