// A disk that fills while a frame is written (issue 15): reproduced without root by
// the file size limit (ulimit -f), which fails writes as a full disk does (EFBIG; the
// executables ignore SIGXFSZ). The run must exit 1 naming the frame file, keep every
// earlier frame readable, and --resume must continue from the last checkpoint to the
// bytes of an uninterrupted run.
#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "scenario_test_support.hpp"

namespace dilatant::test {
namespace {

// 1000 particles, a frame and a series row every 100 steps, a checkpoint every two
// frames: the frame file grows by about 60 KB a frame and a frame reserves about
// 390 KB before it is written, so a 600 KB limit stops the run at its fifth frame.
const std::string args = " --quiet --set run.frame_every=1e-4 --set run.series_every=1e-4 "
                         "--set run.checkpoint_every=2 --duration 0.001";

TEST(DiskFull, FrameWriteFailureKeepsEarlierFramesAndResumes) {
  ScratchDir dir;
  const Result full = run_command(
      dir, "bash -c 'ulimit -f 600; exec " + program_path("dilatant-box") + " --out " + (dir / "run") + args + "'");
  ASSERT_EQ(full.exit_code, 1) << full.err;  // not a signal (SIGXFSZ, SIGSEGV at exit)
  EXPECT_NE(full.err.find((dir / "run") + "/frames.h5: no room for the frame at step"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("file size limit"), std::string::npos) << full.err;
  {
    const io::FrameReader frames(dir / "run/frames.h5");
    ASSERT_GE(frames.steps().size(), 2u);
    for (int64_t step : frames.steps()) EXPECT_EQ(frames.read(step).particle_count(), 1000u);
  }
  const Result resumed = run(dir, "dilatant-box", "--out " + (dir / "run") + " --resume --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  ASSERT_EQ(run(dir, "dilatant-box", "--out " + (dir / "whole") + args).exit_code, 0);
  const io::FrameReader a(dir / "run/frames.h5"), b(dir / "whole/frames.h5");
  ASSERT_EQ(a.steps(), b.steps());
  ASSERT_EQ(a.steps().size(), 11u);
  EXPECT_EQ(a.read(1000).position, b.read(1000).position);
  EXPECT_EQ(a.read(1000).contact_force, b.read(1000).contact_force);
  EXPECT_EQ(read_text(dir / "run/series.csv"), read_text(dir / "whole/series.csv"));
}

}  // namespace
}  // namespace dilatant::test
