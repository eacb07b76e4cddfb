#pragma once
// A stop asked for by SIGINT or SIGTERM (set by the runner's handler), read by the
// long loops that run before the first frame (settling), so that a stop does not
// wait for them to end.
#include <stdexcept>

namespace dilatant {

/// The signal that asked to stop, 0 while none has.
int stop_signal_number();
/// Called from a signal handler only.
void record_stop_signal(int sig);

/// Thrown by a loop that stopped for a signal before the run had anything to keep.
class StopRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dilatant
