// Frame writes that fail for a reason other than a full disk (issue 15): an I/O error
// at any write of a frame (injected by tests/scenarios/write_fault.c, LD_PRELOADed)
// or the frame file removed during the run. The run exits 1 naming the file (never a
// signal: HDF5 crashed at exit after a failed flush), every frame stored before the
// failure stays readable, and --resume continues from the last checkpoint to the
// bytes of an uninterrupted run (rebuilding the frame file, whose index the failed
// frame may have half rewritten).
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "dilatant/io/frame_reader.hpp"
#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

// 200 particles, a frame and a series row every 100 steps, a checkpoint every two frames.
const std::string args = " --quiet --set particles.count=200 --set run.frame_every=1e-4 --set run.series_every=1e-4 "
                         "--set run.checkpoint_every=2 --duration 0.001";

// The box under the fault library: the watched file is frames.h5.
Result faulty_run(const ScratchDir& dir, const std::string& out, const std::string& fault) {
  return run_command(dir, "DILATANT_CACHE_DIR=" + (dir / "cache") + " DILATANT_FAULT_SUFFIX=/frames.h5 " + fault +
                              " ASAN_OPTIONS=verify_asan_link_order=0:${ASAN_OPTIONS} LD_PRELOAD=" + DILATANT_WRITE_FAULT_LIB +
                              " " + program_path("dilatant-box") + " --out " + out + args);
}

class WriteFailure : public ::testing::Test {
 protected:
  void SetUp() override {
    // The uninterrupted run, and how many writes its frame file takes.
    const Result counted = faulty_run(dir, dir / "whole", "DILATANT_FAULT_AFTER=-1");
    ASSERT_EQ(counted.exit_code, 0) << counted.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(counted.err, m, std::regex("write_fault: ([0-9]+) writes"))) << counted.err;
    writes = std::stol(m[1]);
    ASSERT_GT(writes, 100) << "11 frames";
  }
  // Resumes `out` and checks it against the uninterrupted run.
  void expect_resumes_to_the_whole_run(const std::string& out) {
    const Result resumed = run(dir, "dilatant-box", "--out " + out + " --resume --quiet");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    const io::FrameReader a(out + "/frames.h5"), b(dir / "whole/frames.h5");
    ASSERT_EQ(a.steps(), b.steps());
    for (int64_t step : {int64_t{500}, int64_t{1000}}) {
      EXPECT_EQ(a.read(step).position, b.read(step).position) << step;
      EXPECT_EQ(a.read(step).contact_force, b.read(step).contact_force) << step;
    }
    EXPECT_EQ(read_text(out + "/series.csv"), read_text(dir / "whole/series.csv"));
  }
  ScratchDir dir;
  long writes = 0;
};

TEST_F(WriteFailure, AnIoErrorAtAnyWriteOfAFrameKeepsTheEarlierFramesAndResumes) {
  // Every 13th write from the second frame's checkpoint on (a frame takes about
  // writes / 11, not a multiple of 13): the failure falls on each frame's datasets,
  // its metadata at the flush and the in-place update of the frame index, in turn.
  // Before the layout of frame_writer.cpp (frame_index_layout), failing the flush of
  // the frames that grew the index's name heap or split its node lost every frame.
  for (long after = writes / 4; after < writes - 1; after += 13) {
    SCOPED_TRACE("failing from write " + std::to_string(after + 1) + " of " + std::to_string(writes));
    const std::string out = dir / ("io" + std::to_string(after));
    const Result failed = faulty_run(dir, out, "DILATANT_FAULT_AFTER=" + std::to_string(after));
    ASSERT_EQ(failed.exit_code, 1) << failed.err;
    EXPECT_NE(failed.err.find(out + "/frames.h5: "), std::string::npos) << failed.err;
    EXPECT_NE(failed.err.find("the frames stored before it stay readable"), std::string::npos) << failed.err;
    {
      const io::FrameReader frames(out + "/frames.h5");
      ASSERT_GE(frames.steps().size(), 2u);
      for (int64_t step : frames.steps()) EXPECT_EQ(frames.read(step).particle_count(), 200u) << step;
    }
    expect_resumes_to_the_whole_run(out);
  }
}

TEST_F(WriteFailure, AFrameFileRemovedDuringTheRunIsReportedAndResumes) {
  const std::string out = dir / "removed";
  const Result failed = faulty_run(dir, out, "DILATANT_FAULT_ACTION=unlink DILATANT_FAULT_AFTER=" + std::to_string(writes / 2));
  ASSERT_EQ(failed.exit_code, 1) << failed.err;
  EXPECT_NE(failed.err.find(out + "/frames.h5: the frame file was removed or replaced during the run"), std::string::npos)
      << failed.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/frames.h5"));
  // A new frame file from the last checkpoint on.
  const Result resumed = run(dir, "dilatant-box", "--out " + out + " --resume --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const io::FrameReader a(out + "/frames.h5"), b(dir / "whole/frames.h5");
  ASSERT_FALSE(a.steps().empty());
  EXPECT_EQ(a.steps().back(), 1000);
  EXPECT_EQ(a.read(1000).position, b.read(1000).position);
  EXPECT_EQ(read_text(out + "/series.csv"), read_text(dir / "whole/series.csv"));
}

}  // namespace
}  // namespace dilatant::test
