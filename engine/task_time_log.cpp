#include "dilatant/engine/task_time_log.hpp"

#include "dilatant/engine/error.hpp"

#include <sched.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace dilatant {

std::shared_ptr<TaskTimeLog> TaskTimeLog::from_environment() {
  const char* path = std::getenv("DILATANT_TASK_TIMES");
  if (!path || !*path) return nullptr;
  static std::atomic<int> runs{0};
  return std::make_shared<TaskTimeLog>(path, runs++);
}

TaskTimeLog::TaskTimeLog(std::string path, int run)
    : path_(std::move(path)), file_(std::fopen(path_.c_str(), "a")), run_(run), origin_(Clock::now()) {
  if (!file_)
    throw SimulationError("DILATANT_TASK_TIMES=" + path_ + ": cannot append the force tasks' times: " +
                          std::strerror(errno));
  if (std::ftell(file_) == 0) std::fputs("# run pass task cpu start_us end_us (dilatant force tasks)\n", file_);
}

void TaskTimeLog::write_held() {
  for (const Entry& e : entries_)
    if (e.task >= 0)
      std::fprintf(file_, "%d %lld %d %d %.3f %.3f\n", run_, static_cast<long long>(e.pass), e.task, e.cpu, e.start_us,
                   e.end_us);
  entries_.clear();
}

void TaskTimeLog::begin_pass(std::size_t tasks) {
  if (entries_.size() > held_limit) write_held();  // between passes: no task is writing
  ++pass_;
  pass_first_ = entries_.size();
  entries_.resize(entries_.size() + tasks, Entry{pass_, -1, -1, 0, 0});
}

void TaskTimeLog::record(std::size_t task, Clock::time_point start) {
  const Clock::time_point end = Clock::now();
  auto us = [&](Clock::time_point t) { return std::chrono::duration<double, std::micro>(t - origin_).count(); };
  entries_[pass_first_ + task] = {pass_, static_cast<int32_t>(task), sched_getcpu(), us(start), us(end)};
}

TaskTimeLog::~TaskTimeLog() {
  write_held();
  if (std::fclose(file_) != 0)
    std::fprintf(stderr, "dilatant: DILATANT_TASK_TIMES=%s: writing failed: %s\n", path_.c_str(), std::strerror(errno));
}

}  // namespace dilatant
