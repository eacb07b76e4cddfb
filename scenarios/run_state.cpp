#include "dilatant/scenarios/run_state.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include "dilatant/common/error.hpp"
#include "dilatant/engine/binary_stream.hpp"

namespace dilatant {

double RunState::get(const std::string& key) const {
  auto it = numbers_.find(key);
  if (it == numbers_.end()) throw InputError(source_ + ": run state has no value '" + key + "'");
  return it->second;
}

int64_t RunState::get_int(const std::string& key) const {
  auto it = integers_.find(key);
  if (it == integers_.end()) throw InputError(source_ + ": run state has no integer '" + key + "'");
  return it->second;
}

int64_t RunState::get_int(const std::string& key, int64_t lo, int64_t hi) const {
  const int64_t v = get_int(key);
  if (v < lo || v > hi)
    throw InputError(source_ + ": corrupt run state: '" + key + "' = " + std::to_string(v) + ", allowed " +
                          std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

void RunState::set_vec(const std::string& key, const Vec3d& v) {
  set(key + ".x", v.x), set(key + ".y", v.y), set(key + ".z", v.z);
}
Vec3d RunState::get_vec(const std::string& key) const {
  const Vec3d v{get(key + ".x"), get(key + ".y"), get(key + ".z")};
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
    throw InputError(source_ + ": corrupt run state: '" + key + "' is not finite");
  return v;
}

const std::string& RunState::get_text(const std::string& key) const {
  auto it = texts_.find(key);
  if (it == texts_.end()) throw InputError(source_ + ": run state has no text '" + key + "'");
  return it->second;
}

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
  const Vec3d l = d.hi - d.lo;
  if (!(l.x > 0 && l.y > 0 && l.z > 0 && std::isfinite(l.x) && std::isfinite(l.y) && std::isfinite(l.z)))
    throw InputError(source_ + ": corrupt run state: the domain's hi must exceed its lo, finite");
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
  std::vector<Wall> walls(static_cast<std::size_t>(get_int("walls", 0, 1000000)));
  for (std::size_t k = 0; k < walls.size(); ++k) {
    Wall& w = walls[k];
    const std::string p = "wall." + std::to_string(k);
    w.shape = static_cast<Wall::Shape>(get_int(p + ".shape", 0, static_cast<int64_t>(Wall::Shape::rectangle)));
    w.origin = get_vec(p + ".origin");
    w.normal = get_vec(p + ".normal");
    w.edge_a = get_vec(p + ".edge_a");
    w.edge_b = get_vec(p + ".edge_b");
    w.velocity = get_vec(p + ".velocity");
    w.translates = get_int(p + ".translates") != 0;
    w.material = static_cast<int>(get_int(p + ".material", 0, 1 << 20));
  }
  return walls;
}

namespace {
// The last line, "# checksum HEX", covers every byte before it.
constexpr const char* checksum_tag = "# checksum ";

uint64_t text_checksum(const std::string& text) { return checkpoint_checksum(text.data(), text.size()); }
}  // namespace

void RunState::save(const std::string& path) const {
  std::string text = "# dilatant run state: key, then a hex float (f), an integer (i) or text (s)\n";
  char buf[64];
  for (const auto& [k, v] : numbers_) std::snprintf(buf, sizeof buf, " f %a\n", v), text += k + buf;
  for (const auto& [k, v] : integers_)
    std::snprintf(buf, sizeof buf, " i %lld\n", static_cast<long long>(v)), text += k + buf;
  for (const auto& [k, v] : texts_) text += k + " s " + v + "\n";
  std::snprintf(buf, sizeof buf, "%s%016llx\n", checksum_tag, static_cast<unsigned long long>(text_checksum(text)));
  text += buf;
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw IoError(tmp + ": cannot write run state");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !written || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw IoError(path + ": writing the run state failed");
}

RunState RunState::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open run state");
  std::ostringstream all;
  all << in.rdbuf();
  return parse(all.str(), path);
}

RunState RunState::parse(const std::string& text, const std::string& path) {
  const std::size_t tag = text.rfind(checksum_tag);
  if (tag == std::string::npos || (tag > 0 && text[tag - 1] != '\n'))
    throw InputError(path + ": corrupt run state (no checksum line)");
  const std::string stored = text.substr(tag + std::strlen(checksum_tag));
  char want[32];
  std::snprintf(want, sizeof want, "%016llx\n",
                static_cast<unsigned long long>(text_checksum(text.substr(0, tag))));
  if (stored != want) throw InputError(path + ": corrupt run state (checksum mismatch)");
  RunState s;
  s.source_ = path;
  std::istringstream in(text.substr(0, tag));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string key, kind, value;
    if (!(row >> key >> kind >> value) || (kind != "f" && kind != "i" && kind != "s"))
      throw InputError(path + ":" + std::to_string(n) + ": corrupt run state line");
    if (kind == "s") {
      s.texts_[key] = line.substr(key.size() + 3);
      continue;
    }
    char* end = nullptr;
    errno = 0;
    if (kind == "f") s.numbers_[key] = std::strtod(value.c_str(), &end);
    else s.integers_[key] = std::strtoll(value.c_str(), &end, 10);
    if (!end || *end != '\0' || errno == ERANGE)
      throw InputError(path + ":" + std::to_string(n) + ": corrupt number");
  }
  return s;
}

}  // namespace dilatant
