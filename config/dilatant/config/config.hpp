#pragma once
// The one configuration type of every program (the scenario executables and
// dilatant-analyze): a schema of typed keys (dotted
// names "section.key", SI units, a default and an allowed range each), values read
// from TOML files and `--set key=value` assignments, and the resolved TOML written
// beside the results. Every rejection is a ConfigError naming the source (file or
// "--set"), the key, the value and what is allowed.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "dilatant/common/error.hpp"
#include "dilatant/common/vec3.hpp"

namespace dilatant {

/// A rejected key or value: the file (or "--set"), the key and the value are in
/// where() as well as in the message.
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

/// A length for error messages: "9.6 mm" (four significant digits).
std::string millimetres(double metres);

/// A planar wall of the generic box: a point of the plane, its normal, its velocity.
struct PlaneWallSpec {
  Vec3d point{0, 0, 0};     // m
  Vec3d normal{0, 0, 1};    // -
  Vec3d velocity{0, 0, 0};  // m/s
  bool translates = false;  // true: the plane moves; false: it slides (surface velocity only)
};

using Real3 = std::array<double, 3>;
using Bool3 = std::array<bool, 3>;
using ConfigValue = std::variant<double, int64_t, bool, std::string, Real3, Bool3, std::vector<PlaneWallSpec>>;

/// Allowed interval of a number; open ends exclude the bound.
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  static Range any() { return {}; }
  static Range positive() { return {0, 1e308, true, false}; }
  static Range non_negative() { return {0, 1e308, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  bool contains(double v) const;
  std::string describe() const;
};

struct ConfigKey {
  std::string name;  // "section.key"
  ConfigValue value;
  std::string unit;  // "m", "s", "Pa", "1", ... shown in the resolved TOML
  std::string help;
  Range range;
  std::vector<std::string> choices;  // text keys: the allowed words (empty: any text)
  std::string source = "default";    // where the value came from: a file, "--set", "--steps", ...
};

class Config {
 public:
  // Declaring keys (scenario set-up). Redeclaring a key replaces its default.
  void add_real(const std::string& name, double value, const std::string& unit, const std::string& help,
                Range range = Range::any());
  void add_integer(const std::string& name, int64_t value, const std::string& help, Range range = Range::any());
  void add_bool(const std::string& name, bool value, const std::string& help);
  void add_text(const std::string& name, const std::string& value, const std::string& help,
                std::vector<std::string> choices = {});
  void add_real3(const std::string& name, Real3 value, const std::string& unit, const std::string& help);
  void add_bool3(const std::string& name, Bool3 value, const std::string& help);
  void add_walls(const std::string& name, const std::string& help);
  /// Changes a declared key's default (a scenario's own value for a common key).
  void set_default(const std::string& name, ConfigValue value);

  // Reading values: whole files, or "key=value" (value in TOML syntax; bare words for text keys).
  void load_file(const std::string& path);
  void load_text(const std::string& toml_text, const std::string& source);
  void assign(const std::string& assignment, const std::string& source = "--set");
  void assign_value(const std::string& name, ConfigValue value, const std::string& source);

  bool has(const std::string& name) const { return keys_.count(name) != 0; }
  double real(const std::string& name) const { return get<double>(name); }
  int64_t integer(const std::string& name) const { return get<int64_t>(name); }
  bool boolean(const std::string& name) const { return get<bool>(name); }
  const std::string& text(const std::string& name) const { return get<std::string>(name); }
  Real3 real3(const std::string& name) const { return get<Real3>(name); }
  Bool3 bool3(const std::string& name) const { return get<Bool3>(name); }
  const std::vector<PlaneWallSpec>& walls(const std::string& name) const { return get<std::vector<PlaneWallSpec>>(name); }
  const ConfigValue& value(const std::string& name) const;
  /// Where a key's value came from, for messages about values that conflict.
  const std::string& source_of(const std::string& name) const;
  /// "SOURCE: key 'NAME' = VALUE: " -- the start of every message about one value.
  std::string describe(const std::string& name) const;
  const std::map<std::string, ConfigKey>& keys() const { return keys_; }

  /// Every key with its value, unit and help, as TOML that load_text reads back exactly.
  std::string to_toml() const;

 private:
  template <class T> const T& get(const std::string& name) const;
  void declare(ConfigKey key);
  void check(const ConfigKey& key, const ConfigValue& v, const std::string& source) const;

  std::map<std::string, ConfigKey> keys_;
};

template <class T>
const T& Config::get(const std::string& name) const {
  const ConfigValue& v = value(name);
  if (!std::holds_alternative<T>(v)) throw ConfigError("internal: config key '" + name + "' has another type");
  return std::get<T>(v);
}

/// Text of a value as the resolved TOML shows it (numbers at full precision).
std::string to_toml_value(const ConfigValue& v);

}  // namespace dilatant
