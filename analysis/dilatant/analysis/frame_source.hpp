#pragma once
// Where the analysis reads its frames from: a dilatant frame file (frames.h5) or the
// text dumps of LIGGGHTS/LAMMPS runs (liggghts_dump_source.cpp), so that other codes'
// runs are coarse grained with the same kernel.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::analysis {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const io::RunMetadata& metadata() const = 0;
  virtual const std::vector<std::int64_t>& steps() const = 0;  // increasing
  virtual io::Frame read(std::int64_t step, const io::FrameParts& parts) const = 0;
};

// How to read a LIGGGHTS/LAMMPS run (docs/analysis.md "Runs of other codes").
struct DumpInput {
  std::string contacts;  // `dump local` of compute pair/gran/local; empty: no contacts
  // The compute's keywords (any order: LIGGGHTS writes pos vel id force force_normal
  // force_tangential torque history contactArea delta heatFlux contactPoint in this
  // order); empty: from the column count (6 id force, 9 id force contactPoint,
  // 12 pos id force, 15 pos id force contactPoint).
  std::vector<std::string> contact_keywords;
  std::vector<int> wall_types;  // atom types of wall (kinematic) particles
};

// The column layout of a compute pair/gran/local dump: where each value starts.
struct PairLocalColumns {
  std::size_t count = 0;
  long pos = -1, id = -1, force = -1, contact_point = -1;  // -1: absent
};
PairLocalColumns pair_local_columns(const std::vector<std::string>& keywords, std::size_t columns,
                                    const std::string& path);

bool is_hdf5_file(const std::string& path);

std::unique_ptr<FrameSource> open_frame_file(const std::string& path);
std::unique_ptr<FrameSource> open_liggghts_dumps(const std::string& particles, const DumpInput& input);

}  // namespace dilatant::analysis
