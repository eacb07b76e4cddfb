#include "metadata_io.hpp"

#include <array>
#include <cstdio>

#include "hdf5_access.hpp"
#include "hdf5_handle.hpp"

namespace dilatant::io::detail {

std::string frame_group_name(std::int64_t step) {
  char name[32];
  std::snprintf(name, sizeof(name), "%010lld", static_cast<long long>(step));
  return name;
}

void write_metadata(hid_t file, const std::string& file_name, const RunMetadata& metadata) {
  const Location root{file, file_name, "/"};
  write_attribute(root, "format_version", metadata.format_version);
  write_attribute(root, "dilatant_version", metadata.dilatant_version);
  write_attribute(root, "simd_arch", metadata.simd_arch);
  write_attribute(root, "threads", metadata.threads);
  write_attribute(root, "seed", metadata.seed);
  write_attribute(root, "scenario", metadata.scenario);
  write_attribute(root, "config", metadata.config);

  Handle domain = group_handle(H5Gcreate2(file, "domain", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!domain.valid()) root.fail("domain", "cannot create group");
  const Location at{domain.get(), file_name, "/domain"};
  const Domain& d = metadata.domain;
  write_attribute(at, "lo", d.lo);
  write_attribute(at, "hi", d.hi);
  write_attribute(at, "periodic", d.periodic);
  write_attribute(at, "gravity", d.gravity);
  write_attribute(at, "density", d.density);
  write_attribute(at, "mean_diameter", d.mean_diameter);
}

RunMetadata read_metadata(hid_t file, const std::string& file_name) {
  const Location root{file, file_name, "/"};
  RunMetadata m;
  m.format_version = static_cast<int>(read_int_attribute(root, "format_version"));
  if (m.format_version > frame_format_version) {
    root.fail("", "format_version " + std::to_string(m.format_version) + " is newer than this reader (" +
                      std::to_string(frame_format_version) + ")");
  }
  m.dilatant_version = read_string_attribute(root, "dilatant_version");
  m.simd_arch = read_string_attribute(root, "simd_arch");
  m.threads = static_cast<int>(read_int_attribute(root, "threads"));
  m.seed = read_int_attribute(root, "seed");
  m.scenario = read_string_attribute(root, "scenario");
  m.config = read_string_attribute(root, "config");

  if (!has_link(file, "domain")) root.fail("domain", "group is missing");
  Handle domain = group_handle(H5Gopen2(file, "domain", H5P_DEFAULT));
  const Location at{domain.get(), file_name, "/domain"};
  m.domain.lo = read_double3_attribute(at, "lo");
  m.domain.hi = read_double3_attribute(at, "hi");
  m.domain.periodic = read_int3_attribute(at, "periodic");
  m.domain.gravity = read_double3_attribute(at, "gravity");
  m.domain.density = read_double_attribute(at, "density");
  m.domain.mean_diameter = read_double_attribute(at, "mean_diameter");
  return m;
}

}  // namespace dilatant::io::detail
