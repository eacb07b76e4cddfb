#pragma once
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "dilatant/scenarios/packing.hpp"

namespace dilatant {

class Progress {
 public:
  Progress(bool enabled, int64_t first_step, int64_t end_step, double dt, std::size_t particles);
  /// Redraws the line at most twice a second.
  void update(int64_t step);
  /// Ends the line.
  void finish(int64_t step);

 private:
  void draw(int64_t step);
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  int64_t first_, end_;
  double dt_;
  double particles_;
  Clock::time_point start_, last_;
};

class PreparationProgress {
 public:
  /// off: nothing; terminal: one line redrawn twice a second; log: a line every 10 s
  /// (stderr is a file or a pipe).
  enum class Mode { off, terminal, log };
  PreparationProgress(Mode mode, std::string scenario);
  void operator()(const SettleStatus& status);
  /// Ends the current line and prints what the preparation cost.
  void finish(const std::string& what);

 private:
  using Clock = std::chrono::steady_clock;
  double seconds_since(Clock::time_point t) const;
  Mode mode_;
  std::string scenario_, phase_;
  Clock::time_point start_, phase_start_, last_draw_;
  // The decay of ln(rms) per second of wall time, measured from a reference point
  // taken every few seconds.
  Clock::time_point ref_wall_;
  double ref_log_rms_ = 0, ref_time_ = 0, rate_ = 0, sim_rate_ = 0;
  bool drawn_ = false;
};

}  // namespace dilatant
