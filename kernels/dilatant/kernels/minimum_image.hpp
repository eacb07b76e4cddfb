#pragma once
// The periodic box as the kernels need it, in a header of its own so that the
// engine's Domain can hand it out without including the kernels.

namespace dilatant {

/// Periodic box lengths and their inverses; inverse 0 on a bounded axis turns the
/// minimum-image shift off without a branch.
struct MinimumImage {
  double length[3];
  double inverse[3];
};

}  // namespace dilatant
