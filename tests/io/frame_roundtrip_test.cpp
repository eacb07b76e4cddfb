// Writing then reading gives back exactly what was written, in step order.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/frame_writer.hpp"
#include "dilatant/io/io_error.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "io_test_support.hpp"

namespace dilatant::io::test {
namespace {

void expect_same_frame(const Frame& a, const Frame& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.group, b.group);
  EXPECT_EQ(a.contact_ids, b.contact_ids);
  EXPECT_EQ(a.contact_force, b.contact_force);
  EXPECT_EQ(a.contact_branch, b.contact_branch);
  EXPECT_EQ(a.wall_contact_id, b.wall_contact_id);
  EXPECT_EQ(a.wall_contact_wall, b.wall_contact_wall);
  EXPECT_EQ(a.wall_contact_force, b.wall_contact_force);
  EXPECT_EQ(a.wall_contact_point, b.wall_contact_point);
}

TEST(FrameRoundTrip, MetadataAndFramesAreExact) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  const RunMetadata meta = sample_metadata();
  std::vector<Frame> frames = {sample_frame(0, 50, 70, 5), sample_frame(100, 50, 0, 0),
                               sample_frame(12345678901, 40000, 100000, 3)};
  {
    FrameWriter writer(path, meta);
    for (const Frame& f : frames) writer.append(f);
    EXPECT_EQ(writer.frame_count(), 3u);
  }
  FrameReader reader(path);
  const RunMetadata& m = reader.metadata();
  EXPECT_EQ(m.format_version, 1);
  EXPECT_EQ(m.dilatant_version, meta.dilatant_version);
  EXPECT_EQ(m.simd_arch, meta.simd_arch);
  EXPECT_EQ(m.threads, meta.threads);
  EXPECT_EQ(m.seed, meta.seed);
  EXPECT_EQ(m.scenario, meta.scenario);
  EXPECT_EQ(m.config, meta.config);
  EXPECT_EQ(m.domain.lo, meta.domain.lo);
  EXPECT_EQ(m.domain.hi, meta.domain.hi);
  EXPECT_EQ(m.domain.periodic, meta.domain.periodic);
  EXPECT_EQ(m.domain.gravity, meta.domain.gravity);
  EXPECT_EQ(m.domain.density, meta.domain.density);
  EXPECT_EQ(m.domain.mean_diameter, meta.domain.mean_diameter);

  ASSERT_EQ(reader.steps(), (std::vector<std::int64_t>{0, 100, 12345678901}));
  for (const Frame& f : frames) expect_same_frame(reader.read(f.step), f);
}

TEST(FrameRoundTrip, PartialReadLeavesOptionalPartsEmpty) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  {
    FrameWriter writer(path, sample_metadata());
    writer.append(sample_frame(5, 10, 20, 2));
  }
  FrameReader reader(path);
  FrameParts parts;
  parts.velocity = parts.angular_velocity = parts.contacts = parts.wall_contacts = false;
  const Frame f = reader.read(5, parts);
  EXPECT_EQ(f.position, sample_frame(5, 10, 20, 2).position);
  EXPECT_TRUE(f.velocity.empty());
  EXPECT_TRUE(f.contact_ids.empty());
  EXPECT_TRUE(f.wall_contact_id.empty());
}

TEST(FrameRoundTrip, RefusesToOverwriteUnlessAsked) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  { FrameWriter writer(path, sample_metadata()); }
  EXPECT_THROW(FrameWriter(path, sample_metadata()), IoError);
  WriterOptions overwrite;
  overwrite.mode = OpenMode::overwrite;
  FrameWriter writer(path, sample_metadata(), overwrite);
  writer.append(sample_frame(1, 3, 1, 0));
}

TEST(FrameRoundTrip, AppendContinuesAnExistingRun) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  {
    FrameWriter writer(path, sample_metadata());
    writer.append(sample_frame(1, 3, 1, 0));
  }
  WriterOptions append;
  append.mode = OpenMode::append;
  {
    FrameWriter writer(path, RunMetadata{}, append);
    EXPECT_EQ(writer.frame_count(), 1u);
    EXPECT_THROW(writer.append(sample_frame(1, 3, 1, 0)), IoError);  // steps must increase
    writer.append(sample_frame(2, 3, 1, 0));
  }
  FrameReader reader(path);
  EXPECT_EQ(reader.steps(), (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(reader.metadata().scenario, "shear_cell");
}

TEST(FrameRoundTrip, XdmfSidecarListsEveryFrame) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  FrameWriter writer(path, sample_metadata());
  writer.append(sample_frame(0, 4, 0, 0));
  writer.append(sample_frame(10, 6, 0, 0));
  EXPECT_EQ(writer.xdmf_path(), dir.file("frames.xmf"));
  std::ifstream in(writer.xdmf_path());
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  EXPECT_NE(xml.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(xml.find("frames.h5:/frames/0000000010/position"), std::string::npos);
  EXPECT_NE(xml.find("frames.h5:/frames/0000000010/velocity"), std::string::npos);
  EXPECT_NE(xml.find("frames.h5:/frames/0000000000/radius"), std::string::npos);
  EXPECT_NE(xml.find("NumberOfElements=\"6\""), std::string::npos);
}

// Resuming a file whose frames lack the viewer datasets (written before they existed,
// or with the sidecar off): those frames keep the plain point cloud, the new ones get
// the Polyvertex connectivity and the contact lines, with the counts read back.
TEST(FrameRoundTrip, XdmfSidecarOfAResumedFileWithoutViewerDatasets) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  {
    WriterOptions no_sidecar;
    no_sidecar.write_xdmf = false;
    FrameWriter writer(path, sample_metadata(), no_sidecar);
    writer.append(sample_frame(1, 5, 3, 0));
  }
  WriterOptions append;
  append.mode = OpenMode::append;
  {
    FrameWriter writer(path, RunMetadata{}, append);
    writer.append(sample_frame(2, 5, 4, 0));
  }
  FrameWriter reopened(path, RunMetadata{}, append);  // rewrites the sidecar from the file alone
  std::ifstream in(reopened.xdmf_path());
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  EXPECT_EQ(xml.find("frames.h5:/frames/0000000001/point_rows"), std::string::npos);
  EXPECT_EQ(xml.find("frames.h5:/frames/0000000001/contact_rows"), std::string::npos);
  EXPECT_NE(xml.find("frames.h5:/frames/0000000002/point_rows"), std::string::npos);
  EXPECT_NE(xml.find("<DataItem Dimensions=\"4 2\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
                     "frames.h5:/frames/0000000002/contact_rows"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("Polyline\" NumberOfElements=\"4\""), std::string::npos);
}

TEST(FrameRoundTrip, WriterRejectsInconsistentLengths) {
  ScratchDir dir;
  FrameWriter writer(dir.file("frames.h5"), sample_metadata());
  Frame f = sample_frame(0, 4, 2, 1);
  f.mass.pop_back();
  try {
    writer.append(f);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dilatant::io::test
