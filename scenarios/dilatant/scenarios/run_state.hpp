#pragma once
// The small text file a checkpoint carries beside the engine's binary checkpoint:
// the set-up a Simulation is constructed from (domain, gravity, walls) and the
// runner's and scenario's counters, and the physics keys of the run's config (a
// resume refuses a changed one). Doubles are stored as hex floats, so they read
// back bit for bit; a checksum line ends the file.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/wall.hpp"

namespace dilatant {

class RunState {
 public:
  void set(const std::string& key, double v) { numbers_[key] = v; }
  void set_int(const std::string& key, int64_t v) { integers_[key] = v; }
  double get(const std::string& key) const;
  int64_t get_int(const std::string& key) const;
  /// The same, checked to lie in [lo, hi] (a corrupt file is an error naming it).
  int64_t get_int(const std::string& key, int64_t lo, int64_t hi) const;
  void set_text(const std::string& key, const std::string& v) { texts_[key] = v; }  // one line
  const std::string& get_text(const std::string& key) const;
  const std::map<std::string, std::string>& texts() const { return texts_; }
  bool has(const std::string& key) const {
    return numbers_.count(key) || integers_.count(key) || texts_.count(key);
  }

  void set_domain(const Domain& d, const Vec3d& gravity);
  Domain domain() const;
  Vec3d gravity() const;
  void set_walls(const std::vector<Wall>& walls);
  std::vector<Wall> walls() const;

  /// Atomic: writes path.tmp and renames it; the last line is a checksum of the
  /// others. Throws InputError (IoError when writing fails).
  void save(const std::string& path) const;
  static RunState load(const std::string& path);
  /// The text of a state file; `path` names it in messages.
  static RunState parse(const std::string& text, const std::string& path);

 private:
  void set_vec(const std::string& key, const Vec3d& v);
  Vec3d get_vec(const std::string& key) const;
  std::map<std::string, double> numbers_;
  std::map<std::string, int64_t> integers_;
  std::map<std::string, std::string> texts_;
  std::string source_;
};

}  // namespace dilatant
