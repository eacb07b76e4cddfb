#include "dilatant/scenarios/series_file.hpp"

#include <unistd.h>

#include "dilatant/common/error.hpp"

namespace dilatant {

SeriesFile::SeriesFile(const std::string& path, const std::vector<std::string>& columns) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw IoError(path + ": cannot create the time-series file");
  std::string header = "time,step";
  for (const std::string& c : columns) header += "," + c;
  header += "\n";
  std::fputs(header.c_str(), file_);
  bytes_ = static_cast<int64_t>(header.size());
  flush();
}

SeriesFile::SeriesFile(const std::string& path, int64_t bytes) : path_(path), bytes_(bytes) {
  if (::truncate(path.c_str(), static_cast<off_t>(bytes)) != 0)
    throw IoError(path + ": cannot cut the time series back to its checkpoint");
  file_ = std::fopen(path.c_str(), "a");
  if (!file_) throw IoError(path + ": cannot open the time-series file");
}

SeriesFile::~SeriesFile() {
  if (file_) std::fclose(file_);
}

void SeriesFile::write(double time, int64_t step, const std::vector<double>& values) {
  char buf[64];
  std::string line;
  std::snprintf(buf, sizeof buf, "%.9g,%lld", time, static_cast<long long>(step));
  line += buf;
  for (double v : values) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    line += buf;
  }
  line += "\n";
  if (std::fputs(line.c_str(), file_) < 0) throw IoError(path_ + ": writing the time series failed");
  bytes_ += static_cast<int64_t>(line.size());
}

void SeriesFile::flush() {
  if (std::fflush(file_) != 0) throw IoError(path_ + ": writing the time series failed (disk full?)");
}

}  // namespace dilatant
