#include "dilatant/io/frame_reader.hpp"

#include <algorithm>
#include <hdf5.h>
#include <map>
#include <utility>

#include "dilatant/io/io_error.hpp"
#include "frame_index.hpp"
#include "hdf5_access.hpp"
#include "hdf5_handle.hpp"
#include "metadata_io.hpp"

namespace dilatant::io {

using namespace detail;

struct FrameReader::Impl {
  std::string path;
  Handle file;
  RunMetadata metadata;
  std::vector<std::int64_t> steps;
  std::map<std::int64_t, std::string> group_of_step;
};

FrameReader::FrameReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  silence_hdf5_error_stack();
  impl_->path = path;
  if (H5Fis_hdf5(path.c_str()) <= 0) throw IoError(path + ": not an HDF5 file or cannot be opened");
  Handle fapl = plist_handle(H5Pcreate(H5P_FILE_ACCESS));
  // No lock: lets the analysis read the completed frames of a run that is still writing.
  H5Pset_file_locking(fapl.get(), false, true);
  impl_->file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()));
  if (!impl_->file.valid()) throw IoError(path + ": cannot open HDF5 file (truncated or corrupt?)");
  impl_->metadata = read_metadata(impl_->file.get(), path);
  const FrameIndex index = index_frames(impl_->file.get(), path);
  for (const FrameEntry& entry : index.complete) {
    if (!impl_->group_of_step.emplace(entry.step, entry.name).second) {
      throw IoError(path + ": two frame groups carry step " + std::to_string(entry.step));
    }
    impl_->steps.push_back(entry.step);
  }
}

FrameReader::~FrameReader() = default;

const RunMetadata& FrameReader::metadata() const { return impl_->metadata; }
const std::vector<std::int64_t>& FrameReader::steps() const { return impl_->steps; }
const std::string& FrameReader::path() const { return impl_->path; }

Frame FrameReader::read(std::int64_t step, const FrameParts& parts) const {
  const auto found = impl_->group_of_step.find(step);
  if (found == impl_->group_of_step.end()) {
    throw IoError(impl_->path + ": no complete frame with step " + std::to_string(step));
  }
  const std::string group_path = std::string("/") + frames_group_name + "/" + found->second;
  Handle group = group_handle(H5Gopen2(impl_->file.get(), group_path.c_str(), H5P_DEFAULT));
  const Location at{group.get(), impl_->path, group_path};
  if (!group.valid()) at.fail("", "cannot open frame group");

  Frame f;
  f.step = read_int_attribute(at, "step");
  f.time = read_double_attribute(at, "time");
  f.id = read_rows<std::int64_t>(at, "id", -1);
  const auto n = static_cast<long long>(f.id.size());
  f.position = read_rows<Vec3>(at, "position", n);
  f.radius = read_rows<double>(at, "radius", n);
  f.mass = read_rows<double>(at, "mass", n);
  f.group = read_rows<std::uint8_t>(at, "group", n);
  if (parts.velocity) f.velocity = read_rows<Vec3>(at, "velocity", n);
  if (parts.angular_velocity) f.angular_velocity = read_rows<Vec3>(at, "angular_velocity", n);
  if (parts.contacts) {
    f.contact_ids = read_rows<IdPair>(at, "contact_ids", -1);
    const auto m = static_cast<long long>(f.contact_ids.size());
    f.contact_force = read_rows<Vec3>(at, "contact_force", m);
    f.contact_branch = read_rows<Vec3>(at, "contact_branch", m);
  }
  if (parts.wall_contacts) {
    f.wall_contact_id = read_rows<std::int64_t>(at, "wall_contact_id", -1);
    const auto k = static_cast<long long>(f.wall_contact_id.size());
    f.wall_contact_wall = read_rows<std::int32_t>(at, "wall_contact_wall", k);
    f.wall_contact_force = read_rows<Vec3>(at, "wall_contact_force", k);
    f.wall_contact_point = read_rows<Vec3>(at, "wall_contact_point", k);
  }
  return f;
}

}  // namespace dilatant::io
