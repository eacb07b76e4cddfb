// The datasets a frame carries for ParaView: contact lines between the particles'
// rows (a point at i for a pair across a periodic boundary) and the normal force.
#include <array>
#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/io_error.hpp"
#include "viewer_datasets.hpp"

namespace dilatant::io::test {
namespace {

Frame three_particles() {
  Frame f;
  f.step = 3;
  f.id = {7, 3, 5};  // not in id order: rows are what the lines index
  f.position = {{0.0, 0.0, 0.0}, {0.001, 0.0, 0.0}, {0.0095, 0.0, 0.0}};
  f.velocity = f.angular_velocity = f.position;
  f.radius = {5e-4, 5e-4, 5e-4};
  f.mass = {1e-6, 1e-6, 1e-6};
  f.group = {0, 0, 0};
  // 7-3 side by side; 7-5 across the periodic x boundary of a 10 mm box: the branch
  // is x_7 - (x_5 - L) = 0.5 mm, while the stored centres are 9.5 mm apart.
  f.contact_ids = {{7, 3}, {5, 7}};
  f.contact_branch = {{-0.001, 0.0, 0.0}, {-0.0005, 0.0, 0.0}};
  f.contact_force = {{-2.0, 0.5, 0.0}, {-3.0, 0.0, 1.0}};
  return f;
}

TEST(ViewerDatasets, LinesJoinRowsAndSkipThePeriodicBoundary) {
  const detail::ViewerDatasets v = detail::viewer_datasets(three_particles(), "f.h5");
  EXPECT_EQ(v.point_rows, (std::vector<std::int64_t>{0, 1, 2}));
  ASSERT_EQ(v.contact_rows.size(), 2u);
  EXPECT_EQ(v.contact_rows[0], (std::array<std::int64_t, 2>{0, 1}));
  EXPECT_EQ(v.contact_rows[1], (std::array<std::int64_t, 2>{2, 2}));  // drawn as a point at id 5's row
  // F . r / |r| = 2 N and 3 N (repulsive, positive); within a few ulps of the
  // divisions by the branch lengths, which are not exact in binary.
  ASSERT_EQ(v.contact_normal_force.size(), 2u);
  EXPECT_NEAR(v.contact_normal_force[0], 2.0, 1e-14);
  EXPECT_NEAR(v.contact_normal_force[1], 3.0, 1e-14);
}

TEST(ViewerDatasets, AContactWithAnUnknownIdIsAnError) {
  Frame f = three_particles();
  f.contact_ids[1] = {5, 8};
  try {
    detail::viewer_datasets(f, "f.h5");
    FAIL() << "id 8 is not in the frame";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "f.h5: frame at step 3: contact names particle id 8, which is not in the frame");
  }
}

}  // namespace
}  // namespace dilatant::io::test
