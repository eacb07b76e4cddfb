#include "dilatant/io/frame_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "dilatant/io/io_error.hpp"
#include "frame_index.hpp"
#include "frame_rebuild.hpp"
#include "hdf5_access.hpp"
#include "hdf5_handle.hpp"
#include "metadata_io.hpp"
#include "space_reservation.hpp"
#include "viewer_datasets.hpp"
#include "write_failure.hpp"
#include "xdmf_sidecar.hpp"

namespace dilatant::io {

using namespace detail;

std::string xdmf_path_for(const std::string& h5_path) {
  const std::size_t slash = h5_path.find_last_of('/');
  const std::size_t dot = h5_path.find_last_of('.');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_extension ? h5_path.substr(0, dot) : h5_path) + ".xmf";
}

namespace {

bool file_exists(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0;
}

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Crash safety: changed metadata stays in memory until the flush after each frame
// (cache evictions off), and freed file space is never reused, so the bytes the last
// flushed state refers to are not touched while the next frame is written.
Handle crash_safe_access_plist() {
  Handle fapl = plist_handle(H5Pcreate(H5P_FILE_ACCESS));
  H5AC_cache_config_t cache{};
  cache.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  H5Pget_mdc_config(fapl.get(), &cache);
  cache.evictions_enabled = false;
  cache.incr_mode = H5C_incr__off;
  cache.flash_incr_mode = H5C_flash_incr__off;
  cache.decr_mode = H5C_decr__off;
  H5Pset_mdc_config(fapl.get(), &cache);
  return fapl;
}

constexpr unsigned frames_per_index_node = 1024;

Handle no_space_reuse_create_plist() {
  Handle fcpl = plist_handle(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_file_space_strategy(fcpl.get(), H5F_FSPACE_STRATEGY_NONE, false, 1);
  // Room in one symbol-table node for the names of 1024 frames (lk = 512), so that a
  // frame's link is one in-place rewrite of that node, not a node split
  // (frame_index_layout below).
  H5Pset_sym_k(fcpl.get(), 16, frames_per_index_node / 2);
  return fcpl;
}

// The /frames group: a symbol table whose name heap holds 4096 frames' names from the
// start. A failed flush that had grown the heap (moved to a new block, the header
// rewritten in place) or split an index node left the index unreadable, and with it
// every frame (issue 15, found by failing each write of a run in turn,
// tests/scenarios/write_failure_test.cpp). Sized so, a frame adds one name to the heap
// and one entry to the node, each rewritten in place by a single write.
Handle frame_index_layout() {
  Handle gcpl = plist_handle(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_local_heap_size_hint(gcpl.get(), 4096 * 16);  // 16 bytes per name ("0000000400" and its NUL, aligned)
  return gcpl;
}

// A frame's group keeps its links in its own object header (the compact storage of
// HDF5 1.8 groups, chosen by tracking the creation order), not in a symbol-table node
// of the /frames group's size.
Handle frame_group_layout() {
  Handle gcpl = plist_handle(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED);
  return gcpl;
}

void check_length(const std::string& file, std::int64_t step, const char* name, std::size_t actual,
                  std::size_t expected) {
  if (actual != expected) {
    throw IoError(file + ": frame at step " + std::to_string(step) + ": " + name + " has " +
                  std::to_string(actual) + " entries, expected " + std::to_string(expected));
  }
}

void check_frame(const std::string& file, const Frame& f) {
  const std::size_t n = f.id.size();
  check_length(file, f.step, "position", f.position.size(), n);
  check_length(file, f.step, "velocity", f.velocity.size(), n);
  check_length(file, f.step, "angular_velocity", f.angular_velocity.size(), n);
  check_length(file, f.step, "radius", f.radius.size(), n);
  check_length(file, f.step, "mass", f.mass.size(), n);
  check_length(file, f.step, "group", f.group.size(), n);
  const std::size_t m = f.contact_ids.size();
  check_length(file, f.step, "contact_force", f.contact_force.size(), m);
  check_length(file, f.step, "contact_branch", f.contact_branch.size(), m);
  const std::size_t k = f.wall_contact_id.size();
  check_length(file, f.step, "wall_contact_wall", f.wall_contact_wall.size(), k);
  check_length(file, f.step, "wall_contact_force", f.wall_contact_force.size(), k);
  check_length(file, f.step, "wall_contact_point", f.wall_contact_point.size(), k);
}

template <class T> std::uint64_t bytes_of(const std::vector<T>& v) { return v.size() * sizeof(T); }

// An upper bound on what writing the frame adds to the file: its arrays uncompressed
// (deflate grows incompressible chunks by under 0.1 %), an object header, attribute
// and chunk index per dataset (about 4 KB each; 16 KB allowed), and the frame's group
// with the growth of the /frames index (64 KB). Freed space is never reused, so
// this is new space at the end of the file.
std::uint64_t frame_bound(const Frame& f) {
  const std::uint64_t raw = bytes_of(f.id) + bytes_of(f.position) + bytes_of(f.velocity) +
                            bytes_of(f.angular_velocity) + bytes_of(f.radius) + bytes_of(f.mass) +
                            bytes_of(f.group) + bytes_of(f.contact_ids) + bytes_of(f.contact_force) +
                            bytes_of(f.contact_branch) + bytes_of(f.wall_contact_id) +
                            bytes_of(f.wall_contact_wall) + bytes_of(f.wall_contact_force) +
                            bytes_of(f.wall_contact_point);
  return raw + raw / 64 + 14 * 16384 + 65536;
}

// What the file's metadata alone can add at a flush (creation, dropped frames).
constexpr std::uint64_t metadata_bound = 256 * 1024;

}  // namespace

struct FrameWriter::Impl {
  std::string path;
  WriterOptions options;
  Handle file;
  Handle frames;
  std::vector<XdmfFrame> written;
  std::uint64_t largest_growth = 0;  // the most one frame has added, a check on frame_bound
  bool failed = false;  // a write failed after its space was claimed: detached (write_failure.hpp)
};

namespace {

// HDF5's exit handler closes every file still open. A file whose flush failed cannot
// be closed (HDF5 1.10 crashes in H5F__close_cb, at exit or in H5Fclose), so a failed
// writer leaves its file open and the handler must not run: asked before the library
// starts (a static initialiser of the writer's program). Every writer and reader
// closes its files itself, so nothing else is left for the handler.
[[maybe_unused]] const bool hdf5_exit_handler_off = H5dont_atexit() >= 0;

// Made once the file is open, removed when it closes cleanly (frame_rebuild.hpp).
void make_open_marker(const std::string& path) {
  std::ofstream marker(open_marker_path(path), std::ios::trunc);
  marker << "frames being written; removed when the writer closes the file cleanly\n";
}

}  // namespace

FrameWriter::FrameWriter(const std::string& path, const RunMetadata& metadata, WriterOptions options)
    : impl_(std::make_unique<Impl>()) {
  silence_hdf5_error_stack();
  impl_->path = path;
  impl_->options = options;
  Handle fapl = crash_safe_access_plist();

  if (options.mode == OpenMode::append && file_exists(path) && file_exists(open_marker_path(path)))
    rebuild_frame_file(path, options.keep_frames_up_to, options);  // its last writer did not close it
  if (options.mode == OpenMode::append && file_exists(path)) {
    impl_->file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()));
    if (!impl_->file.valid()) throw IoError(path + ": cannot open for appending (not an HDF5 file?)");
    read_metadata(impl_->file.get(), path);  // validates the file is ours
    const FrameIndex index = index_frames(impl_->file.get(), path);
    impl_->frames = group_handle(H5Gopen2(impl_->file.get(), frames_group_name, H5P_DEFAULT));
    for (const std::string& name : index.incomplete) H5Ldelete(impl_->frames.get(), name.c_str(), H5P_DEFAULT);
    for (const FrameEntry& entry : index.complete) {
      if (options.keep_frames_up_to >= 0 && entry.step > options.keep_frames_up_to) {
        H5Ldelete(impl_->frames.get(), entry.name.c_str(), H5P_DEFAULT);
        continue;
      }
      Handle group = group_handle(H5Gopen2(impl_->frames.get(), entry.name.c_str(), H5P_DEFAULT));
      const Location at{group.get(), path, "/frames/" + entry.name};
      // Rows of id and contact_ids; frames written without the viewer datasets (older
      // files, or write_xdmf off) keep the plain point cloud in the sidecar.
      auto rows_of = [&](const char* name) {
        Handle data = dataset_handle(H5Dopen2(group.get(), name, H5P_DEFAULT));
        Handle space = dataspace_handle(H5Dget_space(data.get()));
        hsize_t dims[2] = {0, 0};
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        return static_cast<std::size_t>(dims[0]);
      };
      const bool viewer = H5Lexists(group.get(), "point_rows", H5P_DEFAULT) > 0 &&
                          H5Lexists(group.get(), "contact_rows", H5P_DEFAULT) > 0 &&
                          H5Lexists(group.get(), "contact_normal_force", H5P_DEFAULT) > 0;
      impl_->written.push_back(
          {entry.step, read_double_attribute(at, "time"), rows_of("id"), rows_of("contact_ids"), viewer});
    }
    reserve_space(impl_->file.get(), path, metadata_bound, "the frame index after dropping frames");
    if (H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL) < 0) throw IoError(path + ": cannot flush");
    release_unused_space(impl_->file.get());
    make_open_marker(path);
    if (options.write_xdmf) write_xdmf_sidecar(xdmf_path(), base_name(path), impl_->written);
    return;
  }
  if (options.mode == OpenMode::create_new && file_exists(path)) {
    throw IoError(path + ": file exists; refusing to overwrite it (choose another path or allow overwriting)");
  }
  Handle fcpl = no_space_reuse_create_plist();
  impl_->file = file_handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()));
  if (!impl_->file.valid()) throw IoError(path + ": cannot create file");
  write_metadata(impl_->file.get(), path, metadata);
  impl_->frames = group_handle(
      H5Gcreate2(impl_->file.get(), frames_group_name, H5P_DEFAULT, frame_index_layout().get(), H5P_DEFAULT));
  if (!impl_->frames.valid()) throw IoError(path + ": /frames: cannot create group");
  reserve_space(impl_->file.get(), path, metadata_bound, "the file's metadata");
  if (H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL) < 0) throw IoError(path + ": cannot flush");
  release_unused_space(impl_->file.get());
  make_open_marker(path);
  if (options.write_xdmf) write_xdmf_sidecar(xdmf_path(), base_name(path), impl_->written);
}

FrameWriter::~FrameWriter() {
  if (!impl_ || !impl_->file.valid()) return;
  if (impl_->failed) {
    // Closing a file whose flush failed crashes HDF5 1.10: it stays open (see
    // hdf5_exit_handler_off above), detached from the disk; the marker stays.
    impl_->frames.release();
    impl_->file.release();
    return;
  }
  impl_->frames.reset();
  if (H5Fclose(impl_->file.release()) >= 0) std::remove(open_marker_path(impl_->path).c_str());
}

void FrameWriter::append(const Frame& f) {
  const std::string& path = impl_->path;
  check_frame(path, f);
  if (f.step < 0) throw IoError(path + ": negative step " + std::to_string(f.step));
  if (!impl_->written.empty() && f.step <= impl_->written.back().step) {
    throw IoError(path + ": step " + std::to_string(f.step) + " does not follow the last stored step " +
                  std::to_string(impl_->written.back().step));
  }
  // Claimed before HDF5 writes anything of the frame (space_reservation.hpp); twice the
  // most a frame has taken so far, should the bound ever fall short.
  const std::uint64_t need = std::max(frame_bound(f), 2 * impl_->largest_growth);
  haddr_t before = 0;
  H5Fget_eoa(impl_->file.get(), &before);
  reserve_space(impl_->file.get(), path, need, "the frame at step " + std::to_string(f.step));
  try {
    write_frame_group(f);
  } catch (const IoError& e) {
    // Past the reservation: HDF5 may have written part of the frame. Nothing more may
    // reach the file (write_failure.hpp); a resume rebuilds it (frame_rebuild.hpp).
    impl_->failed = true;
    detach_from_disk(impl_->file.get());
    throw IoError(std::string(e.what()) + "; the frames stored before it stay readable (--resume continues from the "
                                          "last checkpoint)");
  }
  check_still_at_path(impl_->file.get(), path);
  haddr_t after = 0;
  H5Fget_eoa(impl_->file.get(), &after);
  impl_->largest_growth = std::max<std::uint64_t>(impl_->largest_growth, after - before);
  release_unused_space(impl_->file.get());

  impl_->written.push_back({f.step, f.time, f.id.size(), f.contact_ids.size(), impl_->options.write_xdmf});
  if (impl_->options.write_xdmf) write_xdmf_sidecar(xdmf_path(), base_name(path), impl_->written);
}

void FrameWriter::write_frame_group(const Frame& f) {
  const std::string& path = impl_->path;
  const std::string name = frame_group_name(f.step);
  Handle group = group_handle(
      H5Gcreate2(impl_->frames.get(), name.c_str(), H5P_DEFAULT, frame_group_layout().get(), H5P_DEFAULT));
  const Location at{group.get(), path, std::string("/") + frames_group_name + "/" + name};
  if (!group.valid()) at.fail("", "cannot create frame group");
  const DatasetLayout layout{impl_->options.deflate_level};

  write_attribute(at, "step", f.step);
  write_rows(at, "id", f.id, "1", layout);
  write_rows(at, "position", f.position, "m", layout);
  write_rows(at, "velocity", f.velocity, "m/s", layout);
  write_rows(at, "angular_velocity", f.angular_velocity, "rad/s", layout);
  write_rows(at, "radius", f.radius, "m", layout);
  write_rows(at, "mass", f.mass, "kg", layout);
  write_rows(at, "group", f.group, "1", layout);
  write_rows(at, "contact_ids", f.contact_ids, "1", layout);
  write_rows(at, "contact_force", f.contact_force, "N", layout);
  write_rows(at, "contact_branch", f.contact_branch, "m", layout);
  write_rows(at, "wall_contact_id", f.wall_contact_id, "1", layout);
  write_rows(at, "wall_contact_wall", f.wall_contact_wall, "1", layout);
  write_rows(at, "wall_contact_force", f.wall_contact_force, "N", layout);
  write_rows(at, "wall_contact_point", f.wall_contact_point, "m", layout);
  if (impl_->options.write_xdmf) {
    const ViewerDatasets viewer = viewer_datasets(f, path);
    write_rows(at, "point_rows", viewer.point_rows, "1", layout);
    write_rows(at, "contact_rows", viewer.contact_rows, "1", layout);
    write_rows(at, "contact_normal_force", viewer.contact_normal_force, "N", layout);
  }
  write_attribute(at, "time", f.time);  // last: marks the frame complete
  group.reset();
  if (H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL) < 0) {
    const int error = errno;  // the driver's failed write's
    throw IoError(path + ": cannot write the frame at step " + std::to_string(f.step) + " (" + std::strerror(error) + ")");
  }
}

std::size_t FrameWriter::frame_count() const { return impl_->written.size(); }
const std::string& FrameWriter::path() const { return impl_->path; }
std::string FrameWriter::xdmf_path() const { return xdmf_path_for(impl_->path); }

}  // namespace dilatant::io
