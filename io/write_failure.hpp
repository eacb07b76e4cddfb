#pragma once
// What the writer does when a write fails for a reason other than a full disk (an I/O
// error, the file removed): nothing more reaches the file, so what the last flush left
// stays readable, and the process still exits cleanly.
//
// After a failed flush HDF5 still holds the frame's dirty metadata and writes it again
// when the file is closed (at the latest at exit), over an index it has half rewritten;
// that second attempt crashed inside the library (issue 15). Detaching points the
// driver's descriptor at /dev/null: HDF5's later writes succeed into nothing and its
// close completes, and the file keeps the bytes it had when the write failed.
#include <hdf5.h>

#include <string>

namespace dilatant::io::detail {

/// Detaches `file`'s descriptor from the file on disk (see above).
void detach_from_disk(hid_t file);

/// Throws IoError when `path` no longer names the file the writer has open (removed,
/// or replaced by another): frames written to it from now on would be lost.
void check_still_at_path(hid_t file, const std::string& path);

}  // namespace dilatant::io::detail
