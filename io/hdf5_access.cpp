#include "hdf5_access.hpp"

#include <algorithm>

#include "dilatant/io/io_error.hpp"
#include "hdf5_handle.hpp"

namespace dilatant::io::detail {

std::string Location::object(const std::string& name) const {
  if (name.empty()) return path.empty() ? "/" : path;
  return (path == "/" ? "" : path) + "/" + name;
}

void Location::fail(const std::string& name, const std::string& what) const {
  throw IoError(file + ": " + object(name) + ": " + what);
}

namespace {

// Rows per chunk: big enough for good compression, small enough to stay in cache.
constexpr hsize_t max_chunk_rows = 16384;

Handle open_dataset(const Location& at, const std::string& name) {
  if (!has_link(at.id, name)) at.fail(name, "dataset is missing");
  Handle dataset = dataset_handle(H5Dopen2(at.id, name.c_str(), H5P_DEFAULT));
  if (!dataset.valid()) at.fail(name, "cannot open dataset");
  return dataset;
}

Handle open_attribute(const Location& at, const std::string& name) {
  if (!has_attribute(at.id, name)) at.fail("", "attribute '" + name + "' is missing");
  Handle attribute = attribute_handle(H5Aopen(at.id, name.c_str(), H5P_DEFAULT));
  if (!attribute.valid()) at.fail("", "cannot open attribute '" + name + "'");
  return attribute;
}

// Element count of an attribute's dataspace, checked against what we expect.
void check_attribute_shape(const Location& at, const std::string& name, hid_t attribute, hssize_t expected) {
  Handle space = dataspace_handle(H5Aget_space(attribute));
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count != expected) {
    at.fail("", "attribute '" + name + "' has " + std::to_string(count) + " elements, expected " +
                    std::to_string(expected));
  }
}

void check_attribute_class(const Location& at, const std::string& name, hid_t attribute, H5T_class_t expected) {
  Handle type = type_handle(H5Aget_type(attribute));
  if (H5Tget_class(type.get()) != expected) at.fail("", "attribute '" + name + "' has the wrong type");
}

void write_attribute_raw(const Location& at, const std::string& name, hid_t file_type, hid_t memory_type,
                         const void* data, hsize_t count) {
  if (has_attribute(at.id, name)) H5Adelete(at.id, name.c_str());
  Handle space = dataspace_handle(count == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr));
  Handle attribute = attribute_handle(H5Acreate2(at.id, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                                 H5P_DEFAULT));
  if (!attribute.valid() || H5Awrite(attribute.get(), memory_type, data) < 0) {
    at.fail("", "cannot write attribute '" + name + "'");
  }
}

template <class T>
T read_scalar_attribute(const Location& at, const std::string& name, hid_t memory_type, H5T_class_t cls) {
  Handle attribute = open_attribute(at, name);
  check_attribute_class(at, name, attribute.get(), cls);
  check_attribute_shape(at, name, attribute.get(), 1);
  T value{};
  if (H5Aread(attribute.get(), memory_type, &value) < 0) at.fail("", "cannot read attribute '" + name + "'");
  return value;
}

template <class T>
std::array<T, 3> read_triple_attribute(const Location& at, const std::string& name, hid_t memory_type,
                                       H5T_class_t cls) {
  Handle attribute = open_attribute(at, name);
  check_attribute_class(at, name, attribute.get(), cls);
  check_attribute_shape(at, name, attribute.get(), 3);
  std::array<T, 3> value{};
  if (H5Aread(attribute.get(), memory_type, value.data()) < 0) {
    at.fail("", "cannot read attribute '" + name + "'");
  }
  return value;
}

}  // namespace

bool has_attribute(hid_t object, const std::string& name) { return H5Aexists(object, name.c_str()) > 0; }

bool has_link(hid_t group, const std::string& name) { return H5Lexists(group, name.c_str(), H5P_DEFAULT) > 0; }

void write_dataset(const Location& at, const std::string& name, const void* data, hid_t memory_type,
                   hid_t file_type, std::size_t rows, std::size_t cols, const std::string& units,
                   const DatasetLayout& layout) {
  const int rank = cols == 1 ? 1 : 2;
  const hsize_t dims[2] = {rows, cols};
  // A chunked dataset needs chunk dims > 0; an empty one is made extensible instead.
  const hsize_t max_dims[2] = {rows == 0 ? H5S_UNLIMITED : rows, cols};
  Handle space = dataspace_handle(H5Screate_simple(rank, dims, max_dims));
  Handle create = plist_handle(H5Pcreate(H5P_DATASET_CREATE));
  const hsize_t chunk[2] = {std::clamp<hsize_t>(rows, 1, max_chunk_rows), cols};
  H5Pset_chunk(create.get(), rank, chunk);
  if (layout.deflate_level > 0) {
    H5Pset_shuffle(create.get());  // byte-shuffle first: doubles compress much better
    H5Pset_deflate(create.get(), static_cast<unsigned>(layout.deflate_level));
  }
  Handle dataset = dataset_handle(
      H5Dcreate2(at.id, name.c_str(), file_type, space.get(), H5P_DEFAULT, create.get(), H5P_DEFAULT));
  if (!dataset.valid()) at.fail(name, "cannot create dataset");
  if (rows > 0 && H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    at.fail(name, "cannot write dataset");
  }
  const Location dataset_at{dataset.get(), at.file, at.object(name)};
  write_attribute(dataset_at, "units", units);
}

std::size_t read_dataset(const Location& at, const std::string& name, hid_t memory_type,
                         H5T_class_t expected_class, std::size_t cols, long long expected_rows,
                         const std::function<void*(std::size_t rows)>& allocate) {
  Handle dataset = open_dataset(at, name);
  Handle type = type_handle(H5Dget_type(dataset.get()));
  if (H5Tget_class(type.get()) != expected_class) {
    at.fail(name, expected_class == H5T_FLOAT ? "expected floating-point data" : "expected integer data");
  }
  Handle space = dataspace_handle(H5Dget_space(dataset.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 1};
  const int expected_rank = cols == 1 ? 1 : 2;
  if (rank != expected_rank) {
    at.fail(name, "rank " + std::to_string(rank) + ", expected " + std::to_string(expected_rank));
  }
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (dims[1] != cols) {
    at.fail(name, std::to_string(dims[1]) + " columns, expected " + std::to_string(cols));
  }
  if (expected_rows >= 0 && dims[0] != static_cast<hsize_t>(expected_rows)) {
    at.fail(name, std::to_string(dims[0]) + " rows, expected " + std::to_string(expected_rows));
  }
  void* destination = allocate(dims[0]);
  if (dims[0] > 0 && H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, destination) < 0) {
    at.fail(name, "cannot read data (file truncated or corrupt?)");
  }
  return dims[0];
}

void write_attribute(const Location& at, const std::string& name, double value) {
  write_attribute_raw(at, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, 0);
}
void write_attribute(const Location& at, const std::string& name, std::int64_t value) {
  write_attribute_raw(at, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, 0);
}
void write_attribute(const Location& at, const std::string& name, int value) {
  write_attribute_raw(at, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value, 0);
}
void write_attribute(const Location& at, const std::string& name, const std::array<double, 3>& value) {
  write_attribute_raw(at, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value.data(), 3);
}
void write_attribute(const Location& at, const std::string& name, const std::array<int, 3>& value) {
  write_attribute_raw(at, name, H5T_STD_I32LE, H5T_NATIVE_INT, value.data(), 3);
}

void write_attribute(const Location& at, const std::string& name, const std::string& value) {
  // Variable-length UTF-8: h5py returns these as str, not bytes.
  Handle type = type_handle(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const char* text = value.c_str();
  write_attribute_raw(at, name, type.get(), type.get(), &text, 0);
}

double read_double_attribute(const Location& at, const std::string& name) {
  return read_scalar_attribute<double>(at, name, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}
std::int64_t read_int_attribute(const Location& at, const std::string& name) {
  return read_scalar_attribute<std::int64_t>(at, name, H5T_NATIVE_INT64, H5T_INTEGER);
}
std::array<double, 3> read_double3_attribute(const Location& at, const std::string& name) {
  return read_triple_attribute<double>(at, name, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}
std::array<int, 3> read_int3_attribute(const Location& at, const std::string& name) {
  return read_triple_attribute<int>(at, name, H5T_NATIVE_INT, H5T_INTEGER);
}

std::string read_string_attribute(const Location& at, const std::string& name) {
  Handle attribute = open_attribute(at, name);
  check_attribute_class(at, name, attribute.get(), H5T_STRING);
  check_attribute_shape(at, name, attribute.get(), 1);
  Handle file_type = type_handle(H5Aget_type(attribute.get()));
  if (H5Tis_variable_str(file_type.get()) > 0) {
    Handle memory_type = type_handle(H5Tcopy(H5T_C_S1));
    H5Tset_size(memory_type.get(), H5T_VARIABLE);
    H5Tset_cset(memory_type.get(), H5Tget_cset(file_type.get()));
    char* text = nullptr;
    if (H5Aread(attribute.get(), memory_type.get(), &text) < 0) {
      at.fail("", "cannot read attribute '" + name + "'");
    }
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  // Fixed-length strings (written by other tools) are accepted too.
  const std::size_t size = H5Tget_size(file_type.get());
  std::string value(size, '\0');
  if (H5Aread(attribute.get(), file_type.get(), value.data()) < 0) {
    at.fail("", "cannot read attribute '" + name + "'");
  }
  value.resize(std::min(value.size(), value.find('\0')));
  return value;
}

}  // namespace dilatant::io::detail
