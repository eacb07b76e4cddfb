#pragma once
// Progress of a long run on stderr: simulated time, steps/s, particle-steps/s, ETA.
// Silent when stderr is not a terminal or when asked to be.
#include <chrono>
#include <cstdint>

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

}  // namespace dilatant
