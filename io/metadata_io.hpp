#pragma once
#include <hdf5.h>
// Root and /domain attributes <-> RunMetadata, and the frame group naming rule.
#include <cstdint>
#include <string>

#include "dilatant/io/run_metadata.hpp"

namespace dilatant::io::detail {

void write_metadata(hid_t file, const std::string& file_name, const RunMetadata& metadata);
RunMetadata read_metadata(hid_t file, const std::string& file_name);

inline const char* frames_group_name = "frames";
// "/frames/0000000100": zero-padded so name order is step order.
std::string frame_group_name(std::int64_t step);

}  // namespace dilatant::io::detail
