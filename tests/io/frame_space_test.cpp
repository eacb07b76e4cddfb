// The frame writer under a file size limit (a full disk as far as writes see it): a
// forked child sets RLIMIT_FSIZE, ignores SIGXFSZ and appends frames until the writer
// refuses one. The refusal must come before HDF5 writes anything of that frame, so
// the parent reads back every frame the child stored, and a writer reopened for
// appending (a resume) continues the file.
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/frame_writer.hpp"
#include "dilatant/io/io_error.hpp"
#include "io_test_support.hpp"

namespace dilatant::io::test {
namespace {

// Frames of 2000 particles and 6000 contacts: about 600 KB uncompressed each, so a
// 3 MB limit admits a few and then refuses one.
constexpr std::size_t particles = 2000, contacts = 6000;
constexpr rlim_t limit_bytes = 3 << 20;

std::string read_text(const std::string& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "r")) {
    char buf[512];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    std::fclose(f);
  }
  return text;
}

// In the child: frames until the writer refuses one; exit status = frames stored,
// or 200 + a code when something else went wrong.
[[noreturn]] void write_until_refused(const std::string& path, const std::string& message_file) {
  std::signal(SIGXFSZ, SIG_IGN);
  const rlimit limit{limit_bytes, limit_bytes};
  if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(201);
  int stored = 0;
  try {
    FrameWriter writer(path, sample_metadata(), WriterOptions{OpenMode::overwrite, 0, false, -1});
    for (; stored < 100; ++stored) writer.append(sample_frame(10 * stored, particles, contacts, 4));
  } catch (const IoError& e) {
    if (FILE* f = std::fopen(message_file.c_str(), "w")) std::fputs(e.what(), f), std::fclose(f);
    ::_exit(stored);
  } catch (...) {
    ::_exit(202);
  }
  ::_exit(203);  // the limit never came
}

TEST(FrameSpace, FileSizeLimitRefusesAFrameAndKeepsTheEarlierOnes) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5"), message = dir.file("message.txt");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) write_until_refused(path, message);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << WTERMSIG(status);
  const int stored = WEXITSTATUS(status);
  ASSERT_GE(stored, 1);
  ASSERT_LT(stored, 100) << "exit status " << stored;
  const std::string what = read_text(message);
  EXPECT_NE(what.find(path + ": no room for the frame at step " + std::to_string(10 * stored)), std::string::npos)
      << what;
  EXPECT_NE(what.find("file size limit"), std::string::npos) << what;
  {
    const FrameReader reader(path);
    ASSERT_EQ(reader.steps().size(), static_cast<std::size_t>(stored));
    for (int64_t step : reader.steps()) EXPECT_EQ(reader.read(step).particle_count(), particles);
  }
  {
    WriterOptions append;
    append.mode = OpenMode::append;
    append.write_xdmf = false;
    FrameWriter writer(path, sample_metadata(), append);
    writer.append(sample_frame(10 * stored, particles, contacts, 4));
  }
  EXPECT_EQ(FrameReader(path).steps().size(), static_cast<std::size_t>(stored + 1));
}

}  // namespace
}  // namespace dilatant::io::test
