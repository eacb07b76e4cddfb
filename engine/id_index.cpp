#include "dilatant/engine/id_index.hpp"

#include <algorithm>
#include <string>

#include "dilatant/engine/error.hpp"

namespace dilatant {

namespace {

[[noreturn]] void used_twice(int64_t id) {
  throw SimulationError("particle id " + std::to_string(id) + " is used twice");
}

}  // namespace

void IdIndex::build(const int64_t* ids, std::size_t count) {
  int64_t largest = -1;
  for (std::size_t n = 0; n < count; ++n) {
    if (ids[n] < 0) throw SimulationError("particle ids must not be negative (got " + std::to_string(ids[n]) + ")");
    largest = std::max(largest, ids[n]);
  }
  direct_.clear();
  sorted_.clear();
  // A table by id costs 8 bytes per id up to the largest: at most 4 x the particles
  // (plus a little for tiny sets), else the sorted table (16 bytes per particle).
  const uint64_t direct_limit = 4 * static_cast<uint64_t>(count) + 1024;
  if (static_cast<uint64_t>(largest) < direct_limit) {
    direct_.assign(static_cast<std::size_t>(largest + 1), -1);
    for (std::size_t n = 0; n < count; ++n) {
      int64_t& slot = direct_[static_cast<std::size_t>(ids[n])];
      if (slot >= 0) used_twice(ids[n]);
      slot = static_cast<int64_t>(n);
    }
    return;
  }
  sorted_.reserve(count);
  for (std::size_t n = 0; n < count; ++n) sorted_.emplace_back(ids[n], static_cast<int64_t>(n));
  std::sort(sorted_.begin(), sorted_.end());
  const auto same_id = [](const auto& a, const auto& b) { return a.first == b.first; };
  if (const auto twice = std::adjacent_find(sorted_.begin(), sorted_.end(), same_id); twice != sorted_.end())
    used_twice(twice->first);
}

int64_t IdIndex::find_sorted(int64_t id) const {
  const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), id,
                                   [](const std::pair<int64_t, int64_t>& e, int64_t key) { return e.first < key; });
  return it != sorted_.end() && it->first == id ? it->second : -1;
}

}  // namespace dilatant
