#pragma once
#include <stdexcept>
#include <string>

namespace dilatant::io {

// Every failure of the frame reader and writer: the message names the file and,
// where one is involved, the HDF5 object (e.g. "run.h5: /frames/0000000100/mass: ...").
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dilatant::io
