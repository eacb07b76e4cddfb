#pragma once
// XDMF 3 description of the frames for ParaView's Xdmf3 readers: per frame, the
// particles (one Polyvertex cell each) and the pair contacts (one line each).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dilatant::io::detail {

struct XdmfFrame {
  std::int64_t step;
  double time;
  std::size_t particles;
  std::size_t contacts = 0;
  bool viewer_datasets = false;  // the frame has point_rows, contact_rows, contact_normal_force
};

// Writes atomically (temporary file + rename) so a viewer never sees half a file.
// h5_name is the frame file's name relative to the sidecar's directory.
void write_xdmf_sidecar(const std::string& xdmf_path, const std::string& h5_name,
                        const std::vector<XdmfFrame>& frames);

}  // namespace dilatant::io::detail
