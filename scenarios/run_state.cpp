#include "dilatant/scenarios/run_state.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dilatant/engine/error.hpp"

namespace dilatant {

double RunState::get(const std::string& key) const {
  auto it = numbers_.find(key);
  if (it == numbers_.end()) throw SimulationError(source_ + ": run state has no value '" + key + "'");
  return it->second;
}

int64_t RunState::get_int(const std::string& key) const {
  auto it = integers_.find(key);
  if (it == integers_.end()) throw SimulationError(source_ + ": run state has no integer '" + key + "'");
  return it->second;
}

void RunState::set_vec(const std::string& key, const Vec3d& v) {
  set(key + ".x", v.x), set(key + ".y", v.y), set(key + ".z", v.z);
}
Vec3d RunState::get_vec(const std::string& key) const { return {get(key + ".x"), get(key + ".y"), get(key + ".z")}; }

void RunState::set_domain(const Domain& d, const Vec3d& gravity) {
  set_vec("domain.lo", d.lo);
  set_vec("domain.hi", d.hi);
  for (int a = 0; a < 3; ++a) set_int("domain.periodic." + std::to_string(a), d.periodic[static_cast<std::size_t>(a)]);
  set_vec("gravity", gravity);
}

Domain RunState::domain() const {
  Domain d;
  d.lo = get_vec("domain.lo");
  d.hi = get_vec("domain.hi");
  for (int a = 0; a < 3; ++a) d.periodic[static_cast<std::size_t>(a)] = get_int("domain.periodic." + std::to_string(a)) != 0;
  return d;
}

Vec3d RunState::gravity() const { return get_vec("gravity"); }

void RunState::set_walls(const std::vector<Wall>& walls) {
  set_int("walls", static_cast<int64_t>(walls.size()));
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall& w = walls[k];
    const std::string p = "wall." + std::to_string(k);
    set_int(p + ".shape", static_cast<int64_t>(w.shape));
    set_vec(p + ".origin", w.origin);
    set_vec(p + ".normal", w.normal);
    set_vec(p + ".edge_a", w.edge_a);
    set_vec(p + ".edge_b", w.edge_b);
    set_vec(p + ".velocity", w.velocity);
    set_int(p + ".translates", w.translates);
    set_int(p + ".material", w.material);
  }
}

std::vector<Wall> RunState::walls() const {
  std::vector<Wall> walls(static_cast<std::size_t>(get_int("walls")));
  for (std::size_t k = 0; k < walls.size(); ++k) {
    Wall& w = walls[k];
    const std::string p = "wall." + std::to_string(k);
    w.shape = static_cast<Wall::Shape>(get_int(p + ".shape"));
    w.origin = get_vec(p + ".origin");
    w.normal = get_vec(p + ".normal");
    w.edge_a = get_vec(p + ".edge_a");
    w.edge_b = get_vec(p + ".edge_b");
    w.velocity = get_vec(p + ".velocity");
    w.translates = get_int(p + ".translates") != 0;
    w.material = static_cast<int>(get_int(p + ".material"));
  }
  return walls;
}

void RunState::save(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw SimulationError(tmp + ": cannot write run state");
  std::fprintf(f, "# dilatant run state: key, then a hex float (f) or an integer (i)\n");
  for (const auto& [k, v] : numbers_) std::fprintf(f, "%s f %a\n", k.c_str(), v);
  for (const auto& [k, v] : integers_) std::fprintf(f, "%s i %lld\n", k.c_str(), static_cast<long long>(v));
  if (std::fclose(f) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw SimulationError(path + ": writing the run state failed");
}

RunState RunState::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SimulationError(path + ": cannot open run state");
  RunState s;
  s.source_ = path;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string key, kind, value;
    if (!(row >> key >> kind >> value) || (kind != "f" && kind != "i"))
      throw SimulationError(path + ":" + std::to_string(n) + ": corrupt run state line");
    char* end = nullptr;
    if (kind == "f") s.numbers_[key] = std::strtod(value.c_str(), &end);
    else s.integers_[key] = std::strtoll(value.c_str(), &end, 10);
    if (!end || *end != '\0') throw SimulationError(path + ":" + std::to_string(n) + ": corrupt number");
  }
  return s;
}

}  // namespace dilatant
