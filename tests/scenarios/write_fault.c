/* Fault injection for the frame-write tests (LD_PRELOAD): once a process has written
 * DILATANT_FAULT_AFTER times to files whose path ends in DILATANT_FAULT_SUFFIX, every
 * later write to such a file fails with EIO (a disk's I/O error), or with the errno
 * DILATANT_FAULT_ERRNO names; with DILATANT_FAULT_ACTION=unlink the file is removed at
 * that write instead (the write itself goes on, into the removed file).
 * DILATANT_FAULT_AFTER=-1 fails nothing and prints, at exit, how many such writes there
 * were. HDF5's POSIX driver writes with pwrite. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

static long writes_seen = 0;

static char target[PATH_MAX];

static int watched(int fd) {
  const char* suffix = getenv("DILATANT_FAULT_SUFFIX");
  if (!suffix || !*suffix) return 0;
  char link[64];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, target, sizeof target - 1);
  if (n <= 0) return 0;
  target[n] = 0;
  const size_t ls = strlen(suffix), lt = (size_t)n;
  return lt >= ls && strcmp(target + lt - ls, suffix) == 0;
}

static void report(void) { fprintf(stderr, "write_fault: %ld writes\n", writes_seen); }

/* Whether this write must fail (errno set). */
static int must_fail(int fd) {
  if (!watched(fd)) return 0;
  const char* after = getenv("DILATANT_FAULT_AFTER");
  const long limit = after ? atol(after) : -1;
  if (writes_seen++ == 0 && limit < 0) atexit(report);
  if (limit < 0 || writes_seen <= limit) return 0;
  const char* action = getenv("DILATANT_FAULT_ACTION");
  if (action && strcmp(action, "unlink") == 0) {
    if (writes_seen == limit + 1) unlink(target);
    return 0;
  }
  const char* code = getenv("DILATANT_FAULT_ERRNO");
  errno = code ? atoi(code) : EIO;
  return 1;
}

ssize_t pwrite(int fd, const void* buf, size_t count, off_t offset) {
  static ssize_t (*real)(int, const void*, size_t, off_t) = 0;
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
  if (must_fail(fd)) return -1;
  return real(fd, buf, count, offset);
}

ssize_t pwrite64(int fd, const void* buf, size_t count, off_t offset) {
  static ssize_t (*real)(int, const void*, size_t, off_t) = 0;
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite64");
  if (must_fail(fd)) return -1;
  return real(fd, buf, count, offset);
}

ssize_t write(int fd, const void* buf, size_t count) {
  static ssize_t (*real)(int, const void*, size_t) = 0;
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  if (fd > 2 && must_fail(fd)) return -1;
  return real(fd, buf, count);
}
