#include "space_reservation.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "dilatant/io/io_error.hpp"

namespace dilatant::io::detail {

int descriptor_of(hid_t file) {
  void* handle = nullptr;
  if (H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) < 0 || handle == nullptr) return -1;
  return *static_cast<int*>(handle);
}

namespace {

std::uint64_t end_of_allocation(hid_t file) {
  haddr_t eoa = 0;
  if (H5Fget_eoa(file, &eoa) < 0) return 0;
  return static_cast<std::uint64_t>(eoa);
}

}  // namespace

void reserve_space(hid_t file, const std::string& path, std::uint64_t bytes, const std::string& what) {
  const int fd = descriptor_of(file);
  if (fd < 0) return;
  const std::uint64_t start = end_of_allocation(file);
  const std::string need = path + ": no room for " + what + " (needs up to " + std::to_string(bytes) +
                           " bytes after the file's " + std::to_string(start) + "): ";
  const std::string intact = "; the frames stored before it are intact (free space, then --resume)";
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      start + bytes > static_cast<std::uint64_t>(limit.rlim_cur))
    throw IoError(need + "above the file size limit (ulimit -f) of " + std::to_string(limit.rlim_cur) + " bytes" +
                  intact);
  struct stat info {};
  const off_t size_before = ::fstat(fd, &info) == 0 ? info.st_size : -1;
  const int rc = ::posix_fallocate(fd, static_cast<off_t>(start), static_cast<off_t>(bytes));
  if (rc == 0) return;
  if (size_before >= 0 && ::ftruncate(fd, size_before) != 0) {
    // Nothing more to do: HDF5 never reads past its end of allocation.
  }
  if (rc == EOPNOTSUPP || rc == EINVAL) return;  // a file system without allocation: write unprotected
  throw IoError(need + std::strerror(rc) + intact);
}

void release_unused_space(hid_t file) {
  const int fd = descriptor_of(file);
  const std::uint64_t eoa = end_of_allocation(file);
  struct stat info {};
  if (fd < 0 || eoa == 0 || ::fstat(fd, &info) != 0) return;
  if (static_cast<std::uint64_t>(info.st_size) > eoa && ::ftruncate(fd, static_cast<off_t>(eoa)) != 0) {
    // A failed cut leaves unused bytes past the end of allocation, which readers ignore.
  }
}

}  // namespace dilatant::io::detail
