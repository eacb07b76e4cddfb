// The series' per-slab profiles (slab_profiles.hpp): exact sphere-slab volumes, and phi
// and velocity of a lattice whose answer is known.
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/scenarios/slab_profiles.hpp"

namespace dilatant {
namespace {


TEST(SlabProfiles, SphereSlabVolumesAddUpToTheSphere) {
  const double r = 0.4e-3, sphere = 4.0 / 3.0 * pi * r * r * r;
  EXPECT_DOUBLE_EQ(sphere_slab_volume(0.0, r, -1.0, 1.0), sphere);
  EXPECT_NEAR(sphere_slab_volume(0.0, r, 0.0, 1.0), 0.5 * sphere, 1e-15 * sphere);
  EXPECT_EQ(sphere_slab_volume(0.0, r, r, 1.0), 0.0);
  // Cut into uneven slabs, the pieces sum to the sphere (round-off only).
  double sum = 0;
  const double cuts[] = {-1.0, -0.3e-3, -0.05e-3, 0.1e-3, 0.35e-3, 1.0};
  for (int k = 0; k < 5; ++k) sum += sphere_slab_volume(0.02e-3, r, cuts[k], cuts[k + 1]);
  EXPECT_NEAR(sum, sphere, 1e-12 * sphere);
}

// A simple cubic lattice of touching spheres (spacing d) has phi = pi/6 in any slab one
// spacing thick, wherever it starts; vx = z at each centre gives each slab its centres' mean.
TEST(SlabProfiles, CubicLatticeHasPhiPiOverSixAndTheMeanVelocity) {
  const double d = 1e-3;
  const int n = 4, layers = 6;
  ParticleStore s;
  int64_t id = 0;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        ParticleInit p;
        p.id = id++;
        p.position = {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d};
        p.velocity = {p.position.z, 0, 0};
        p.radius = 0.5 * d;
        p.group = k == 0 ? Group::kinematic : Group::free;
        s.add(p, 2500.0);
      }
  SlabLayout l;
  l.slabs = 4;
  l.z_lo = 1.3 * d;  // slabs one spacing thick, offset from the layers
  l.z_hi = 5.3 * d;
  l.area = n * d * n * d;
  std::vector<double> row;
  append_slab_profiles(s, l, row);
  ASSERT_EQ(row.size(), 8u);
  ASSERT_EQ(slab_columns(4, 0).size(), 8u);
  EXPECT_EQ(slab_columns(4, 0)[4], "vx_slab_0");
  EXPECT_EQ(slab_columns(4, 2)[7], "vz_slab_3");
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(row[k], pi / 6, 1e-12) << "slab " << k;
  // Slab k spans z in [1.3 + k, 2.3 + k) d: the layer at (k + 1.5) d, its vx = its z.
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(row[4 + k], (k + 1.5) * d, 1e-15) << "slab " << k;
}

TEST(SlabProfiles, NoSlabsNoColumns) {
  ParticleStore s;
  std::vector<double> row{1.0};
  append_slab_profiles(s, SlabLayout{}, row);
  EXPECT_EQ(row.size(), 1u);
  EXPECT_TRUE(slab_columns(0, 0).empty());
}

}  // namespace
}  // namespace dilatant
