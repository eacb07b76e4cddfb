// The layered probe range: a cutoff too wide for the cell is refused with the options
// that fix it named.
#include <gtest/gtest.h>
#include <optional>
#include <stdexcept>
#include <string>

#include "dilatant/analysis/probe_layout.hpp"

namespace dilatant::analysis::test {
namespace {

TEST(ProbeLayout, TooThinACellForTheCutoffNamesCutoffDiameters) {
  FreeExtent walls;
  walls.z_lo = 0.0;
  walls.z_hi = 0.004;  // 4 mm of free particles
  walls.max_radius = 0.0005;
  const LayeredOptions options;
  // A 3 mm cutoff keeps the probes 3+ mm from each end: nothing is left between.
  try {
    layered_z_range(walls, 0.003, options);
    FAIL() << "a 4 mm cell with a 3 mm cutoff was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("too thin for this cutoff"), std::string::npos) << message;
    EXPECT_NE(message.find("--cutoff-diameters"), std::string::npos) << message;
  }
  // A 0.5 mm cutoff leaves a range.
  const auto [z_min, z_max] = layered_z_range(walls, 0.0005, options);
  EXPECT_LT(z_min, z_max);
}

TEST(ProbeLayout, AnExplicitRangeIsTakenAsGiven) {
  FreeExtent walls;
  walls.z_lo = 0.0;
  walls.z_hi = 0.004;
  LayeredOptions options;
  options.z_min = 0.001;
  options.z_max = 0.002;
  const auto [z_min, z_max] = layered_z_range(walls, 0.003, options);
  EXPECT_EQ(z_min, 0.001);
  EXPECT_EQ(z_max, 0.002);
}

}  // namespace
}  // namespace dilatant::analysis::test
