#pragma once
// The engine's only contact with TBB: an owned task arena and a loop over
// fixed-size chunks. Chunk boundaries depend on the problem size alone, never on
// the thread count, and each chunk writes only its own outputs, so results are the
// same bytes for any number of threads.
#include <algorithm>
#include <cstddef>
#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace dilatant {

class Scheduler {
 public:
  explicit Scheduler(int threads) : threads_(std::max(1, threads)) {
    // TBB caps its workers at the core count; lift the cap so that asking for more
    // threads than cores really runs them (the determinism tests do).
    if (threads_ > tbb::this_task_arena::max_concurrency())
      more_workers_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                            static_cast<std::size_t>(threads_));
    arena_.initialize(threads_);
  }

  int threads() const { return threads_; }

  /// Calls body(begin, end) for [0, n) cut into chunks of `chunk` items.
  template <class Body>
  void for_chunks(std::size_t n, std::size_t chunk, const Body& body) {
    if (n == 0) return;
    tbb::simple_partitioner any_thread;
    for_each_index((n + chunk - 1) / chunk, [&](std::size_t c) { body(c * chunk, std::min(n, (c + 1) * chunk)); },
                   any_thread);
  }

  /// Calls body(t) for the force tasks t in [0, n), each thread taking the tasks it
  /// took at the previous call with the same n where it can (TBB's affinity
  /// partitioner): a task's particles were integrated by the thread that summed their
  /// forces, so their lines are still in that core's caches, not the other's.
  template <class Body>
  void for_tasks(std::size_t n, const Body& body) {
    for_each_index(n, body, *task_affinity_);
  }

 private:
  /// body(i) for i in [0, n), one index per TBB task, placed by `partitioner`.
  template <class Body, class Partitioner>
  void for_each_index(std::size_t n, const Body& body, Partitioner& partitioner) {
    if (n <= 1 || threads_ == 1) {
      for (std::size_t i = 0; i < n; ++i) body(i);
      return;
    }
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, n, 1),
          [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
          },
          partitioner);
    });
  }

  int threads_;
  std::unique_ptr<tbb::global_control> more_workers_;
  tbb::task_arena arena_;  // initialised in the constructor, after the cap is lifted
  // Which thread ran which task at the last for_tasks (held by pointer: TBB's
  // partitioners cannot move, and a Simulation can).
  std::unique_ptr<tbb::affinity_partitioner> task_affinity_ = std::make_unique<tbb::affinity_partitioner>();
};

}  // namespace dilatant
