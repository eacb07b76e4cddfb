// Prepared beds: the bed file round trip and its checks (in process), and the
// executables reusing a bed from the cache or from --bed, refusing one prepared with
// other keys, and stopping a settling that exceeds its limit.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dilatant/common/constants.hpp"
#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/kernels/material.hpp"
#include "dilatant/scenarios/bed_file.hpp"
#include "dilatant/scenarios/scenario.hpp"
#include "dilatant/scenarios/sheared_bed.hpp"
#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

Bed odd_bed() {
  Bed b;
  b.domain.lo = {0, 0, -0.96e-3};
  b.domain.hi = {9.6e-3, 4.0e-3 / 3.0, 0.1};
  b.domain.periodic = {true, true, false};
  for (int k = 0; k < 5; ++k) {
    ParticleInit p;
    p.id = 7 * k + 1;
    p.position = {1e-3 / 3 * k, 2e-3 / 7, 0.1 / 11 * k};
    p.velocity = {-1e-300, 3.0 / 7, -0.0};
    p.angular_velocity = {1e308, -2.5, 1.0 / 3};
    p.radius = 0.4e-3 * (1 + 0.01 * k);
    p.mass = k == 2 ? 1.5e-7 : 0;
    p.material = k % 2;
    p.group = k == 4 ? Group::kinematic : Group::free;
    b.particles.push_back(p);
  }
  return b;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(BedFile, RoundTripsEveryValueBitForBit) {
  ScratchDir dir;
  const Bed b = odd_bed();
  write_bed(dir / "bed.bin", "shear_cell", "a.b = 1\nc.d = \"x\"\n", b);
  const BedFile f = read_bed(dir / "bed.bin");
  EXPECT_EQ(f.scenario, "shear_cell");
  EXPECT_EQ(f.keys_text, "a.b = 1\nc.d = \"x\"\n");
  for (int a = 0; a < 3; ++a) {
    EXPECT_TRUE(same_bits(f.bed.domain.lo_of(a), b.domain.lo_of(a)));
    EXPECT_TRUE(same_bits(f.bed.domain.hi_of(a), b.domain.hi_of(a)));
    EXPECT_EQ(f.bed.domain.periodic[a], b.domain.periodic[a]);
  }
  ASSERT_EQ(f.bed.particles.size(), b.particles.size());
  for (std::size_t n = 0; n < b.particles.size(); ++n) {
    const ParticleInit &p = b.particles[n], &q = f.bed.particles[n];
    EXPECT_EQ(p.id, q.id);
    EXPECT_EQ(p.material, q.material);
    EXPECT_EQ(p.group, q.group);
    for (const auto& [u, v] : {std::pair{p.position, q.position}, {p.velocity, q.velocity},
                               {p.angular_velocity, q.angular_velocity}}) {
      EXPECT_TRUE(same_bits(u.x, v.x) && same_bits(u.y, v.y) && same_bits(u.z, v.z)) << "particle " << p.id;
    }
    EXPECT_TRUE(same_bits(p.radius, q.radius));
    EXPECT_TRUE(same_bits(p.mass, q.mass));
  }
}

TEST(BedFile, DamagedFilesAreRefusedNamingTheFile) {
  ScratchDir dir;
  write_bed(dir / "bed.bin", "hopper", "k = 1\n", odd_bed());
  const auto size = std::filesystem::file_size(dir / "bed.bin");
  std::filesystem::resize_file(dir / "bed.bin", size - 8);
  try {
    read_bed(dir / "bed.bin");
    FAIL() << "a cut bed file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "bed.bin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cut short"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "other.bin") << "something else\n";
  EXPECT_THROW(read_bed(dir / "other.bin"), InputError);
  EXPECT_THROW(read_bed(dir / "missing.bin"), InputError);
}

TEST(BedFile, MismatchNamesTheKeysThatDiffer) {
  BedFile f;
  f.scenario = "shear_cell";
  f.keys_text = "particles.count = 400\nrun.seed = 1\n";
  EXPECT_EQ(bed_mismatch(f, "shear_cell", f.keys_text), "");
  EXPECT_EQ(bed_mismatch(f, "shear_cell", "particles.count = 500\nrun.seed = 1\n"),
            "particles.count = 400 in the bed, 500 here");
  EXPECT_NE(bed_mismatch(f, "chute", f.keys_text).find("prepared by shear_cell"), std::string::npos);
  // Different keys, different cache entries; the hash covers the scenario too.
  EXPECT_NE(bed_hash("shear_cell", "a = 1\n"), bed_hash("shear_cell", "a = 2\n"));
  EXPECT_NE(bed_hash("shear_cell", "a = 1\n"), bed_hash("chute", "a = 1\n"));
}

std::vector<io::Vec3> first_positions(const std::string& frames) {
  const io::FrameReader r(frames);
  return r.read(r.steps().front()).position;
}

bool same_positions(const std::vector<io::Vec3>& a, const std::vector<io::Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (!same_bits(a[k][c], b[k][c])) return false;
  return true;
}

const std::string cell = " --set particles.count=400 --set shear_cell.length_x=4e-3 --set shear_cell.length_y=4e-3"
                         " --steps 10 --set run.series_every=1e-5 --frame-every 1e-5";

TEST(Executables, ASecondRunWithTheSamePreparationStartsFromTheCachedBed) {
  ScratchDir dir;
  const Result a = run(dir, "dilatant-shear-cell", "--out " + (dir / "a") + cell);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.err.find("bed prepared"), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("bed cached in"), std::string::npos) << a.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "a/bed.bin"));
  // The wall speed is not a preparation key: the same bed, no settling.
  const Result b = run(dir, "dilatant-shear-cell", "--out " + (dir / "b") + cell + " --set shear_cell.wall_velocity=0.5");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(b.err.find("bed from the cache"), std::string::npos) << b.err;
  EXPECT_EQ(b.err.find("bed prepared"), std::string::npos) << b.err;
  EXPECT_TRUE(same_positions(first_positions(dir / "a/frames.h5"), first_positions(dir / "b/frames.h5")));
  // Another seed is another bed.
  const Result c = run(dir, "dilatant-shear-cell", "--out " + (dir / "c") + cell + " --seed 2");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.err.find("bed prepared"), std::string::npos) << c.err;
  EXPECT_FALSE(same_positions(first_positions(dir / "a/frames.h5"), first_positions(dir / "c/frames.h5")));
}

TEST(Executables, ABedFileIsReusedWithItsKeysAndRefusedWithOthers) {
  ScratchDir dir;
  ASSERT_EQ(run(dir, "dilatant-shear-cell", "--out " + (dir / "a") + cell + " --no-bed-cache").exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "cache")) << "--no-bed-cache wrote a cache";
  const Result b = run(dir, "dilatant-shear-cell",
                       "--out " + (dir / "b") + cell + " --no-bed-cache --bed " + (dir / "a/bed.bin"));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(b.err.find("bed from " + (dir / "a/bed.bin")), std::string::npos) << b.err;
  EXPECT_TRUE(same_positions(first_positions(dir / "a/frames.h5"), first_positions(dir / "b/frames.h5")));
  const Result c = run(dir, "dilatant-shear-cell",
                       "--out " + (dir / "c") + cell + " --set material.friction=0.3 --bed " + (dir / "a/bed.bin"));
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.err.find("material.friction = 0.4 in the bed, 0.3 here"), std::string::npos) << c.err;
  const Result d = run(dir, "dilatant-chute", "--out " + (dir / "d") + " --bed " + (dir / "a/bed.bin"));
  EXPECT_EQ(d.exit_code, 1);
  EXPECT_NE(d.err.find("prepared by shear_cell"), std::string::npos) << d.err;
}

TEST(Executables, SettlingBeyondItsLimitIsAnErrorNamingTheLimit) {
  ScratchDir dir;
  // 2 ms is less than the 10 ms compaction alone: the bed cannot be at rest by then.
  const Result r = run(dir, "dilatant-shear-cell",
                       "--out " + (dir / "a") + cell + " --set shear_cell.settle_max_time=0.002");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not at rest"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shear_cell.settle_max_time"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "a")) << "a failed preparation left an output directory";
}

}  // namespace
}  // namespace dilatant::test

namespace dilatant::test {
namespace {

// The compacted and settled packing (sheared_bed.hpp) is a dense random packing at
// rest: its middle half between 0.55 (random loose packing of frictional spheres) and
// 0.64 (random close packing), no particle below the floor or left far above the bed.
TEST(ShearedBed, CompactedAndSettledPackingIsDenseAndAtRest) {
  ShearedBedSpec spec;
  spec.count = 600;
  spec.length_x = spec.length_y = 4e-3;
  const ShearedBed bed = settle_sheared_bed(spec);
  ASSERT_EQ(bed.particles.size(), 600u);
  double top = 0, ke = 0, m = 0;
  for (const ParticleInit& p : bed.particles) {
    EXPECT_GE(p.position.z, p.radius * 0.99) << "particle " << p.id << " below the floor";
    top = std::max(top, p.position.z);
  }
  double solid = 0;
  for (const ParticleInit& p : bed.particles) {
    const double mass = spec.material.density * 4.0 / 3.0 * pi * p.radius * p.radius * p.radius;
    ke += 0.5 * mass * dot(p.velocity, p.velocity), m += mass;
    if (p.position.z > 0.25 * top && p.position.z < 0.75 * top)
      solid += 4.0 / 3.0 * pi * p.radius * p.radius * p.radius;
  }
  const double phi = solid / (spec.length_x * spec.length_y * 0.5 * top);
  EXPECT_GT(phi, 0.55);
  EXPECT_LT(phi, 0.64);
  // At rest by settle()'s own criterion, rms speed below 1 % of sqrt(g d); settle()
  // divides by the expected mean mass, which this sample's misses by about 1 %: 2 % slack.
  EXPECT_LT(std::sqrt(2 * ke / m), 1.02 * 0.01 * std::sqrt(spec.settle_gravity * spec.mean_diameter));
}

}  // namespace
}  // namespace dilatant::test
