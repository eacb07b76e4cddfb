#pragma once
// How the force pass is cut into tasks, derived from a built neighbour list: the
// tasks' particle ranges, where each particle's column entries from earlier tasks
// end, and which blocks of particles more than one task reads. It depends on the
// list alone, never on the thread count, so the forces are the same bytes for any
// number of threads. Rebuilt after every list build and checkpoint load.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/scheduler.hpp"

namespace dilatant {

class ForceTaskPlan {
 public:
  /// Pair slots per force task, at most about; tasks are whole rows. Large enough
  /// that most pairs have both particles in one task (see remote_column_end): the
  /// particles are in cell order, z slowest, so a task is a slab of the bed, and a
  /// slab one or two particle layers thick sends most of its pairs across its faces
  /// (remote j, shared blocks). 8192 slots made 24-32 such slabs of the 44,400 and
  /// 51,800 beds and the hopper; 32768 makes 8, and ran them 1.26x, 1.42x and 1.13x
  /// faster on 1 thread, 1.14x, 1.25x, 1.08x on 2, the 7400 beds (8 tasks either way)
  /// and the 1,065,600 bed (strips of a 115 mm wide layer either way) unchanged
  /// (bench/results/2026-12-22-task-size-amd-epyc-zen5.md). The
  /// task count is rounded up to a multiple of task_multiple, so that 2 or 4
  /// threads get equal shares of a small system, and so that when one core runs
  /// slower (a busy SMT sibling, a lower clock) the other can take over whole
  /// tasks: with 4 tasks it could take at most one of the slow thread's two
  /// (measured: 8 tasks 1.14x on 2 threads with one thread 1.67x slower, 0.98x
  /// with both at full speed).
  static constexpr std::size_t task_slots = 32768;
  static constexpr std::size_t task_multiple = 8;
  /// Particles per block: the skin check's blocks, which the integrator finishes.
  static constexpr std::size_t block = NeighborList::check_block;

  /// Plans the tasks for `list` as just built (or loaded).
  void build(const NeighborList& list, Scheduler& s);

  std::size_t task_count() const { return task_start_.size() - 1; }
  /// The particles of task t, [task_begin(t), task_end(t)): their rows hold about
  /// equal slot counts.
  std::size_t task_begin(std::size_t t) const { return task_start_[t]; }
  std::size_t task_end(std::size_t t) const { return task_start_[t + 1]; }
  /// The whole blocks within task t: [first, second).
  std::pair<std::size_t, std::size_t> task_blocks(std::size_t t) const {
    const std::size_t n = task_start_.back(), end = task_start_[t + 1];
    return {(task_start_[t] + block - 1) / block, end == n ? (n + block - 1) / block : end / block};
  }

  /// Particle n's column entries from pairs of earlier tasks:
  /// [list.column_begin(n), remote_column_end(n)). Columns are in slot order, so
  /// those come first.
  std::size_t remote_column_end(std::size_t n) const { return static_cast<std::size_t>(remote_column_end_[n]); }
  /// Whether particle n is j of pairs whose i lies in an earlier task.
  bool receives_remote_as_j(const NeighborList& list, std::size_t n) const {
    return remote_column_end(n) > list.column_begin(n);
  }

  /// Block b holds particles [b * block, (b + 1) * block). It is shared when more
  /// than one task reads its particles: one of them is j of a pair of an earlier
  /// task, or the block straddles two tasks. Only its own task reads an unshared
  /// block, so once that task's forces are summed the block can be finished while
  /// other tasks still run; a shared block, once all the tasks that read it are done.
  bool block_shared(std::size_t b) const { return block_shared_[b] != 0; }
  /// The shared blocks, ascending: the q-th is shared_block(q), read by
  /// shared_block_readers(q) tasks.
  std::size_t shared_block_count() const { return shared_blocks_.size(); }
  std::size_t shared_block(std::size_t q) const { return shared_blocks_[q]; }
  int32_t shared_block_readers(std::size_t q) const { return shared_readers_[q]; }
  /// The shared blocks task t reads, as q: task_shared(m) for m in
  /// [task_shared_begin(t), task_shared_end(t)).
  std::size_t task_shared_begin(std::size_t t) const { return task_shared_start_[t]; }
  std::size_t task_shared_end(std::size_t t) const { return task_shared_start_[t + 1]; }
  std::size_t task_shared(std::size_t m) const { return static_cast<std::size_t>(task_shared_[m]); }

 private:
  /// Tasks of whole rows, cut where the running slot count passes t * pairs / tasks.
  void cut_tasks(const NeighborList& list);
  void find_remote_column_ends(const NeighborList& list, Scheduler& s);
  void mark_shared_blocks(const NeighborList& list, Scheduler& s);

  std::vector<std::size_t> task_start_;     // per task + 1
  std::vector<int64_t> remote_column_end_;  // per particle
  std::vector<uint8_t> block_shared_;       // per block
  std::vector<std::size_t> shared_blocks_;  // per shared block: its index
  std::vector<int32_t> shared_readers_;     // per shared block: how many tasks read it
  std::vector<std::size_t> task_shared_start_;  // per task + 1, into task_shared_
  std::vector<int32_t> task_shared_;
};

}  // namespace dilatant
