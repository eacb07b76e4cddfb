// What a resume reads (issue 15): a checkpoint or run state with flipped bytes or cut
// short, a series shorter than its checkpoint, a config.toml whose physics changed
// since the checkpoint: each is refused with exit 1 naming the file (or key), where
// before some crashed and others continued with wrong state. A signal during settling
// stops at once.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>

#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

namespace fs = std::filesystem;

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

class ResumeSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(run(dir, "dilatant-box", "--out " + (dir / "run") + " --quiet --set particles.count=50 --steps 100").exit_code, 0);
    fs::copy(dir / "run", dir / "good", fs::copy_options::recursive);
  }
  Result resume() { return run(dir, "dilatant-box", "--out " + (dir / "run") + " --resume --quiet --steps 200"); }
  void restore() {
    fs::remove_all(dir / "run");
    fs::copy(dir / "good", dir / "run", fs::copy_options::recursive);
  }
  void expect_refused(const Result& r, const std::string& fragment) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << "want '" << fragment << "' in: " << r.err;
  }
  ScratchDir dir;
};

TEST_F(ResumeSafety, TheUntouchedRunResumes) { EXPECT_EQ(resume().exit_code, 0) << resume().err; }

TEST_F(ResumeSafety, FlippedOrMissingCheckpointBytesAreRefused) {
  const std::string engine = dir / "run/checkpoint-100.engine";
  const std::string bytes = read_text(engine);
  for (std::size_t at : {std::size_t{20}, bytes.size() / 2, bytes.size() - 3}) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    write(engine, flipped);
    expect_refused(resume(), engine + ": checkpoint is corrupt (checksum mismatch)");
    restore();
  }
  write(engine, bytes.substr(0, bytes.size() / 3));
  expect_refused(resume(), engine + ": checkpoint is corrupt (checksum mismatch)");
  restore();
  write(engine, bytes.substr(0, 10));
  expect_refused(resume(), engine + ": checkpoint is truncated or corrupt");
}

TEST_F(ResumeSafety, EditedRunStateIsRefused) {
  const std::string state = dir / "run/checkpoint-100.state";
  std::string text = read_text(state);
  const std::size_t at = text.find("run.series_bytes i ");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 19, "9");  // a series grown tenfold
  write(state, text);
  expect_refused(resume(), state + ": corrupt run state (checksum mismatch)");
}

TEST_F(ResumeSafety, SeriesShorterThanItsCheckpointIsRefused) {
  const std::string series = dir / "run/series.csv";
  write(series, read_text(series).substr(0, 20));
  expect_refused(resume(), series + ": 20 bytes, but the checkpoint at step 100 stored");
}

TEST_F(ResumeSafety, ChangedPhysicsInConfigTomlIsRefused) {
  const std::string config = dir / "run/config.toml";
  std::string text = read_text(config);
  const std::size_t at = text.find("friction = 0.4");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "friction = 0.5");
  write(config, text);
  expect_refused(resume(), config + ": key 'material.friction' = 0.5, but the run was checkpointed with 0.4");
  restore();
  // run.* keys may change: the documented override.
  const Result longer =
      run(dir, "dilatant-box", "--out " + (dir / "run") + " --resume --quiet --set run.series_every=5e-5 --steps 200");
  EXPECT_EQ(longer.exit_code, 0) << longer.err;
}

TEST(StopDuringSettling, SigtermEndsTheSettlingAtOnce) {
  ScratchDir dir;
  // The default shear cell (7400 particles) prepares its bed for several seconds (its
  // own bed cache, so that it does prepare); a stop one second in must end it at once
  // (the signal's default action before the run's handler is installed, or the
  // settling's check within a chunk of 1000 steps: well under 10 s), leaving nothing.
  const auto start = std::chrono::steady_clock::now();
  const Result r = run_command(dir, "DILATANT_CACHE_DIR=" + (dir / "cache") + " timeout --preserve-status -s TERM 1 " +
                                        program_path("dilatant-shear-cell") + " --quiet --out " + (dir / "run"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 128 + 15) << r.err;
  EXPECT_LT(seconds, 10.0);
  EXPECT_FALSE(fs::exists(dir / "run")) << "a stopped preparation leaves no output directory";
}

}  // namespace
}  // namespace dilatant::test
