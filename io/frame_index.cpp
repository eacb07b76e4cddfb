#include "frame_index.hpp"

#include <algorithm>

#include "hdf5_access.hpp"
#include "hdf5_handle.hpp"
#include "metadata_io.hpp"

namespace dilatant::io::detail {

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

}  // namespace

FrameIndex index_frames(hid_t file, const std::string& file_name) {
  FrameIndex index;
  if (!has_link(file, frames_group_name)) return index;
  Handle frames = group_handle(H5Gopen2(file, frames_group_name, H5P_DEFAULT));
  const Location at{frames.get(), file_name, std::string("/") + frames_group_name};
  if (!frames.valid()) at.fail("", "cannot open group");

  std::vector<std::string> names;
  hsize_t position = 0;
  if (H5Literate(frames.get(), H5_INDEX_NAME, H5_ITER_INC, &position, collect_name, &names) < 0) {
    at.fail("", "cannot list frame groups");
  }
  for (const std::string& name : names) {
    Handle group = group_handle(H5Gopen2(frames.get(), name.c_str(), H5P_DEFAULT));
    // A run killed while writing a frame leaves a group without `time` (written last).
    if (!group.valid() || !has_attribute(group.get(), "time") || !has_attribute(group.get(), "step")) {
      index.incomplete.push_back(name);
      continue;
    }
    const Location group_at{group.get(), file_name, at.object(name)};
    index.complete.push_back({read_int_attribute(group_at, "step"), name});
  }
  std::sort(index.complete.begin(), index.complete.end(),
            [](const FrameEntry& a, const FrameEntry& b) { return a.step < b.step; });
  return index;
}

}  // namespace dilatant::io::detail
