#pragma once
// Writes a frame file (docs/frame-format.md): metadata once, then one group per
// frame, flushed after each so a killed run leaves every completed frame readable.
// An XDMF sidecar (same stem, .xmf) is rewritten after each frame for ParaView.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::io {

enum class OpenMode {
  create_new,  // fail if the file exists (default: never lose a finished run)
  overwrite,   // replace an existing file
  append,      // continue an existing file (restart); drops incomplete frame groups
};

struct WriterOptions {
  OpenMode mode = OpenMode::create_new;
  int deflate_level = 1;  // 0 disables compression
  bool write_xdmf = true;
  // append only: frames after this step are dropped (a restart from a checkpoint
  // rewrites them); negative keeps every complete frame.
  std::int64_t keep_frames_up_to = -1;
};

class FrameWriter {
 public:
  // For append the stored metadata is kept and `metadata` is ignored.
  FrameWriter(const std::string& path, const RunMetadata& metadata, WriterOptions options = {});
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Steps must increase strictly. Throws IoError on inconsistent array lengths.
  void append(const Frame& frame);

  std::size_t frame_count() const;
  const std::string& path() const;
  std::string xdmf_path() const;

 private:
  void write_frame_group(const Frame& frame);  // the frame's group and datasets, then the flush

  struct Impl;

  std::unique_ptr<Impl> impl_;
};

// "dir/run.h5" -> "dir/run.xmf"
std::string xdmf_path_for(const std::string& h5_path);

}  // namespace dilatant::io
