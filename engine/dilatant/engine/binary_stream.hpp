#pragma once
// Raw little-endian binary I/O for checkpoints: vectors as (count, bytes), and a
// checksum over every byte at the end. The reader takes the whole file in memory,
// checks every size against the bytes left before allocating, and the checksum once
// the caller has read the header, so a truncated, corrupted or foreign file is an
// error naming the file, never garbage or an absurd allocation.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "dilatant/engine/error.hpp"

namespace dilatant {

/// 64-bit FNV-1a over 8-byte words (then the tail bytes): detects flipped bytes,
/// truncation and swapped blocks; not a defence against a crafted file (the loaders'
/// consistency checks are). Fed piece by piece: the words run across the pieces.
class CheckpointChecksum {
 public:
  void add(const char* data, std::size_t size) {
    // An empty array's data() may be null, and memcpy from null is undefined even for
    // 0 bytes (UBSan: "null pointer passed as argument 2").
    if (size == 0) return;
    if (carried_ > 0) {  // complete the word the last piece began
      const std::size_t take = size < 8 - carried_ ? size : 8 - carried_;
      std::memcpy(carry_ + carried_, data, take);
      carried_ += take, data += take, size -= take;
      if (carried_ < 8) return;
      mix_word(carry_);
      carried_ = 0;
    }
    for (; size >= 8; data += 8, size -= 8) mix_word(data);
    std::memcpy(carry_, data, size);
    carried_ = size;
  }
  /// The sum of everything added (the bytes after the last whole word one by one).
  uint64_t value() const {
    uint64_t h = h_;
    for (std::size_t k = 0; k < carried_; ++k) h = (h ^ static_cast<unsigned char>(carry_[k])) * 0x100000001b3ULL;
    return h;
  }

 private:
  void mix_word(const char* p) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    h_ = (h_ ^ w) * 0x100000001b3ULL;
    h_ ^= h_ >> 29;
  }
  uint64_t h_ = 0xcbf29ce484222325ULL;
  char carry_[8] = {};
  std::size_t carried_ = 0;
};

inline uint64_t checkpoint_checksum(const char* data, std::size_t size) {
  CheckpointChecksum sum;
  sum.add(data, size);
  return sum.value();
}

/// Writes straight to the file, summing as it goes (a copy of the whole checkpoint in
/// memory cost a 38 MB copy and its page faults for the 53,125-particle hopper).
class BinaryWriter {
 public:
  explicit BinaryWriter(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) throw SimulationError(path + ": cannot write checkpoint");
  }
  template <class T> void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&v, sizeof v);
  }
  template <class V> void array(const V& v) {
    value(static_cast<uint64_t>(v.size()));
    append(v.data(), v.size() * sizeof(v[0]));
  }
  void finish() {
    const uint64_t sum = sum_.value();
    out_.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    out_.flush();
    if (!out_) throw SimulationError(path_ + ": writing the checkpoint failed (disk full?)");
  }
 private:
  void append(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    sum_.add(c, n);
    out_.write(c, static_cast<std::streamsize>(n));
  }
  std::string path_;
  std::ofstream out_;
  CheckpointChecksum sum_;
};

class BinaryReader {
 public:
  explicit BinaryReader(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SimulationError(path + ": cannot open checkpoint");
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size < 0) throw SimulationError(path + ": cannot read checkpoint");
    bytes_.resize(static_cast<std::size_t>(size));
    if (!in.read(bytes_.data(), size)) throw SimulationError(path + ": cannot read checkpoint");
  }
  /// From memory (tests, fuzzing): `source` names it in messages.
  BinaryReader(std::vector<char> bytes, std::string source) : path_(std::move(source)), bytes_(std::move(bytes)) {}

  template <class T> void value(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    take(&v, sizeof v);
  }
  template <class V> void array(V& v) {
    uint64_t n = 0;
    value(n);
    if (n > (bytes_.size() - at_) / sizeof(v[0]))
      throw SimulationError(path_ + ": checkpoint is truncated or corrupt (an array of " + std::to_string(n) +
                            " elements, " + std::to_string(bytes_.size() - at_) + " bytes left)");
    v.resize(static_cast<std::size_t>(n));
    take(v.data(), static_cast<std::size_t>(n) * sizeof(v[0]));
  }
  /// The last 8 bytes are the checksum of all before them.
  void verify_checksum() const {
    uint64_t stored = 0;
    if (bytes_.size() < sizeof stored) throw SimulationError(path_ + ": checkpoint is truncated");
    const std::size_t body = bytes_.size() - sizeof stored;
    std::memcpy(&stored, bytes_.data() + body, sizeof stored);
    if (stored != checkpoint_checksum(bytes_.data(), body))
      throw SimulationError(path_ + ": checkpoint is corrupt (checksum mismatch): resume from another one or rerun");
  }
  /// Everything but the checksum has been read.
  void expect_end() const {
    if (bytes_.size() - at_ != sizeof(uint64_t))
      throw SimulationError(path_ + ": checkpoint is corrupt (" + std::to_string(bytes_.size() - at_) +
                            " bytes where the 8-byte checksum should end it)");
  }
  const std::string& source() const { return path_; }

 private:
  void take(void* p, std::size_t n) {
    if (n > bytes_.size() - at_) throw SimulationError(path_ + ": checkpoint is truncated or corrupt");
    if (n) std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string path_;
  std::vector<char> bytes_;
  std::size_t at_ = 0;
};

}  // namespace dilatant
