#include "dilatant/scenarios/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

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

namespace dilatant {

PreparationProgress::PreparationProgress(Mode mode, std::string scenario)
    : mode_(mode), scenario_(std::move(scenario)), start_(Clock::now()), phase_start_(start_), last_draw_(start_),
      ref_wall_(start_) {}

double PreparationProgress::seconds_since(Clock::time_point t) const {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void PreparationProgress::operator()(const SettleStatus& st) {
  if (mode_ == Mode::off) return;
  const Clock::time_point now = Clock::now();
  const double log_rms = std::log(std::max(st.rms_speed, 1e-300));
  if (phase_ != st.phase) {
    if (drawn_ && mode_ == Mode::terminal) std::fputc('\n', stderr);
    phase_ = st.phase;
    phase_start_ = ref_wall_ = now;
    ref_log_rms_ = log_rms;
    ref_time_ = st.time;
    rate_ = sim_rate_ = 0;
  }
  // The rates over the last few seconds: the rms speed's decay (its early rise while
  // the packing collapses gives no estimate) and simulated seconds per wall second.
  const double since_ref = std::chrono::duration<double>(now - ref_wall_).count();
  if (since_ref > 3) {
    rate_ = (ref_log_rms_ - log_rms) / since_ref;
    sim_rate_ = (st.time - ref_time_) / since_ref;
    ref_wall_ = now, ref_log_rms_ = log_rms, ref_time_ = st.time;
  }
  const double interval = mode_ == Mode::terminal ? 0.5 : 10.0;
  if (std::chrono::duration<double>(now - last_draw_).count() < interval) return;
  last_draw_ = now;
  drawn_ = true;
  // ETA: when the rms speed reaches its target at the present decay, or the phase
  // its limit, whichever comes first.
  double eta = -1;
  if (rate_ > 0 && st.target > 0) eta = std::max(0.0, (log_rms - std::log(st.target)) / rate_);
  if (sim_rate_ > 0) {
    const double to_limit = std::max(0.0, (st.max_time - st.time) / sim_rate_);
    eta = eta < 0 ? to_limit : std::min(eta, to_limit);
  }
  char eta_text[32] = "ETA ?";
  if (eta >= 0) std::snprintf(eta_text, sizeof eta_text, "ETA %.0f s", eta);
  char target[48] = "";
  if (st.target > 0) std::snprintf(target, sizeof target, " -> %.3g m/s", st.target);
  std::fprintf(stderr, "%s%s: %s  t = %.4f s of at most %.3g s  rms speed %.3g m/s%s  %.0f s  %s   %s",
               mode_ == Mode::terminal ? "\r" : "", scenario_.c_str(), st.phase, st.time, st.max_time,
               st.rms_speed, target, seconds_since(phase_start_), eta_text, mode_ == Mode::terminal ? "" : "\n");
  std::fflush(stderr);
}

void PreparationProgress::finish(const std::string& what) {
  if (mode_ == Mode::off) return;
  if (drawn_ && mode_ == Mode::terminal) std::fputc('\n', stderr);
  std::fprintf(stderr, "%s: %s (%.1f s)\n", scenario_.c_str(), what.c_str(), seconds_since(start_));
  std::fflush(stderr);
}

}  // namespace dilatant
