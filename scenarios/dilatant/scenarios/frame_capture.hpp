#pragma once
// Copies the engine's state into the frame file's plain structs (docs/frame-format.md):
// particles in id order with positions wrapped into the box, pair contacts with
// branch vectors, wall contacts with contact points.
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant {

io::Frame capture_frame(const Simulation& sim);

io::Domain frame_domain(const Domain& d, const Vec3d& gravity, double density, double mean_diameter);

}  // namespace dilatant
