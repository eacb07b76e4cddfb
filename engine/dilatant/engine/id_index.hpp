#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dilatant {

/// Particle id -> index in the store, for any non-negative 64-bit id. Ids that are
/// about as dense as the particles (0..n or 1..n, the usual) are looked up in a table
/// indexed by id; sparser ones in a table of (id, index) sorted by id, searched by
/// bisection, so memory stays proportional to the particle count whatever the ids.
/// A lookup gives the same index either way: which table is used changes no result.
class IdIndex {
 public:
  /// Indexes `ids` (ids[n] is particle n's id). Throws SimulationError for a negative
  /// id or one used twice.
  void build(const int64_t* ids, std::size_t count);

  /// The index of the particle with this id, or -1 if there is none.
  int64_t find(int64_t id) const {
    if (!sorted_.empty() || direct_.empty()) return find_sorted(id);
    return id >= 0 && static_cast<uint64_t>(id) < direct_.size() ? direct_[static_cast<std::size_t>(id)] : -1;
  }

  /// Whether the ids were too sparse for the direct table (for tests).
  bool is_sorted_table() const { return !sorted_.empty(); }

 private:
  int64_t find_sorted(int64_t id) const;

  std::vector<int64_t> direct_;                       // by id; -1 where no particle has it
  std::vector<std::pair<int64_t, int64_t>> sorted_;  // (id, index), ascending id
};

}  // namespace dilatant
