#pragma once
// The domain's periodic axes: minimum-image displacements and wrapping.
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "dilatant/io/run_metadata.hpp"

namespace dilatant::analysis {

struct PeriodicBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d length = Eigen::Vector3d::Zero();
  std::array<bool, 3> periodic{false, false, false};

  static PeriodicBox from_domain(const io::Domain& domain) {
    PeriodicBox box;
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = domain.lo[static_cast<std::size_t>(a)];
      box.length[a] = domain.hi[static_cast<std::size_t>(a)] - domain.lo[static_cast<std::size_t>(a)];
      box.periodic[static_cast<std::size_t>(a)] = domain.periodic[static_cast<std::size_t>(a)] != 0;
    }
    return box;
  }

  bool is_periodic(int axis) const { return periodic[static_cast<std::size_t>(axis)]; }

  Eigen::Vector3d minimum_image(Eigen::Vector3d d) const {
    for (int a = 0; a < 3; ++a) {
      if (is_periodic(a)) d[a] -= length[a] * std::nearbyint(d[a] / length[a]);
    }
    return d;
  }

  Eigen::Vector3d wrap(Eigen::Vector3d x) const {
    for (int a = 0; a < 3; ++a) {
      if (is_periodic(a)) x[a] -= length[a] * std::floor((x[a] - lo[a]) / length[a]);
    }
    return x;
  }
};

}  // namespace dilatant::analysis
