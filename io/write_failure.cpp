#include "write_failure.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dilatant/io/io_error.hpp"
#include "space_reservation.hpp"

namespace dilatant::io::detail {

void detach_from_disk(hid_t file) {
  const int fd = descriptor_of(file);
  if (fd < 0) return;
  const int null = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  if (null < 0) return;
  ::dup2(null, fd);  // closes the file on disk atomically; fd now writes to /dev/null
  ::close(null);
}

void check_still_at_path(hid_t file, const std::string& path) {
  const int fd = descriptor_of(file);
  struct stat open_file {}, at_path {};
  if (fd < 0 || ::fstat(fd, &open_file) != 0) return;
  if (::stat(path.c_str(), &at_path) == 0 && at_path.st_dev == open_file.st_dev && at_path.st_ino == open_file.st_ino)
    return;
  throw IoError(path + ": the frame file was removed or replaced during the run; the frames written to it are lost "
                       "with it (--resume continues from the last checkpoint into a new frame file)");
}

}  // namespace dilatant::io::detail
