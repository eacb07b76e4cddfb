#include "frame_rebuild.hpp"

#include <cstdio>

#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/io_error.hpp"

namespace dilatant::io::detail {

std::string open_marker_path(const std::string& frame_path) { return frame_path + ".open"; }

void rebuild_frame_file(const std::string& path, std::int64_t up_to, const WriterOptions& options) {
  const std::string stem = path.size() > 3 && path.compare(path.size() - 3, 3, ".h5") == 0 ? path.substr(0, path.size() - 3)
                                                                                           : path;
  const std::string fresh = stem + ".rebuild.h5";
  {
    const FrameReader old(path);
    WriterOptions copy = options;
    copy.mode = OpenMode::overwrite;
    copy.keep_frames_up_to = -1;
    FrameWriter writer(fresh, old.metadata(), copy);
    for (std::int64_t step : old.steps())
      if (up_to < 0 || step <= up_to) writer.append(old.read(step));
  }
  std::remove(xdmf_path_for(fresh).c_str());  // the sidecar is written for `path` by its writer
  if (std::rename(fresh.c_str(), path.c_str()) != 0)
    throw IoError(path + ": cannot replace it by its rebuilt copy " + fresh);
  std::remove(open_marker_path(path).c_str());
}

}  // namespace dilatant::io::detail
