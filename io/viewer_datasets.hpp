#pragma once
// Datasets a frame carries for viewers only (ParaView through the XDMF sidecar); the
// analysis never reads them. Derived from the frame's own datasets.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dilatant/io/frame.hpp"

namespace dilatant::io::detail {

struct ViewerDatasets {
  std::vector<std::int64_t> point_rows;                 // 0 .. N-1: one Polyvertex cell per particle
  std::vector<std::array<std::int64_t, 2>> contact_rows;  // rows of i and j; (i, i) across a periodic boundary
  std::vector<double> contact_normal_force;             // F . r_ij / |r_ij|, N (> 0 repulsive)
};

// Throws IoError (naming file and step) when a contact names an id not in the frame.
ViewerDatasets viewer_datasets(const Frame& frame, const std::string& file);

}  // namespace dilatant::io::detail
