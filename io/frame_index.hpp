#pragma once
// Which frame groups a file holds, split into complete ones (with `time`) and the rest.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace dilatant::io::detail {

struct FrameEntry {
  std::int64_t step;
  std::string name;  // group name under /frames
};

struct FrameIndex {
  std::vector<FrameEntry> complete;    // sorted by step
  std::vector<std::string> incomplete;  // group names lacking the `time` attribute
};

FrameIndex index_frames(hid_t file, const std::string& file_name);

}  // namespace dilatant::io::detail
