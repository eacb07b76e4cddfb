#pragma once
// Raw little-endian binary I/O for checkpoints: vectors as (count, bytes). Every
// read is checked, so a truncated or foreign file is an error, not garbage.
#include <cstdint>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "dilatant/engine/error.hpp"

namespace dilatant {

class BinaryWriter {
 public:
  explicit BinaryWriter(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) throw SimulationError(path + ": cannot write checkpoint");
  }
  template <class T> void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class V> void array(const V& v) {
    value(static_cast<uint64_t>(v.size()));
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(v[0])));
  }
  void finish() {
    out_.flush();
    if (!out_) throw SimulationError(path_ + ": writing the checkpoint failed (disk full?)");
  }

 private:
  std::string path_;
  std::ofstream out_;
};

class BinaryReader {
 public:
  explicit BinaryReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw SimulationError(path + ": cannot open checkpoint");
  }
  template <class T> void value(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    check();
  }
  template <class V> void array(V& v) {
    uint64_t n = 0;
    value(n);
    if (n > (uint64_t{1} << 40)) throw SimulationError(path_ + ": corrupt checkpoint (absurd array size)");
    v.resize(static_cast<std::size_t>(n));
    in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(v[0])));
    check();
  }

 private:
  void check() {
    if (!in_) throw SimulationError(path_ + ": checkpoint is truncated or corrupt");
  }
  std::string path_;
  std::ifstream in_;
};

}  // namespace dilatant
