#include "dilatant/engine/force_task_plan.hpp"

#include <algorithm>

namespace dilatant {

void ForceTaskPlan::build(const NeighborList& list, Scheduler& s) {
  cut_tasks(list);
  find_remote_column_ends(list, s);
  mark_shared_blocks(list, s);
}

void ForceTaskPlan::cut_tasks(const NeighborList& list) {
  const std::size_t n = list.particle_count(), pairs = list.pair_count();
  const std::size_t tasks =
      std::max<std::size_t>(1, (pairs + task_slots * task_multiple - 1) / (task_slots * task_multiple)) * task_multiple;
  // At most `tasks` of them: the particles after the last pair (often a kinematic
  // wall's, which have no pairs among themselves) join the last task rather than make
  // a task without pairs, which would leave one thread of two a task short.
  task_start_.assign(1, 0);
  // The slot count at which the next task starts: a division per task, not per particle.
  std::size_t cut = pairs / tasks;
  for (std::size_t a = 0; a < n && task_start_.size() < tasks; ++a)
    if (list.row_end(a) >= cut && list.row_end(a) > list.row_begin(task_start_.back()) && a + 1 < n) {
      task_start_.push_back(a + 1);
      cut = pairs * task_start_.size() / tasks;
    }
  task_start_.push_back(n);
}

void ForceTaskPlan::find_remote_column_ends(const NeighborList& list, Scheduler& s) {
  // Columns are in slot order, i.e. by increasing i: the pairs whose i lies in an
  // earlier task than n come first.
  const int32_t* column_slots = list.column_slots();
  remote_column_end_.resize(list.particle_count());
  s.for_chunks(task_count(), 1, [&](std::size_t t, std::size_t) {
    const std::size_t first_slot = list.row_begin(task_start_[t]);
    for (std::size_t a = task_start_[t]; a < task_start_[t + 1]; ++a) {
      std::size_t m = list.column_begin(a);
      while (m < list.column_end(a) && static_cast<std::size_t>(column_slots[m]) < first_slot) ++m;
      remote_column_end_[a] = static_cast<int64_t>(m);
    }
  });
}

void ForceTaskPlan::mark_shared_blocks(const NeighborList& list, Scheduler& s) {
  const std::size_t n = list.particle_count();
  const std::size_t blocks = (n + block - 1) / block;
  const std::size_t tasks = task_count();
  const int32_t* i = list.i();
  const int32_t* column_slots = list.column_slots();
  auto task_of = [&](std::size_t a) {
    return static_cast<int32_t>(std::upper_bound(task_start_.begin(), task_start_.end(), a) - task_start_.begin() - 1);
  };
  // Per block, the tasks that read it, ascending: the tasks of its particles, and
  // the tasks of the i of each pair where one of them is a remote j.
  std::vector<std::vector<int32_t>> readers(blocks);
  // 8 blocks a chunk: at 64, the 58 blocks of a 7400-particle bed were one serial chunk
  // (this loop: 0.057 -> 0.035 ms a rebuild of the gravity cell on 2 threads).
  s.for_chunks(blocks, 8, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) {
      const std::size_t first = b * block, last = std::min(n, first + block);
      std::vector<int32_t>& r = readers[b];
      r.clear();
      for (auto t = static_cast<std::size_t>(task_of(first)); t < tasks && task_start_[t] < last; ++t)
        r.push_back(static_cast<int32_t>(t));  // more than one if it straddles tasks
      for (std::size_t a = first; a < last; ++a)
        for (std::size_t m = list.column_begin(a); m < remote_column_end(a); ++m)
          r.push_back(task_of(static_cast<std::size_t>(i[column_slots[m]])));
      std::sort(r.begin(), r.end());
      r.erase(std::unique(r.begin(), r.end()), r.end());
    }
  });
  block_shared_.assign(blocks, 0);
  shared_blocks_.clear();
  shared_readers_.clear();
  task_shared_start_.assign(tasks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    if (readers[b].size() < 2) continue;
    block_shared_[b] = 1;
    shared_blocks_.push_back(b);
    shared_readers_.push_back(static_cast<int32_t>(readers[b].size()));
    for (int32_t t : readers[b]) ++task_shared_start_[static_cast<std::size_t>(t) + 1];
  }
  for (std::size_t t = 0; t < tasks; ++t) task_shared_start_[t + 1] += task_shared_start_[t];
  task_shared_.resize(task_shared_start_[tasks]);
  std::vector<std::size_t> fill(task_shared_start_.begin(), task_shared_start_.end() - 1);
  for (std::size_t q = 0; q < shared_blocks_.size(); ++q)
    for (int32_t t : readers[shared_blocks_[q]])
      task_shared_[fill[static_cast<std::size_t>(t)]++] = static_cast<int32_t>(q);
}

}  // namespace dilatant
