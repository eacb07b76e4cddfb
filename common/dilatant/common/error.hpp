#pragma once
// The one error hierarchy. Every message is complete on its own (a program prints
// what() after its name); the types say whose fault it is:
//   Error
//   ├── InputError       a file, key or option the user gave is wrong (names the
//   │                    file, the key or line, the value and what is allowed)
//   ├── SimulationError  a run can no longer produce meaningful results (non-finite
//   │                    values, absurd overlaps, a particle outside a bounded box)
//   └── IoError          reading or writing a file failed (names the file and, for
//                        HDF5, the object)
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace dilatant {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where in the input a fault is; what is unknown stays empty (line 0).
struct InputLocation {
  std::string file;
  std::string key;
  std::size_t line = 0;
  std::string value;
};

class InputError : public Error {
 public:
  using Where = InputLocation;
  explicit InputError(const std::string& message, Where where = {}) : Error(message), where_(std::move(where)) {}
  const Where& where() const { return where_; }

 private:
  Where where_;
};

class SimulationError : public Error {
 public:
  using Error::Error;
};

class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace dilatant
