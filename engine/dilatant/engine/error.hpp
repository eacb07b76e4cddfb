#pragma once
#include <stdexcept>
#include <string>

namespace dilatant {

/// Thrown when a run can no longer produce meaningful results (non-finite values,
/// absurd overlaps, a particle outside a bounded box) or when input is invalid.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dilatant
