#pragma once
// XDMF 3 description of the frames so ParaView opens them as a point-cloud time series.
#include <cstdint>
#include <string>
#include <vector>

namespace dilatant::io::detail {

struct XdmfFrame {
  std::int64_t step;
  double time;
  std::size_t particles;
};

// Writes atomically (temporary file + rename) so a viewer never sees half a file.
// h5_name is the frame file's name relative to the sidecar's directory.
void write_xdmf_sidecar(const std::string& xdmf_path, const std::string& h5_name,
                        const std::vector<XdmfFrame>& frames);

}  // namespace dilatant::io::detail
