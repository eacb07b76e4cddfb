#pragma once
// A frame file whose writer did not close it (a write failed, or the process was
// killed) may hold a half-rewritten frame index: its earlier frames read, but HDF5
// cannot safely add to it (issue 15: a resumed run failed to create its next frame).
// Such a file carries a marker beside it, `<file>.open`, made when a writer opens it
// and removed when the writer closes it cleanly; a resume that finds the marker
// copies the complete frames it keeps into a new file that replaces the old one.
#include <cstdint>
#include <string>

#include "dilatant/io/frame_writer.hpp"

namespace dilatant::io::detail {

/// "<path>.open": present while a writer has the file open, and after it failed.
std::string open_marker_path(const std::string& frame_path);

/// Replaces `path` by a new file with its metadata and its complete frames up to step
/// `up_to` (every one if negative), written with `options`' compression and viewer
/// datasets. Throws IoError (naming the file) when the old frames cannot be read.
void rebuild_frame_file(const std::string& path, std::int64_t up_to, const WriterOptions& options);

}  // namespace dilatant::io::detail
