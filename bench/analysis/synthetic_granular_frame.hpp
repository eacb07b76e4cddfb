#pragma once
// Frames with the study's particle counts and densities for timing: random positions
// at phi ~ 0.58, diameters 0.64-0.96 mm, random velocities, and three contacts per
// particle with branches of contact length (so segments sit where real ones would).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::bench {

struct SyntheticBox {
  std::size_t particles;
  double lo[3];
  double hi[3];
  int periodic[3];
};

// 7400 particles in 9.6 x 9.6 x 40 mm, periodic in x and y (shear cell).
SyntheticBox shear_cell_box();
// 53125 particles in a 20 x 8 x 160 mm slab above the outlet at z = 0 (hopper bed).
SyntheticBox hopper_box();

io::Domain synthetic_domain(const SyntheticBox& box);
io::Frame synthetic_frame(const SyntheticBox& box, std::uint64_t seed, std::int64_t step);

// Writes `frames` frames to path (replacing it).
void write_synthetic_run(const std::string& path, const SyntheticBox& box, int frames);

}  // namespace dilatant::bench
