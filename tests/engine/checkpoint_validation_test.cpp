// Set-up checks and checkpoint validation (issue 15): an empty particle set, a box far
// larger than its particles need and a non-finite radius are errors, not crashes or
// absurd allocations; ids far sparser than the particles set up in little memory; a checkpoint with
// flipped bytes, cut short or with an absurd array size is refused before anything
// is allocated, and a valid one loads to the same state.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#include "dilatant/common/vec3.hpp"
#include "dilatant/engine/binary_stream.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/error.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/material.hpp"
#include "physics_support.hpp"

namespace {

using dilatant::Simulation;
using dilatant::SimulationError;

dilatant::Domain box(double side) {
  dilatant::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {side, side, side};
  d.periodic = {true, true, true};
  return d;
}

std::string setup_error(Simulation& sim) {
  try {
    sim.setup();
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

TEST(SetupChecks, EmptyParticleSet) {
  Simulation sim(box(0.01), {dtest::table1()}, dtest::table1_settings());
  EXPECT_EQ(setup_error(sim), "no particles to simulate");
}

TEST(SetupChecks, SparseIdsSetUpWithoutAnIndexSizedByTheLargest) {
  Simulation sim(box(0.01), {dtest::table1()}, dtest::table1_settings());
  sim.add_particle({1, {0.003, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 4e-4});
  sim.add_particle({std::numeric_limits<int64_t>::max(), {0.007, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, 4e-4});
  EXPECT_EQ(setup_error(sim), "");  // a table by id would ask for 64 EB
  EXPECT_EQ(sim.particles().id[sim.index_of(std::numeric_limits<int64_t>::max())], std::numeric_limits<int64_t>::max());
  EXPECT_THROW(sim.index_of(2), SimulationError);
}

TEST(SetupChecks, BoxFarLargerThanItsParticlesNeed) {
  Simulation sim(box(1.0), {dtest::table1()}, dtest::table1_settings());  // 1 m for 0.8 mm grains: 1e9 cells
  sim.add_particle({1, {0.5, 0.5, 0.5}, {0, 0, 0}, {0, 0, 0}, 4e-4});
  EXPECT_NE(setup_error(sim).find("the box is far larger than its particles need"), std::string::npos);
}

TEST(SetupChecks, NonFiniteRadius) {
  Simulation sim(box(0.01), {dtest::table1()}, dtest::table1_settings());
  EXPECT_THROW(sim.add_particle({1, {0.005, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, std::numeric_limits<double>::infinity()}),
               SimulationError);
  EXPECT_THROW(sim.add_particle({1, {0.005, 0.005, 0.005}, {0, 0, 0}, {0, 0, 0}, std::numeric_limits<double>::quiet_NaN()}),
               SimulationError);
}

class CheckpointValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    Simulation sim(box(0.004), {dtest::table1()}, dtest::table1_settings());
    for (int k = 0; k < 8; ++k)
      sim.add_particle({k, {0.0005 + 0.0009 * (k % 4), 0.001 + 0.002 * (k / 4), 0.002}, {0.01 * k, 0, 0}, {0, 0, 0}, 4e-4});
    sim.run(50);
    sim.save_checkpoint(path);
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string all = text.str();
    bytes.assign(all.begin(), all.end());
    step = sim.step();
  }
  void TearDown() override { std::filesystem::remove(path); }

  // Loads `b` (its checksum recomputed when asked) into a fresh simulation.
  std::string load_error(std::vector<char> b, bool fix_checksum) {
    if (fix_checksum) {
      const uint64_t sum = dilatant::checkpoint_checksum(b.data(), b.size() - 8);
      std::memcpy(b.data() + b.size() - 8, &sum, 8);
    }
    Simulation sim(box(0.004), {dtest::table1()}, dtest::table1_settings());
    dilatant::BinaryReader r(std::move(b), "test.engine");
    try {
      sim.load_checkpoint(r);
    } catch (const SimulationError& e) {
      return e.what();
    }
    EXPECT_EQ(sim.step(), step);
    return "";
  }

  std::string path = (std::filesystem::temp_directory_path() / ("dilatant_ckpt_" + std::to_string(::getpid()))).string();
  std::vector<char> bytes;
  int64_t step = 0;
};

TEST_F(CheckpointValidation, ValidCheckpointLoads) { EXPECT_EQ(load_error(bytes, false), ""); }

TEST_F(CheckpointValidation, FlippedBytesFailTheChecksum) {
  for (std::size_t at : {std::size_t{13}, bytes.size() / 2, bytes.size() - 9}) {
    std::vector<char> b = bytes;
    b[at] = static_cast<char>(b[at] ^ 1);
    EXPECT_EQ(load_error(b, false), "test.engine: checkpoint is corrupt (checksum mismatch): resume from another one or rerun");
  }
}

TEST_F(CheckpointValidation, AbsurdArraySizeIsRefusedBeforeAllocating) {
  // The first array (the particle ids) follows magic, version, step, time and the wall count.
  std::vector<char> b = bytes;
  const uint64_t absurd = uint64_t{1} << 50;
  std::memcpy(b.data() + 8 + 4 + 8 + 8 + 8, &absurd, 8);
  EXPECT_NE(load_error(b, true).find("an array of 1125899906842624 elements"), std::string::npos);
}

TEST_F(CheckpointValidation, InconsistentStateWithAValidChecksumIsRefused) {
  // Eight particles' ids become seven: the store's fields no longer have one length.
  std::vector<char> b(bytes.begin(), bytes.begin() + 36);
  const uint64_t seven = 7;
  b.insert(b.end(), reinterpret_cast<const char*>(&seven), reinterpret_cast<const char*>(&seven) + 8);
  b.insert(b.end(), bytes.begin() + 44, bytes.begin() + 44 + 7 * 8);
  b.insert(b.end(), bytes.begin() + 44 + 8 * 8, bytes.end());
  EXPECT_NE(load_error(b, true).find("corrupt checkpoint (particle fields of unequal length"), std::string::npos);
}

TEST_F(CheckpointValidation, TruncatedCheckpoint) {
  std::vector<char> b(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2));
  EXPECT_NE(load_error(b, true).find("truncated or corrupt"), std::string::npos);
}

}  // namespace

namespace dilatant::test {
namespace {

// The writer sums the checkpoint piece by piece as it writes; the reader sums the whole
// file at once. Pieces of every length from 0 to 17 bytes, so that words straddle them
// at every offset: the sums must agree (and differ for a flipped byte).
TEST(CheckpointChecksum, PiecesSumAsTheWhole) {
  std::vector<char> bytes(1000);
  for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<char>((k * 131 + 7) % 251);
  const uint64_t whole = checkpoint_checksum(bytes.data(), bytes.size());
  CheckpointChecksum pieces;
  std::size_t at = 0;
  for (std::size_t n = 0; at < bytes.size(); n = (n + 1) % 18) {
    const std::size_t take = std::min(n, bytes.size() - at);
    pieces.add(bytes.data() + at, take);
    at += take;
  }
  pieces.add(nullptr, 0);  // an empty array's data() may be null
  EXPECT_EQ(pieces.value(), whole);
  bytes[500] ^= 1;
  EXPECT_NE(checkpoint_checksum(bytes.data(), bytes.size()), whole);
}

// An empty array (a run with no contacts yet) is saved from data() == nullptr: adding
// nothing from a null pointer leaves the sum as it was, without touching the pointer
// (undefined behaviour before; scripts/sanitize.sh's UBSan reported it).
TEST(CheckpointChecksum, EmptyPieceFromNullAddsNothing) {
  const char bytes[11] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  CheckpointChecksum sum;
  sum.add(nullptr, 0);
  sum.add(bytes, 3);  // a word begun: the carried bytes must stay as they are
  sum.add(nullptr, 0);
  sum.add(bytes + 3, 8);
  sum.add(nullptr, 0);
  EXPECT_EQ(sum.value(), checkpoint_checksum(bytes, sizeof bytes));
  std::vector<double> empty;
  EXPECT_EQ(CheckpointChecksum().value(), checkpoint_checksum(reinterpret_cast<const char*>(empty.data()), 0));
}

}  // namespace
}  // namespace dilatant::test
