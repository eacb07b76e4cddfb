#pragma once
// Disk space for the next write, claimed before HDF5 writes any of it.
//
// HDF5 keeps a frame's changed metadata in memory and writes it at the flush, some of
// it in place (the /frames group's index). A disk that fills during that flush leaves
// the index half rewritten and every earlier frame unreadable. So the space a frame
// can take is allocated first (posix_fallocate past the end of the file's allocated
// space): if the disk or the file size limit (ulimit -f) cannot hold it, nothing has
// been written and the file is exactly as the last flush left it. Once the frame is
// flushed, what it did not use is given back (the file cut to HDF5's end of
// allocation).
#include <hdf5.h>

#include <cstdint>
#include <string>

namespace dilatant::io::detail {

/// The file descriptor of the sec2 (POSIX) driver the writer uses; -1 for another driver.
int descriptor_of(hid_t file);

/// Throws IoError naming `path`, the bytes asked for and the reason (no space, file
/// size limit), with the file unchanged. `what` names the write ("the frame at step 40").
void reserve_space(hid_t file, const std::string& path, std::uint64_t bytes, const std::string& what);

/// Cuts the file back to HDF5's end of allocation (the unused part of a reservation).
void release_unused_space(hid_t file);

}  // namespace dilatant::io::detail
