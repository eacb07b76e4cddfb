#pragma once
// The small text file a checkpoint carries beside the engine's binary checkpoint:
// the set-up a Simulation is constructed from (domain, gravity, walls) and the
// runner's and scenario's counters. Doubles are stored as hex floats, so they read
// back bit for bit.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dilatant/engine/simulation.hpp"

namespace dilatant {

class RunState {
 public:
  void set(const std::string& key, double v) { numbers_[key] = v; }
  void set_int(const std::string& key, int64_t v) { integers_[key] = v; }
  double get(const std::string& key) const;
  int64_t get_int(const std::string& key) const;
  bool has(const std::string& key) const { return numbers_.count(key) || integers_.count(key); }

  void set_domain(const Domain& d, const Vec3d& gravity);
  Domain domain() const;
  Vec3d gravity() const;
  void set_walls(const std::vector<Wall>& walls);
  std::vector<Wall> walls() const;

  /// Atomic: writes path.tmp and renames it. Throws SimulationError.
  void save(const std::string& path) const;
  static RunState load(const std::string& path);

 private:
  void set_vec(const std::string& key, const Vec3d& v);
  Vec3d get_vec(const std::string& key) const;
  std::map<std::string, double> numbers_;
  std::map<std::string, int64_t> integers_;
  std::string source_;
};

}  // namespace dilatant
