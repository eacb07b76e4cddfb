// Damaged files: incomplete frames are skipped; missing or malformed data raise
// IoError naming the file and the dataset.
#include <cstdint>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <initializer_list>
#include <signal.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/frame_writer.hpp"
#include "dilatant/io/io_error.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "io_test_support.hpp"

namespace dilatant::io::test {
namespace {

std::string write_three_frames(const ScratchDir& dir) {
  const std::string path = dir.file("frames.h5");
  FrameWriter writer(path, sample_metadata());
  for (std::int64_t step : {0, 10, 20}) writer.append(sample_frame(step, 8, 5, 1));
  return path;
}

// Raw HDF5 edits that our writer would never make.
void edit_file(const std::string& path, const std::function<void(hid_t)>& edit) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  edit(file);
  H5Fclose(file);
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const IoError& e) {
    return e.what();
  }
  return "(no IoError)";
}

TEST(FrameErrors, FrameWithoutTimeIsSkipped) {
  ScratchDir dir;
  const std::string path = write_three_frames(dir);
  // Simulate a run killed mid-frame: the last group lost its `time` attribute.
  edit_file(path, [](hid_t file) { H5Adelete_by_name(file, "/frames/0000000020", "time", H5P_DEFAULT); });
  // And a group that holds only a couple of datasets.
  edit_file(path, [](hid_t file) {
    const hid_t g = H5Gcreate2(file, "/frames/0000000030", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(g);
  });
  FrameReader reader(path);
  EXPECT_EQ(reader.steps(), (std::vector<std::int64_t>{0, 10}));
  EXPECT_EQ(reader.read(10).position, sample_frame(10, 8, 5, 1).position);
  EXPECT_THROW(reader.read(20), IoError);
}

TEST(FrameErrors, AppendDropsIncompleteFrames) {
  ScratchDir dir;
  const std::string path = write_three_frames(dir);
  edit_file(path, [](hid_t file) { H5Adelete_by_name(file, "/frames/0000000020", "time", H5P_DEFAULT); });
  WriterOptions append;
  append.mode = OpenMode::append;
  {
    FrameWriter writer(path, RunMetadata{}, append);
    writer.append(sample_frame(20, 8, 5, 1));  // the rerun of the lost frame
  }
  FrameReader reader(path);
  EXPECT_EQ(reader.steps(), (std::vector<std::int64_t>{0, 10, 20}));
}

TEST(FrameErrors, MissingDatasetIsNamed) {
  ScratchDir dir;
  const std::string path = write_three_frames(dir);
  edit_file(path, [](hid_t file) { H5Ldelete(file, "/frames/0000000010/mass", H5P_DEFAULT); });
  FrameReader reader(path);
  const std::string message = error_of([&] { reader.read(10); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("/frames/0000000010/mass"), std::string::npos) << message;
  EXPECT_NE(message.find("missing"), std::string::npos) << message;
}

TEST(FrameErrors, WrongShapeIsNamed) {
  ScratchDir dir;
  const std::string path = write_three_frames(dir);
  edit_file(path, [](hid_t file) {
    H5Ldelete(file, "/frames/0000000000/radius", H5P_DEFAULT);
    const hsize_t dims[1] = {3};  // 3 radii for 8 particles
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t d = H5Dcreate2(file, "/frames/0000000000/radius", H5T_IEEE_F64LE, space, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
    const double values[3] = {1, 2, 3};
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
    H5Dclose(d);
    H5Sclose(space);
  });
  FrameReader reader(path);
  const std::string message = error_of([&] { reader.read(0); });
  EXPECT_NE(message.find("/frames/0000000000/radius: 3 rows, expected 8"), std::string::npos) << message;
}

TEST(FrameErrors, MissingMetadataIsNamed) {
  ScratchDir dir;
  const std::string path = write_three_frames(dir);
  edit_file(path, [](hid_t file) { H5Adelete_by_name(file, "/domain", "density", H5P_DEFAULT); });
  const std::string message = error_of([&] { FrameReader reader(path); });
  EXPECT_NE(message.find("/domain: attribute 'density' is missing"), std::string::npos) << message;
}

TEST(FrameErrors, NotAnHdf5File) {
  ScratchDir dir;
  const std::string path = dir.file("junk.h5");
  std::ofstream(path) << "not hdf5";
  const std::string message = error_of([&] { FrameReader reader(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(error_of([&] { FrameReader reader(dir.file("absent.h5")); }), "(no IoError)");
}

// A writer killed by SIGKILL at an arbitrary moment: every frame the reader lists
// must read back exactly. Several kill times make it likely one lands mid-frame.
TEST(FrameErrors, KilledWriterLeavesCompletedFramesReadable) {
  for (int attempt = 0; attempt < 4; ++attempt) {
    ScratchDir dir;
    const std::string path = dir.file("frames.h5");
    // The child says when its first frame is complete, so a loaded machine cannot
    // make the kill land before any frame exists; the kill then comes at a
    // different moment of a later frame on each attempt.
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(ready[0]);
      FrameWriter writer(path, sample_metadata());
      for (std::int64_t step = 0;; ++step) {
        writer.append(sample_frame(step, 20000, 30000, 10));
        if (step == 0) {
          const char one = 1;
          if (write(ready[1], &one, 1) != 1) _exit(1);
          close(ready[1]);
        }
      }
    }
    close(ready[1]);
    char byte = 0;
    ASSERT_EQ(read(ready[0], &byte, 1), 1) << "writer died before its first frame";
    close(ready[0]);
    usleep(static_cast<useconds_t>(20000 + 37000 * attempt));
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    FrameReader reader(path);
    ASSERT_FALSE(reader.steps().empty()) << "writer produced no frame in time";
    for (std::int64_t step : reader.steps()) {
      EXPECT_EQ(reader.read(step).contact_force, sample_frame(step, 20000, 30000, 10).contact_force);
    }
  }
}

}  // namespace
}  // namespace dilatant::io::test
