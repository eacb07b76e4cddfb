#include "dilatant/analysis/analysis_config.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <type_traits>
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
void check_keys(const toml::table& table, const std::string& path, const std::string& where,
                const std::set<std::string>& known) {
  for (const auto& [key, value] : table) {
    if (known.count(std::string(key.str())) == 0) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      throw std::invalid_argument("config " + path + ": unknown key '" + std::string(key.str()) + "' in [" + where +
                                  "] (known: " + names + ")");
    }
  }
}

template <class T>
const char* kind_of() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else if constexpr (std::is_same_v<T, double>) return "a number";
  else if constexpr (std::is_same_v<T, int>) return "an integer from -2147483648 to 2147483647";
  else return "an integer";
}

// One section of a TOML file: its keys read by type. A key given with a value of the
// wrong type (a string for a number, 1e10 for a thread count) is an error naming the
// file, the key, the value and the type wanted, not a silent default.
class Section {
 public:
  Section(const toml::table& t, const std::string& path, const char* name) : t_(t), path_(path), name_(name) {}

  template <class T>
  std::optional<T> get(const char* key) const {
    const toml::node* node = t_.get(key);
    if (!node) return std::nullopt;
    if (const auto v = node->value<T>()) return v;
    fail(key, *node, kind_of<T>());
  }
  template <class T>
  void read(const char* key, T& into) const {
    if (const auto v = get<T>(key)) into = *v;
  }
  template <class T>
  void read(const char* key, std::optional<T>& into) const {
    if (const auto v = get<T>(key)) into = *v;
  }
  // A count: a non-negative integer (validate() checks its range).
  void read_count(const char* key, std::size_t& into) const {
    const auto v = get<std::int64_t>(key);
    if (!v) return;
    if (*v < 0) fail(key, *t_.get(key), "a non-negative integer");
    into = static_cast<std::size_t>(*v);
  }

 private:
  [[noreturn]] void fail(const char* key, const toml::node& node, const char* kind) const {
    std::ostringstream value;
    node.visit([&](const auto& n) { value << n; });
    throw std::invalid_argument("config " + path_ + ": [" + name_ + "] " + key + " = " + value.str() + ": must be " +
                                kind);
  }
  const toml::table& t_;
  const std::string& path_;
  std::string name_;
};

}  // namespace

void load_toml_config(const std::string& path, AnalysisConfig& c) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument("config " + path + ": " + std::string(e.description()));
  }
  check_keys(root, path, "root", {"analysis", "layered", "hopper", "fit", "plot"});
  for (const char* name : {"analysis", "layered", "hopper", "fit", "plot"})
    if (root.get(name) && !root[name].is_table())
      throw std::invalid_argument("config " + path + ": '" + name + "' must be a table ([" + name + "])");
  if (const toml::table* a = root["analysis"].as_table()) {
    check_keys(*a, path, "analysis", {"layout", "cutoff_diameters", "cutoff", "contact_stress", "window", "threads"});
    const Section s(*a, path, "analysis");
    s.read("layout", c.layout);
    s.read("cutoff_diameters", c.cutoff_diameters);
    s.read("cutoff", c.cutoff);
    if (const auto w = s.get<std::string>("contact_stress")) c.contact_weight = parse_contact_weight(*w);
    if (const auto w = s.get<std::string>("window")) c.window = FrameWindow::parse(*w);
    s.read("threads", c.threads);
  }
  if (const toml::table* l = root["layered"].as_table()) {
    check_keys(*l, path, "layered", {"positions", "points_x", "points_y", "z_min", "z_max", "wall_clearance_radii"});
    const Section s(*l, path, "layered");
    s.read_count("positions", c.layered.positions);
    s.read("points_x", c.layered.points_x);
    s.read("points_y", c.layered.points_y);
    s.read("z_min", c.layered.z_min);
    s.read("z_max", c.layered.z_max);
    s.read("wall_clearance_radii", c.layered.wall_clearance_radii);
  }
  if (const toml::table* h = root["hopper"].as_table()) {
    check_keys(*h, path, "hopper", {"positions", "points_y", "x_axis", "outlet_z", "z_from", "z_to"});
    const Section s(*h, path, "hopper");
    s.read_count("positions", c.hopper.positions);
    s.read("points_y", c.hopper.points_y);
    s.read("x_axis", c.hopper.x_axis);
    s.read("outlet_z", c.hopper.outlet_z);
    s.read("z_from", c.hopper.z_from);
    s.read("z_to", c.hopper.z_to);
  }
  if (const toml::table* f = root["fit"].as_table()) {
    check_keys(*f, path, "fit", {"I_min", "I_max", "bootstrap", "seed", "reference"});
    const Section s(*f, path, "fit");
    s.read("I_min", c.fit_I_min);
    s.read("I_max", c.fit_I_max);
    s.read_count("bootstrap", c.bootstrap.replicates);
    if (const auto v = s.get<std::int64_t>("seed")) c.bootstrap.seed = static_cast<std::uint64_t>(*v);
    s.read("reference", c.reference_fits);
  }
  if (const toml::table* p = root["plot"].as_table()) {
    check_keys(*p, path, "plot", {"enabled", "python", "script"});
    const Section s(*p, path, "plot");
    s.read("enabled", c.plot);
    s.read("python", c.python);
    s.read("script", c.plot_script);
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
