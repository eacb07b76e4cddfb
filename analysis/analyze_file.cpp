#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/cg_frame.hpp"
#include "dilatant/analysis/coarse_grainer.hpp"
#include "dilatant/analysis/frame_source.hpp"
#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/probe_layout.hpp"
#include "dilatant/analysis/profile.hpp"
#include "dilatant/analysis/profile_accumulator.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/run_metadata.hpp"

namespace dilatant::analysis {

namespace {

ProbeLayout make_layout(const FrameSource& reader, const std::vector<std::int64_t>& steps, double cutoff,
                        const AnalysisConfig& config) {
  const PeriodicBox box = PeriodicBox::from_domain(reader.metadata().domain);
  if (config.layout == LayoutKind::hopper) return hopper_layout(box, config.hopper);
  FreeExtent walls;
  if (!config.layered.z_min || !config.layered.z_max) {
    // Walls from the free particles: a cheap pre-pass reading positions only.
    io::FrameParts positions_only;
    positions_only.velocity = positions_only.angular_velocity = false;
    positions_only.contacts = positions_only.wall_contacts = false;
    for (std::int64_t step : steps) walls.include(reader.read(step, positions_only));
  }
  const auto [z_min, z_max] = layered_z_range(walls, cutoff, config.layered);
  return layered_layout(box, z_min, z_max, config.layered);
}

// A frame file, or a LIGGGHTS/LAMMPS particle dump with the contact dump given for it:
// the k-th text input takes the k-th of --contacts.
std::unique_ptr<FrameSource> open_input(const std::string& path, const AnalysisConfig& config) {
  if (is_hdf5_file(path)) return open_frame_file(path);
  std::size_t k = 0;
  for (const std::string& input : config.inputs) {
    if (input == path) break;
    if (!is_hdf5_file(input)) ++k;
  }
  DumpInput dump;
  if (k < config.contact_dumps.size()) dump.contacts = config.contact_dumps[k];
  dump.contact_keywords = config.contact_keywords;
  dump.wall_types = config.wall_types;
  return open_liggghts_dumps(path, dump);
}

}  // namespace

Profile analyze_file(const std::string& path, const std::string& label, const AnalysisConfig& config) {
  const std::unique_ptr<FrameSource> source = open_input(path, config);
  const FrameSource& reader = *source;
  const io::RunMetadata& meta = reader.metadata();
  const double cutoff = config.cutoff.value_or(config.cutoff_diameters * meta.domain.mean_diameter);
  if (!(cutoff > 0.0)) throw std::invalid_argument(path + ": no mean_diameter in /domain; give --cutoff");
  if (!(meta.domain.density > 0.0)) throw std::invalid_argument(path + ": /domain density must be positive");

  const auto [first, last] = config.window.resolve(reader.steps().size());
  const std::vector<std::int64_t> steps(reader.steps().begin() + static_cast<long>(first),
                                        reader.steps().begin() + static_cast<long>(last));
  if (steps.empty()) throw std::invalid_argument(path + ": the window holds no frames");
  const ProbeLayout layout = make_layout(reader, steps, cutoff, config);

  io::FrameParts parts;
  parts.angular_velocity = false;
  ProfileAccumulator accumulator(layout, meta.domain.density);
  for (std::int64_t step : steps) {
    const CgFrame frame = make_cg_frame(reader.read(step, parts), meta.domain);
    const CoarseGrainer grainer(frame, cutoff, config.contact_weight);
    accumulator.add_frame(grainer.at(layout.points));
  }
  Profile profile = accumulator.finish();
  profile.series = label;
  profile.source = path;
  profile.scenario = meta.scenario;
  profile.cutoff = cutoff;
  profile.first_step = steps.front();
  profile.last_step = steps.back();
  return profile;
}

}  // namespace dilatant::analysis
