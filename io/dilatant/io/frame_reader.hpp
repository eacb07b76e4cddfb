#pragma once
// Reads a frame file (docs/frame-format.md). Only complete frame groups (with the
// `time` attribute, written last) are listed; errors are IoError naming file and dataset.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::io {

// Which optional parts of a frame to read; id, position, radius, mass and group
// are always read. Leaving parts out saves decompression time.
struct FrameParts {
  bool velocity = true;
  bool angular_velocity = true;
  bool contacts = true;
  bool wall_contacts = true;
};

class FrameReader {
 public:
  explicit FrameReader(const std::string& path);
  ~FrameReader();
  FrameReader(const FrameReader&) = delete;
  FrameReader& operator=(const FrameReader&) = delete;

  const RunMetadata& metadata() const;
  const std::vector<std::int64_t>& steps() const;  // complete frames, increasing
  Frame read(std::int64_t step, const FrameParts& parts = {}) const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dilatant::io
