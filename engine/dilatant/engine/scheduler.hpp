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
    const std::size_t chunks = (n + chunk - 1) / chunk;
    auto run_chunk = [&](std::size_t c) { body(c * chunk, std::min(n, (c + 1) * chunk)); };
    if (chunks == 1 || threads_ == 1) {
      for (std::size_t c = 0; c < chunks; ++c) run_chunk(c);
      return;
    }
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, chunks, 1),
          [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t c = r.begin(); c != r.end(); ++c) run_chunk(c);
          },
          tbb::simple_partitioner());
    });
  }

  /// Calls body(t) for the force tasks t in [0, n), each thread taking the tasks it
  /// took at the previous call with the same n where it can (TBB's affinity
  /// partitioner): a task's particles were integrated by the thread that summed their
  /// forces, so their lines are still in that core's caches, not the other's.
  template <class Body>
  void for_tasks(std::size_t n, const Body& body) {
    if (n == 0) return;
    if (n == 1 || threads_ == 1) {
      for (std::size_t t = 0; t < n; ++t) body(t);
      return;
    }
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, n, 1),
          [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t t = r.begin(); t != r.end(); ++t) body(t);
          },
          *task_affinity_);
    });
  }

 private:
  int threads_;
  std::unique_ptr<tbb::global_control> more_workers_;
  tbb::task_arena arena_;  // initialised in the constructor, after the cap is lifted
  // Which thread ran which task at the last for_tasks (held by pointer: TBB's
  // partitioners cannot move, and a Simulation can).
  std::unique_ptr<tbb::affinity_partitioner> task_affinity_ = std::make_unique<tbb::affinity_partitioner>();
};

}  // namespace dilatant
