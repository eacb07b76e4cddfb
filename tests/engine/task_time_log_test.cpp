// DILATANT_TASK_TIMES (engine/dilatant/engine/task_time_log.hpp): one line per force
// task and pass, appended when the Simulation goes; nothing without the variable.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/engine/task_time_log.hpp"
#include "physics_support.hpp"

namespace {

struct Line {
  int run, pass, task, cpu;
  double start, end;
};

std::vector<Line> read_lines(const std::string& path, int* headers) {
  std::ifstream in(path);
  std::vector<Line> out;
  *headers = 0;
  for (std::string s; std::getline(in, s);) {
    if (s.rfind("#", 0) == 0) {
      ++*headers;
      continue;
    }
    std::istringstream row(s);
    Line l{};
    row >> l.run >> l.pass >> l.task >> l.cpu >> l.start >> l.end;
    EXPECT_TRUE(row && row.peek() == EOF) << path << ": '" << s << "'";
    out.push_back(l);
  }
  return out;
}

std::string temporary_path(const char* name) {
  return ::testing::TempDir() + name + std::to_string(::getpid()) + ".txt";
}

// A touching simple-cubic block of 6 x 6 x 6 spheres: enough pairs for several tasks.
void run_block(int threads, int steps) {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.01, 0.01, 0.01};
  dilatant::SimulationSettings s = dtest::table1_settings();
  s.threads = threads;
  dilatant::Simulation sim(d, {dtest::table1()}, s);
  int64_t id = 0;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 6; ++c)
        sim.add_particle({id++, {0.002 + 0.00099 * a, 0.002 + 0.00099 * b, 0.002 + 0.00099 * c}, {0, 0, 0}, {0, 0, 0}, 0.0005});
  sim.run(steps);
}

TEST(TaskTimeLog, RecordsEveryTaskOfEveryPassOnce) {
  const std::string path = temporary_path("task_times_");
  std::remove(path.c_str());
  {
    dilatant::TaskTimeLog log(path, 3);
    for (int pass = 0; pass < 2; ++pass) {
      log.begin_pass(4);
      for (std::size_t t = 4; t-- > 0;) log.record(t, dilatant::TaskTimeLog::Clock::now());
    }
    EXPECT_EQ(log.entries(), 8u);
  }
  { dilatant::TaskTimeLog appended(path, 4); appended.begin_pass(1); appended.record(0, dilatant::TaskTimeLog::Clock::now()); }
  int headers = 0;
  const std::vector<Line> lines = read_lines(path, &headers);
  EXPECT_EQ(headers, 1);  // the second log appends without a second header
  ASSERT_EQ(lines.size(), 9u);
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(lines[k].run, 3);
    EXPECT_EQ(lines[k].pass, static_cast<int>(k / 4));
    EXPECT_EQ(lines[k].task, static_cast<int>(k % 4));  // in task order, whatever order they ran
    EXPECT_GE(lines[k].cpu, 0);
    EXPECT_LE(lines[k].start, lines[k].end);
  }
  EXPECT_EQ(lines[8].run, 4);
  std::remove(path.c_str());
}

TEST(TaskTimeLog, ALongRunWritesAsItGoesAndHoldsABoundedNumberOfRecords) {
  const std::string path = temporary_path("long_task_times_");
  std::remove(path.c_str());
  const std::size_t passes = 3 * dilatant::TaskTimeLog::held_limit / 8;
  {
    dilatant::TaskTimeLog log(path, 0);
    for (std::size_t pass = 0; pass < passes; ++pass) {
      log.begin_pass(8);
      for (std::size_t t = 0; t < 8; ++t) log.record(t, dilatant::TaskTimeLog::Clock::now());
      ASSERT_LE(log.entries(), dilatant::TaskTimeLog::held_limit + 8);
    }
  }
  int headers = 0;
  const std::vector<Line> lines = read_lines(path, &headers);
  EXPECT_EQ(headers, 1);
  ASSERT_EQ(lines.size(), 8 * passes);  // none lost, none twice
  for (std::size_t k = 0; k < lines.size(); ++k) {
    EXPECT_EQ(lines[k].pass, static_cast<int>(k / 8));
    EXPECT_EQ(lines[k].task, static_cast<int>(k % 8));
  }
  std::remove(path.c_str());
}

TEST(TaskTimeLog, AFileThatCannotBeWrittenStopsTheRunBeforeItStarts) {
  const std::string path = ::testing::TempDir() + "no_such_directory_" + std::to_string(::getpid()) + "/times.txt";
  try {
    dilatant::TaskTimeLog log(path, 0);
    FAIL() << "no error for " << path;
  } catch (const dilatant::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("DILATANT_TASK_TIMES=" + path), std::string::npos) << e.what();
  }
}

TEST(TaskTimeLog, ASimulationLogsItsPassesWhenTheVariableIsSet) {
  const std::string path = temporary_path("simulation_task_times_");
  std::remove(path.c_str());
  ::setenv("DILATANT_TASK_TIMES", path.c_str(), 1);
  run_block(2, 5);
  ::unsetenv("DILATANT_TASK_TIMES");
  int headers = 0;
  const std::vector<Line> lines = read_lines(path, &headers);
  std::map<int, std::set<int>> tasks_of_pass;
  for (const Line& l : lines) EXPECT_TRUE(tasks_of_pass[l.pass].insert(l.task).second) << "task twice in a pass";
  ASSERT_EQ(tasks_of_pass.size(), 6u);  // the set-up pass and 5 steps
  const std::set<int> first = tasks_of_pass.begin()->second;
  EXPECT_GT(first.size(), 1u);
  EXPECT_EQ(*first.begin(), 0);
  EXPECT_EQ(*first.rbegin(), static_cast<int>(first.size()) - 1);
  for (const auto& [pass, tasks] : tasks_of_pass) EXPECT_EQ(tasks, first) << "pass " << pass;
  std::remove(path.c_str());

  run_block(2, 5);  // unset: no file
  EXPECT_FALSE(std::ifstream(path).good());
  ::setenv("DILATANT_TASK_TIMES", "", 1);  // empty: no log either
  EXPECT_EQ(dilatant::TaskTimeLog::from_environment(), nullptr);
  ::unsetenv("DILATANT_TASK_TIMES");
}

}  // namespace
