#include "dilatant/scenarios/progress.hpp"

#include <cstdio>

namespace dilatant {

Progress::Progress(bool enabled, int64_t first_step, int64_t end_step, double dt, std::size_t particles)
    : enabled_(enabled), first_(first_step), end_(end_step), dt_(dt), particles_(static_cast<double>(particles)),
      start_(Clock::now()), last_(start_) {}

void Progress::update(int64_t step) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (std::chrono::duration<double>(now - last_).count() < 0.5) return;
  last_ = now;
  draw(step);
}

void Progress::draw(int64_t step) {
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  const double done = static_cast<double>(step - first_);
  const double rate = wall > 0 ? done / wall : 0;
  const double eta = rate > 0 ? static_cast<double>(end_ - step) / rate : 0;
  std::fprintf(stderr, "\rt = %.4f s (step %lld of %lld, %.1f %%)  %.3g steps/s  %.3g particle-steps/s  ETA %.0f s   ",
               static_cast<double>(step) * dt_, static_cast<long long>(step), static_cast<long long>(end_),
               end_ > 0 ? 100.0 * static_cast<double>(step) / static_cast<double>(end_) : 100.0, rate,
               rate * particles_, eta);
  std::fflush(stderr);
}

void Progress::finish(int64_t step) {
  if (!enabled_) return;
  draw(step);
  std::fputc('\n', stderr);
}

}  // namespace dilatant
