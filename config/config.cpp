#include "dilatant/config/config.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <system_error>
#include <toml++/toml.h>
#include <type_traits>
#include <utility>
#include <vector>

namespace dilatant {

std::string millimetres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g mm", metres * 1e3);
  return buf;
}

namespace {

std::string shortest_exact(double v) {
  // The shortest decimal that reads back to the same double: readable and exact.
  char buf[40];
  if (std::abs(v) < 1e9 && v == std::floor(v)) {  // whole numbers as 2500.0, not 2.5e+03
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
  }
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // a TOML float, not an integer
  return s;
}

std::string vec_text(const Vec3d& v) {
  return "[" + shortest_exact(v.x) + ", " + shortest_exact(v.y) + ", " + shortest_exact(v.z) + "]";
}

std::string node_text(const toml::node& n) {
  std::ostringstream s;
  n.visit([&](const auto& x) { s << x; });
  return s.str();
}

const char* type_name(const ConfigValue& v) {
  switch (v.index()) {
    case 0: return "a number";
    case 1: return "an integer";
    case 2: return "true or false";
    case 3: return "a string";
    case 4: return "an array of 3 numbers";
    case 5: return "an array of 3 booleans";
    default: return "an array of wall tables {point = [x,y,z], normal = [x,y,z], velocity = [x,y,z], translates = bool}";
  }
}

std::string section_of(const std::string& name) {
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? std::string() : name.substr(0, dot);
}

bool number_of(const toml::node& n, double& out) {
  if (auto f = n.as_floating_point()) return out = f->get(), true;
  if (auto i = n.as_integer()) return out = static_cast<double>(i->get()), true;
  return false;
}

bool vec_of(const toml::node* n, Vec3d& out) {
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a || a->size() != 3) return false;
  double c[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const toml::node* e = a->get(k);
    if (!e || !number_of(*e, c[k])) return false;
  }
  out = {c[0], c[1], c[2]};
  return true;
}

// Converts node to the type of `like`; false when it has another type.
bool convert(const toml::node& n, const ConfigValue& like, ConfigValue& out) {
  switch (like.index()) {
    case 0: {
      double d;
      if (!number_of(n, d)) return false;
      out = d;
      return true;
    }
    case 1:
      if (auto i = n.as_integer()) return out = i->get(), true;
      return false;
    case 2:
      if (auto b = n.as_boolean()) return out = b->get(), true;
      return false;
    case 3:
      if (auto s = n.as_string()) return out = s->get(), true;
      return false;
    case 4: {
      Vec3d v;
      if (!vec_of(&n, v)) return false;
      out = Real3{v.x, v.y, v.z};
      return true;
    }
    case 5: {
      const toml::array* a = n.as_array();
      if (!a || a->size() != 3) return false;
      Bool3 b{};
      for (std::size_t k = 0; k < 3; ++k) {
        const toml::node* item = a->get(k);
        auto e = item ? item->as_boolean() : nullptr;
        if (!e) return false;
        b[k] = e->get();
      }
      out = b;
      return true;
    }
    default: {
      const toml::array* a = n.as_array();
      if (!a) return false;
      std::vector<PlaneWallSpec> walls;
      for (const toml::node& e : *a) {
        const toml::table* t = e.as_table();
        if (!t) return false;
        PlaneWallSpec w;
        for (const auto& [k, v] : *t) {
          const std::string key(k.str());
          const bool ok = key == "point"      ? vec_of(&v, w.point)
                          : key == "normal"   ? vec_of(&v, w.normal)
                          : key == "velocity" ? vec_of(&v, w.velocity)
                          : key == "translates" && v.is_boolean() ? (w.translates = v.as_boolean()->get(), true)
                                                                   : false;
          if (!ok) return false;
        }
        if (!t->contains("point") || !t->contains("normal")) return false;
        walls.push_back(w);
      }
      out = walls;
      return true;
    }
  }
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  return hi_open ? v < hi : v <= hi;
}

std::string Range::describe() const {
  const bool no_lo = lo <= -1e308, no_hi = hi >= 1e308;
  if (no_lo && no_hi) return "any finite number";
  if (no_hi) return (lo_open ? "> " : ">= ") + shortest_exact(lo);
  if (no_lo) return (hi_open ? "< " : "<= ") + shortest_exact(hi);
  return std::string(lo_open ? "(" : "[") + shortest_exact(lo) + ", " + shortest_exact(hi) + (hi_open ? ")" : "]");
}

std::string to_toml_value(const ConfigValue& v) {
  switch (v.index()) {
    case 0: return shortest_exact(std::get<double>(v));
    case 1: return std::to_string(std::get<int64_t>(v));
    case 2: return std::get<bool>(v) ? "true" : "false";
    case 3: {
      std::ostringstream s;
      s << toml::value<std::string>(std::get<std::string>(v));  // quoted and escaped
      return s.str();
    }
    case 4: {
      const Real3& a = std::get<Real3>(v);
      return vec_text({a[0], a[1], a[2]});
    }
    case 5: {
      const Bool3& b = std::get<Bool3>(v);
      return std::string("[") + (b[0] ? "true" : "false") + ", " + (b[1] ? "true" : "false") + ", " +
             (b[2] ? "true" : "false") + "]";
    }
    default: {
      std::string s = "[";
      for (const PlaneWallSpec& w : std::get<std::vector<PlaneWallSpec>>(v)) {
        if (s.size() > 1) s += ", ";
        s += "{point = " + vec_text(w.point) + ", normal = " + vec_text(w.normal) + ", velocity = " +
             vec_text(w.velocity) + ", translates = " + (w.translates ? "true" : "false") + "}";
      }
      return s + "]";
    }
  }
}

void Config::declare(ConfigKey key) {
  const std::string name = key.name;
  keys_[name] = std::move(key);
}

void Config::add_real(const std::string& name, double value, const std::string& unit, const std::string& help,
                      Range range) {
  declare({name, value, unit, help, range, {}});
}
void Config::add_integer(const std::string& name, int64_t value, const std::string& help, Range range) {
  declare({name, value, "1", help, range, {}});
}
void Config::add_bool(const std::string& name, bool value, const std::string& help) {
  declare({name, value, "", help, Range::any(), {}});
}
void Config::add_text(const std::string& name, const std::string& value, const std::string& help,
                      std::vector<std::string> choices) {
  declare({name, value, "", help, Range::any(), std::move(choices)});
}
void Config::add_real3(const std::string& name, Real3 value, const std::string& unit, const std::string& help) {
  declare({name, value, unit, help, Range::any(), {}});
}
void Config::add_bool3(const std::string& name, Bool3 value, const std::string& help) {
  declare({name, value, "", help, Range::any(), {}});
}
void Config::add_walls(const std::string& name, const std::string& help) {
  declare({name, std::vector<PlaneWallSpec>{}, "m, m/s", help, Range::any(), {}});
}

void Config::set_default(const std::string& name, ConfigValue value) {
  auto it = keys_.find(name);
  if (it == keys_.end()) throw ConfigError("internal: no config key '" + name + "' to change the default of");
  it->second.value = std::move(value);
}

const ConfigValue& Config::value(const std::string& name) const {
  auto it = keys_.find(name);
  if (it == keys_.end()) throw ConfigError("internal: no config key '" + name + "'");
  return it->second.value;
}

const std::string& Config::source_of(const std::string& name) const {
  value(name);  // throws for unknown names
  return keys_.at(name).source;
}

std::string Config::describe(const std::string& name) const {
  return source_of(name) + ": key '" + name + "' = " + to_toml_value(value(name)) + ": ";
}

void Config::check(const ConfigKey& key, const ConfigValue& v, const std::string& source) const {
  const std::string where = source + ": key '" + key.name + "' = " + to_toml_value(v) + ": ";
  const InputError::Where at{source, key.name, 0, to_toml_value(v)};
  double number = 0;
  if (std::holds_alternative<double>(v)) number = std::get<double>(v);
  if (std::holds_alternative<int64_t>(v)) number = static_cast<double>(std::get<int64_t>(v));
  if ((v.index() == 0 || v.index() == 1) && !key.range.contains(number)) {
    // Integer keys read as counts ("an integer from 1 to 1024"), not as real intervals.
    const Range& r = key.range;
    if (v.index() == 1 && !r.lo_open && !r.hi_open && r.lo > -1e308 && r.hi < 1e308)
      throw ConfigError(where + key.help + " must be an integer from " + std::to_string(std::llround(r.lo)) +
                        " to " + std::to_string(std::llround(r.hi)), at);
    if (v.index() == 1 && !r.lo_open && r.lo > -1e308 && r.hi >= 1e308)
      throw ConfigError(where + key.help + " must be an integer >= " + std::to_string(std::llround(r.lo)) +
                        ", got " + to_toml_value(v), at);
    throw ConfigError(where + key.help + " must be " + r.describe() +
                      (key.unit.empty() || key.unit == "1" ? "" : " " + key.unit), at);
  }
  if (v.index() == 4) {
    for (double c : std::get<Real3>(v))
      if (!std::isfinite(c)) throw ConfigError(where + "components must be finite numbers", at);
  }
  if (auto s = std::get_if<std::string>(&v); s && !key.choices.empty()) {
    bool ok = false;
    std::string list;
    for (const std::string& c : key.choices) ok |= c == *s, list += (list.empty() ? "" : ", ") + c;
    if (!ok) throw ConfigError(where + "allowed: " + list, at);
  }
  if (auto w = std::get_if<std::vector<PlaneWallSpec>>(&v)) {
    for (const PlaneWallSpec& p : *w) {
      for (const Vec3d& c : {p.point, p.normal, p.velocity})
        if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)))
          throw ConfigError(where + "a wall's point, normal and velocity must be finite numbers", at);
      if (p.normal.x == 0 && p.normal.y == 0 && p.normal.z == 0)
        throw ConfigError(where + "a wall normal must not be zero", at);
    }
  }
}

void Config::assign_value(const std::string& name, ConfigValue v, const std::string& source) {
  auto it = keys_.find(name);
  if (it == keys_.end()) {
    const std::string section = section_of(name);
    std::string known;
    for (const auto& [k, key] : keys_)
      if (section_of(k) == section) known += (known.empty() ? "" : ", ") + k;
    throw ConfigError(source + ": unknown key '" + name + "'" +
                      (known.empty() ? " (no such section; sections: " : " (known keys here: ") +
                      (known.empty() ? [&] {
                        std::string s, last;
                        for (const auto& kv : keys_) {
                          const std::string sec = section_of(kv.first);
                          if (sec != last) s += (s.empty() ? "" : ", ") + sec, last = sec;
                        }
                        return s;
                      }()
                                     : known) +
                      ")");
  }
  if (v.index() != it->second.value.index())
    throw ConfigError(source + ": key '" + name + "' = " + to_toml_value(v) + ": expected " +
                      type_name(it->second.value));
  check(it->second, v, source);
  it->second.value = std::move(v);
  it->second.source = source;
}

void Config::load_text(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw ConfigError(source + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                      ": not valid TOML: " + std::string(e.description()));
  }
  // Depth-first over the tables; every leaf (and every wall list) is one key.
  std::vector<std::pair<std::string, const toml::table*>> stack{{"", &root}};
  while (!stack.empty()) {
    auto [prefix, table] = stack.back();
    stack.pop_back();
    for (const auto& [k, node] : *table) {
      const std::string name = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      auto it = keys_.find(name);
      if (node.is_table() && it == keys_.end()) {
        stack.push_back({name, node.as_table()});
        continue;
      }
      if (it == keys_.end()) {
        // A section given as a value ("analysis = 3"): say so, not "unknown key".
        const std::string section = name + ".";
        const auto first = keys_.lower_bound(section);
        if (first != keys_.end() && first->first.compare(0, section.size(), section) == 0)
          throw ConfigError(source + ": '" + name + "' must be a table ([" + name + "])",
                            {source, name, 0, node_text(node)});
        assign_value(name, std::string(), source);  // throws: unknown key
      }
      ConfigValue v;
      if (!convert(node, it->second.value, v))
        throw ConfigError(source + ": key '" + name + "' = " + node_text(node) + ": expected " +
                          type_name(it->second.value));
      assign_value(name, std::move(v), source);
    }
  }
}

void Config::load_file(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error))
    throw ConfigError(path + ": not a regular file (a directory?); --config takes a TOML file");
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw ConfigError(path + ": cannot open config file");
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw ConfigError(path + ": cannot read config file");
  load_text(text, path);
}

void Config::assign(const std::string& assignment, const std::string& source) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(source + " '" + assignment + "': expected key=value, e.g. material.restitution=0.1");
  auto trim = [](std::string s) {
    const std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  const std::string name = trim(assignment.substr(0, eq));
  const std::string text = trim(assignment.substr(eq + 1));
  auto it = keys_.find(name);
  if (it == keys_.end()) assign_value(name, std::string(), source);  // throws: unknown key
  toml::table t;
  try {
    t = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    // A bare word is a string for text keys (--set contact.model=hertz).
    if (std::holds_alternative<std::string>(it->second.value)) return assign_value(name, text, source);
    throw ConfigError(source + ": key '" + name + "' = " + text + ": expected " + type_name(it->second.value));
  }
  ConfigValue v;
  if (!convert(*t.get("v"), it->second.value, v))
    throw ConfigError(source + ": key '" + name + "' = " + text + ": expected " + type_name(it->second.value));
  assign_value(name, std::move(v), source);
}

std::string Config::to_toml() const {
  std::string out = "# Resolved configuration: every key with its value. SI units (m, s, kg, Pa, N).\n";
  std::string section = "\x01";
  for (const auto& [name, key] : keys_) {
    const std::string sec = section_of(name);
    if (sec != section) {
      section = sec;
      out += "\n[" + sec + "]\n";
    }
    out += name.substr(sec.size() + 1) + " = " + to_toml_value(key.value);
    std::string note = key.unit.empty() || key.unit == "1" ? "" : "[" + key.unit + "] ";
    note += key.help;
    if (!key.choices.empty()) {
      note += " (";
      for (std::size_t c = 0; c < key.choices.size(); ++c) note += (c ? ", " : "") + key.choices[c];
      note += ")";
    }
    if (!note.empty()) out += "  # " + note;
    out += "\n";
  }
  return out;
}

}  // namespace dilatant
