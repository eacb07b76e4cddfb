#include "dilatant/scenarios/stop_request.hpp"

#include <csignal>

namespace dilatant {

namespace {
volatile std::sig_atomic_t stop_signal = 0;
}

int stop_signal_number() { return static_cast<int>(stop_signal); }
void record_stop_signal(int sig) { stop_signal = sig; }

}  // namespace dilatant
