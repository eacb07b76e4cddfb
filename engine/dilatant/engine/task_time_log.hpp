#pragma once
// An opt-in record of when each force task ran and on which CPU: set
// DILATANT_TASK_TIMES=FILE and every Simulation of the process appends one line per
// task and force pass to FILE ("run pass task cpu start_us end_us": run counts the
// process's logs from 0, times in microseconds from the log's creation), in batches
// as the run goes and the rest when the Simulation goes. bench/task_times.py summarises it. For
// seeing where a second thread's time goes on a given machine (bench/README.md);
// unset, it costs one test per pass.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dilatant {

class TaskTimeLog {
 public:
  using Clock = std::chrono::steady_clock;

  /// The log $DILATANT_TASK_TIMES names, or null when it is unset or empty.
  static std::shared_ptr<TaskTimeLog> from_environment();

  /// Opens `path` for appending (SimulationError if it cannot: the run stops before it
  /// starts, not after hours without a log).
  TaskTimeLog(std::string path, int run);
  ~TaskTimeLog();  // appends the records still held (a warning on stderr if it cannot)
  TaskTimeLog(const TaskTimeLog&) = delete;
  TaskTimeLog& operator=(const TaskTimeLog&) = delete;

  /// A pass of `tasks` force tasks begins (called before they run, by one thread).
  void begin_pass(std::size_t tasks);
  /// Task `task` of the current pass ran from start to now, on the calling thread's
  /// CPU. Tasks of one pass may call this concurrently: each writes its own entry.
  void record(std::size_t task, Clock::time_point start);

  /// Records held in memory: written out once a pass begins with more than
  /// held_limit of them, so that a long run's log does not fill the memory.
  std::size_t entries() const { return entries_.size(); }
  static constexpr std::size_t held_limit = 1 << 16;

 private:
  void write_held();

  struct Entry {
    int64_t pass;
    int32_t task, cpu;
    double start_us, end_us;
  };
  std::string path_;
  std::FILE* file_;
  int run_;
  Clock::time_point origin_;
  int64_t pass_ = -1;
  std::size_t pass_first_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace dilatant
