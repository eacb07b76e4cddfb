// profiles.h5: one group per series under /profiles, one 1-D dataset per column (and
// its _se), with units attributes; layout and source as group attributes.
#include <Eigen/Core>
#include <cstdint>
#include <cstdio>
#include <hdf5.h>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/profile.hpp"

namespace dilatant::analysis {

namespace {

void set_string_attribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  H5Awrite(attribute, type, &text);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
}

void set_double_attribute(hid_t object, const char* name, double value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(object, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attribute);
  H5Sclose(space);
}

// Steps and counts are integers in the file too (h5py gives int64, not float).
void set_int64_attribute(hid_t object, const char* name, std::int64_t value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(object, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_INT64, &value);
  H5Aclose(attribute);
  H5Sclose(space);
}

template <class T>
void write_column(hid_t group, const std::string& name, const std::vector<T>& values, hid_t file_type,
                  hid_t memory_type, const char* units, const std::string& file) {
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t dataset = H5Dcreate2(group, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (dataset < 0 || (n > 0 && H5Dwrite(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)) {
    H5Sclose(space);
    throw std::runtime_error(file + ": cannot write dataset " + name);
  }
  set_string_attribute(dataset, "units", units);
  H5Dclose(dataset);
  H5Sclose(space);
}

}  // namespace

void write_profiles_h5(const AnalysisResult& result, const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error(path + ": cannot create");
  const hid_t profiles = H5Gcreate2(file, "profiles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const auto& columns = profile_columns();
  for (std::size_t s = 0; s < result.profiles.size(); ++s) {
    const Profile& p = result.profiles[s];
    char name[32];
    std::snprintf(name, sizeof(name), "%03zu", s);  // labels may hold any character
    const hid_t group = H5Gcreate2(profiles, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    set_string_attribute(group, "series", p.series);
    set_string_attribute(group, "source", p.source);
    set_string_attribute(group, "scenario", p.scenario);
    set_string_attribute(group, "layout", p.layout);
    set_double_attribute(group, "cutoff", p.cutoff);
    set_int64_attribute(group, "frames", static_cast<std::int64_t>(p.frames));
    set_int64_attribute(group, "first_step", p.first_step);
    set_int64_attribute(group, "last_step", p.last_step);
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      std::vector<double> coordinate;
      for (const Eigen::Vector3d& c : p.coordinate) coordinate.push_back(c[a]);
      write_column(group, axes[a], coordinate, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, "m", path);
    }
    for (std::size_t c = 0; c < columns.size(); ++c) {
      write_column(group, columns[c].name, p.mean[c], H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, columns[c].units, path);
      write_column(group, std::string(columns[c].name) + "_se", p.standard_error[c], H5T_IEEE_F64LE,
                   H5T_NATIVE_DOUBLE, columns[c].units, path);
    }
    write_column(group, "below_mu_s", p.below_mu_s, H5T_STD_I32LE, H5T_NATIVE_INT, "1", path);
    H5Gclose(group);
  }
  H5Gclose(profiles);
  H5Fclose(file);
}

}  // namespace dilatant::analysis
