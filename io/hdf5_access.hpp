#pragma once
// Typed reads and writes of the datasets and attributes the frame format uses.
// Every failure throws IoError("<file>: <object path>: <what went wrong>").
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <hdf5.h>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace dilatant::io::detail {

// Names where we are, for error messages.
struct Location {
  hid_t id;
  std::string file;
  std::string path;  // HDF5 path of the group, e.g. "/frames/0000000100"
  std::string object(const std::string& name) const;
  [[noreturn]] void fail(const std::string& name, const std::string& what) const;
};

// Map a C++ element type to its native HDF5 memory type and little-endian file type.
template <class T> struct H5TypeOf;

template <> struct H5TypeOf<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
};
template <> struct H5TypeOf<std::int64_t> {
  static hid_t memory() { return H5T_NATIVE_INT64; }
  static hid_t file() { return H5T_STD_I64LE; }
};
template <> struct H5TypeOf<std::int32_t> {
  static hid_t memory() { return H5T_NATIVE_INT32; }
  static hid_t file() { return H5T_STD_I32LE; }
};
template <> struct H5TypeOf<std::uint8_t> {
  static hid_t memory() { return H5T_NATIVE_UINT8; }
  static hid_t file() { return H5T_STD_U8LE; }
};

struct DatasetLayout {
  int deflate_level = 1;
};

// rows x cols elements (cols == 1 writes a rank-1 dataset), chunked and compressed.
void write_dataset(const Location& at, const std::string& name, const void* data, hid_t memory_type,
                   hid_t file_type, std::size_t rows, std::size_t cols, const std::string& units,
                   const DatasetLayout& layout);

// Reads a dataset that must have exactly `cols` columns (rank 1 when cols == 1) and,
// if expected_rows >= 0, that many rows. Returns the row count.
std::size_t read_dataset(const Location& at, const std::string& name, hid_t memory_type,
                         H5T_class_t expected_class, std::size_t cols, long long expected_rows,
                         const std::function<void*(std::size_t rows)>& allocate);

// Element layout of the vectors we store: a scalar, or a fixed row of scalars.
template <class T> struct RowTraits {
  using Scalar = T;
  static constexpr std::size_t cols = 1;
};
template <class S, std::size_t N> struct RowTraits<std::array<S, N>> {
  using Scalar = S;
  static constexpr std::size_t cols = N;
  static_assert(sizeof(std::array<S, N>) == N * sizeof(S), "rows must be tightly packed");
};

template <class T>
void write_rows(const Location& at, const std::string& name, const std::vector<T>& values,
                const std::string& units, const DatasetLayout& layout) {
  using Scalar = typename RowTraits<T>::Scalar;
  write_dataset(at, name, values.data(), H5TypeOf<Scalar>::memory(), H5TypeOf<Scalar>::file(), values.size(),
                RowTraits<T>::cols, units, layout);
}

template <class T>
H5T_class_t expected_class_of() {
  if constexpr (std::is_floating_point_v<T>) {
    return H5T_FLOAT;
  } else {
    return H5T_INTEGER;
  }
}

template <class T>
std::vector<T> read_rows(const Location& at, const std::string& name, long long expected_rows) {
  using Scalar = typename RowTraits<T>::Scalar;
  std::vector<T> values;
  read_dataset(at, name, H5TypeOf<Scalar>::memory(), expected_class_of<Scalar>(), RowTraits<T>::cols,
               expected_rows, [&values](std::size_t rows) -> void* {
                 values.resize(rows);
                 return values.data();
               });
  return values;
}

bool has_attribute(hid_t object, const std::string& name);
bool has_link(hid_t group, const std::string& name);

void write_attribute(const Location& at, const std::string& name, double value);
void write_attribute(const Location& at, const std::string& name, std::int64_t value);
void write_attribute(const Location& at, const std::string& name, int value);
void write_attribute(const Location& at, const std::string& name, const std::string& value);
void write_attribute(const Location& at, const std::string& name, const std::array<double, 3>& value);
void write_attribute(const Location& at, const std::string& name, const std::array<int, 3>& value);

double read_double_attribute(const Location& at, const std::string& name);
std::int64_t read_int_attribute(const Location& at, const std::string& name);
std::string read_string_attribute(const Location& at, const std::string& name);
std::array<double, 3> read_double3_attribute(const Location& at, const std::string& name);
std::array<int, 3> read_int3_attribute(const Location& at, const std::string& name);

}  // namespace dilatant::io::detail
