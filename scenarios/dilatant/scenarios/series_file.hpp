#pragma once
// The time-series CSV of a run (time, step, then the scenario's columns), flushed
// with every frame. A restart truncates it to the length its checkpoint recorded.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace dilatant {

class SeriesFile {
 public:
  /// New file with a header line; fails if it cannot be created.
  SeriesFile(const std::string& path, const std::vector<std::string>& columns);
  /// Existing file cut back to `bytes` (a checkpoint's length), then appended to.
  SeriesFile(const std::string& path, int64_t bytes);
  ~SeriesFile();
  SeriesFile(const SeriesFile&) = delete;
  SeriesFile& operator=(const SeriesFile&) = delete;

  void write(double time, int64_t step, const std::vector<double>& values);
  void flush();
  /// Bytes written so far (after flush: the file's length).
  int64_t bytes() const { return bytes_; }

 private:
  std::string path_;
  FILE* file_ = nullptr;
  int64_t bytes_ = 0;
};

}  // namespace dilatant
