// Checkpoint and restart: N steps + resume to 2N gives the same frame datasets and
// time series as 2N steps in one go; an interrupted run (SIGTERM) resumes exactly;
// an earlier run is never overwritten unless asked.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <string>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

void expect_same_frames(const std::string& a_path, const std::string& b_path) {
  const io::FrameReader a(a_path), b(b_path);
  ASSERT_EQ(a.steps(), b.steps());
  for (int64_t step : a.steps()) {
    const io::Frame x = a.read(step), y = b.read(step);
    EXPECT_EQ(x.time, y.time);
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.position, y.position) << "step " << step;
    EXPECT_EQ(x.velocity, y.velocity) << "step " << step;
    EXPECT_EQ(x.angular_velocity, y.angular_velocity) << "step " << step;
    EXPECT_EQ(x.radius, y.radius);
    EXPECT_EQ(x.mass, y.mass);
    EXPECT_EQ(x.group, y.group);
    EXPECT_EQ(x.contact_ids, y.contact_ids) << "step " << step;
    EXPECT_EQ(x.contact_force, y.contact_force) << "step " << step;
    EXPECT_EQ(x.contact_branch, y.contact_branch) << "step " << step;
    EXPECT_EQ(x.wall_contact_id, y.wall_contact_id);
    EXPECT_EQ(x.wall_contact_force, y.wall_contact_force);
    EXPECT_EQ(x.wall_contact_point, y.wall_contact_point);
  }
}

const std::string cell_args =
    std::string(" ") + small_cell("shear_cell") + " --frame-every 0.001 --set run.checkpoint_every=2";

TEST(Restart, ResumedShearCellIsBitwiseTheUninterruptedRun) {
  ScratchDir dir;
  ASSERT_EQ(run(dir, "dilatant-shear-cell", "--out " + (dir / "a") + cell_args + " --steps 6000").exit_code, 0);
  ASSERT_EQ(run(dir, "dilatant-shear-cell", "--out " + (dir / "b") + cell_args + " --steps 3000").exit_code, 0);
  const Result r = run(dir, "dilatant-shear-cell", "--out " + (dir / "b") + " --resume --steps 6000 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_frames(dir / "a/frames.h5", dir / "b/frames.h5");
  EXPECT_EQ(read_text(dir / "a/series.csv"), read_text(dir / "b/series.csv"));
}

// A checkpoint carried to another machine without its frame file (the campaign stores
// checkpoints, never frames): the continuation writes its frames into a new frames.h5
// and the series is the uninterrupted run's.
TEST(Restart, ResumesFromACheckpointWithoutItsFrameFile) {
  ScratchDir dir;
  ASSERT_EQ(run(dir, "dilatant-shear-cell", "--out " + (dir / "a") + cell_args + " --steps 6000").exit_code, 0);
  ASSERT_EQ(run(dir, "dilatant-shear-cell", "--out " + (dir / "b") + cell_args + " --steps 4000").exit_code, 0);
  std::filesystem::remove(dir / "b/frames.h5");
  const Result r = run(dir, "dilatant-shear-cell", "--out " + (dir / "b") + " --resume --steps 6000 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir / "a/series.csv"), read_text(dir / "b/series.csv"));
  const io::FrameReader a(dir / "a/frames.h5"), b(dir / "b/frames.h5");
  ASSERT_EQ(b.steps(), (std::vector<int64_t>{5000, 6000}));  // frames every 1000 steps after 4000
  for (int64_t step : b.steps()) EXPECT_EQ(a.read(step).position, b.read(step).position) << "step " << step;
  // The new file's metadata is complete: the analysis reads its mean diameter and gravity.
  EXPECT_EQ(a.metadata().domain.mean_diameter, b.metadata().domain.mean_diameter);
  EXPECT_EQ(a.metadata().domain.gravity, b.metadata().domain.gravity);
}

// A checkpoint of the previous format (version 5, with the pair forces kept for output
// and the j-side sums; tests/data/checkpoint_v5/README.md) still loads, and the run
// continues to the bytes that the version which wrote it continued to: the study's
// unfinished runs are stored in it.
TEST(Restart, AVersion5CheckpointContinuesAsTheBuildThatWroteIt) {
  ScratchDir dir;
  const std::string data = std::string(DILATANT_TEST_DATA_DIR) + "/checkpoint_v5";
  std::filesystem::copy(data + "/run", dir / "b");
  const Result r = run(dir, "dilatant-shear-cell", "--out " + (dir / "b") + " --resume --steps 3000 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_frames(data + "/expected_frames.h5", dir / "b/frames.h5");
  EXPECT_EQ(read_text(data + "/expected_series.csv"), read_text(dir / "b/series.csv"));
}

TEST(Restart, HopperFramesAfterTheCheckpointAreRewrittenExactly) {
  ScratchDir dir;
  const std::string args =
      " --set particles.count=300 --set hopper.wall_height=0.03 --set hopper.depth=4e-3 --frame-every 0.001"
      " --set run.checkpoint_every=3 --quiet";
  ASSERT_EQ(run(dir, "dilatant-hopper", "--out " + (dir / "a") + args + " --steps 8000").exit_code, 0);
  ASSERT_EQ(run(dir, "dilatant-hopper", "--out " + (dir / "b") + args + " --steps 8000").exit_code, 0);
  // Pretend b was killed after step 8000's frames but its last checkpoint was at
  // step 6000: point checkpoint.latest back (its files are kept for this test).
  ASSERT_EQ(run(dir, "dilatant-hopper", "--out " + (dir / "c") + args + " --steps 6000").exit_code, 0);
  for (const char* f : {"checkpoint-6000.engine", "checkpoint-6000.state", "checkpoint.latest"})
    std::filesystem::copy_file(dir / (std::string("c/") + f), dir / (std::string("b/") + f),
                               std::filesystem::copy_options::overwrite_existing);
  const Result r = run(dir, "dilatant-hopper", "--out " + (dir / "b") + " --resume --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_frames(dir / "a/frames.h5", dir / "b/frames.h5");
  EXPECT_EQ(read_text(dir / "a/series.csv"), read_text(dir / "b/series.csv"));
}

// SIGTERM once the run is under way (5 rows of series.csv, step 5000 of 40000),
// keyed to its progress, not to a wall-clock delay, which a fast or a loaded machine
// turns into a signal after the end or during the packing. The run in `out` exits
// 143 with a checkpoint between two steps; returns what it printed.
Result stopped_by_sigterm(const ScratchDir& dir, const std::string& out, const std::string& args) {
  const std::string series = out + "/series.csv";
  return run_command(dir, "sh -c 'DILATANT_CACHE_DIR=" + (dir / "cache") + " " + program_path("dilatant-shear-cell") +
                              " --out " + out + args + " & pid=$!; while kill -0 $pid 2>/dev/null && [ $(cat " +
                              series + " 2>/dev/null | wc -l) -lt 6 ]; do sleep 0.02; done; kill -TERM $pid; wait $pid'");
}

// A 40000-step run in a, the same run in b stopped by SIGTERM (exit 143 with a
// checkpoint at or after its last frame), then b resumed: the frames and series of
// a. Returns how many frames b had when it stopped.
std::size_t frames_before_stop_then_resume(const ScratchDir& dir, const std::string& frame_every) {
  const std::string args = " " + std::string(small_cell("shear_cell")) + " --frame-every " + frame_every + " --steps 40000";
  EXPECT_EQ(run(dir, "dilatant-shear-cell", "--out " + (dir / "a") + args).exit_code, 0);
  const Result stopped = stopped_by_sigterm(dir, dir / "b", args);
  EXPECT_EQ(stopped.exit_code, 143) << stopped.err;
  EXPECT_NE(stopped.err.find("continue with --resume"), std::string::npos) << stopped.err;
  std::size_t frames = 0;
  {  // closed before the resume: HDF5 would share this open file with later readers
    const io::FrameReader partial(dir / "b/frames.h5");
    frames = partial.steps().size();
    const long long checkpointed = std::stoll(read_text(dir / "b/checkpoint.latest"));
    if (frames > 0) {
      EXPECT_GE(checkpointed, partial.steps().back());  // at the stop, between frames or at one
    }
    EXPECT_GT(checkpointed, 0);
    EXPECT_LT(checkpointed, 40000);
  }
  const Result r = run(dir, "dilatant-shear-cell", "--out " + (dir / "b") + " --resume --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_same_frames(dir / "a/frames.h5", dir / "b/frames.h5");
  EXPECT_EQ(read_text(dir / "a/series.csv"), read_text(dir / "b/series.csv"));
  return frames;
}

TEST(Restart, SigtermWritesACheckpointThenResumesExactly) {
  ScratchDir dir;
  EXPECT_GE(frames_before_stop_then_resume(dir, "0.002"), 1u);
}

// With frames far apart (here only the first and the last), a stop does not wait for
// the next frame: it is acted on at the next series row, between two frames.
TEST(Restart, SigtermDoesNotWaitForTheNextFrame) {
  ScratchDir dir;
  EXPECT_EQ(frames_before_stop_then_resume(dir, "0.04"), 1u);  // the initial frame only
}

TEST(Restart, EarlierOutputIsNeverOverwrittenUnlessAsked) {
  ScratchDir dir;
  const std::string args = " --out " + (dir / "a") + " --set particles.count=50 --duration 0.001 --quiet";
  ASSERT_EQ(run(dir, "dilatant-box", args).exit_code, 0);
  const std::string before = read_text(dir / "a/frames.h5");
  const Result again = run(dir, "dilatant-box", args + " --set material.friction=0.3");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("frames.h5: exists; refusing to overwrite an earlier run"), std::string::npos) << again.err;
  EXPECT_EQ(read_text(dir / "a/frames.h5"), before);
  const Result physics = run(dir, "dilatant-box", "--out " + (dir / "a") + " --resume --set material.friction=0.3");
  EXPECT_EQ(physics.exit_code, 1);
  EXPECT_NE(physics.err.find("only run.* keys may change"), std::string::npos) << physics.err;
  EXPECT_EQ(run(dir, "dilatant-box", args + " --overwrite --set material.friction=0.3").exit_code, 0);
  EXPECT_NE(read_text(dir / "a/config.toml").find("friction = 0.3"), std::string::npos);
  const Result nothing = run(dir, "dilatant-box", "--out " + (dir / "none") + " --resume");
  EXPECT_EQ(nothing.exit_code, 1);
  EXPECT_NE(nothing.err.find("nothing to resume"), std::string::npos) << nothing.err;
}

// --resume of a finished run asking for fewer steps than it has is refused (exit 1,
// saying so), and asking for exactly as many is a reported no-op (exit 0).
TEST(Restart, ResumingAFinishedRunWithFewerStepsSaysNothingToDo) {
  ScratchDir dir;
  const std::string out = " --out " + (dir / "a") + " --set particles.count=50";
  ASSERT_EQ(run(dir, "dilatant-box", out + " --duration 0.002 --quiet").exit_code, 0);
  const std::string frames = read_text(dir / "a/frames.h5");
  const Result shorter = run(dir, "dilatant-box", "--out " + (dir / "a") + " --resume --duration 0.001");
  EXPECT_EQ(shorter.exit_code, 1);
  EXPECT_NE(shorter.err.find("past the requested end"), std::string::npos) << shorter.err;
  EXPECT_NE(shorter.err.find("(--duration): nothing to do"), std::string::npos) << shorter.err;
  EXPECT_EQ(read_text(dir / "a/frames.h5"), frames);
  const Result same = run(dir, "dilatant-box", "--out " + (dir / "a") + " --resume --duration 0.002");
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.err.find("already reached step"), std::string::npos) << same.err;
}

// --overwrite replaces an earlier run only once the new one has started: an import
// that fails (here a data file with an id used twice, found when the state is built)
// exits 1 naming the file and line, and the earlier frames and config stay as they
// were.
TEST(Restart, OverwriteWithABadImportLosesNothing) {
  ScratchDir dir;
  const std::string out = " --out " + (dir / "a") + " --quiet";
  ASSERT_EQ(run(dir, "dilatant-box", out + " --set particles.count=50 --duration 0.001").exit_code, 0);
  const std::string frames = read_text(dir / "a/frames.h5"), config = read_text(dir / "a/config.toml"),
                    final_dump = read_text(dir / "a/final.dump");
  ASSERT_FALSE(final_dump.empty());
  {
    std::ofstream bad(dir / "bad.data");
    bad << "LIGGGHTS data file\n\n2 atoms\n1 atom types\n0 0.01 xlo xhi\n0 0.01 ylo yhi\n0 0.01 zlo zhi\n\n"
           "Atoms\n\n1 1 0.001 2500 0.005 0.005 0.005\n1 1 0.001 2500 0.005 0.005 0.002\n";
  }
  const Result failed =
      run(dir, "dilatant-box", out + " --overwrite --duration 0.001 --set box.import_data=" + (dir / "bad.data"));
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_NE(failed.err.find("bad.data:12: atom id 1 appears twice"), std::string::npos) << failed.err;
  EXPECT_EQ(read_text(dir / "a/frames.h5"), frames);
  EXPECT_EQ(read_text(dir / "a/config.toml"), config);
  EXPECT_EQ(read_text(dir / "a/final.dump"), final_dump);
  // A bad config value with --overwrite: refused before anything is touched.
  const Result bad_config = run(dir, "dilatant-box", out + " --overwrite --set material.restitution=1.5");
  EXPECT_EQ(bad_config.exit_code, 1);
  EXPECT_NE(bad_config.err.find("key 'material.restitution' = 1.5"), std::string::npos) << bad_config.err;
  EXPECT_EQ(read_text(dir / "a/frames.h5"), frames);
  EXPECT_EQ(read_text(dir / "a/final.dump"), final_dump);
}

}  // namespace
}  // namespace dilatant::test
