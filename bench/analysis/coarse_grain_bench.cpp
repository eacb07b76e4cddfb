// Timings the analysis must meet (issue 4): a 53,125-particle hopper frame at its 120
// probes and a 7,400-particle shear-cell frame at 480 probes well under a second on
// 2 cores, and a 200-frame analysis in under a minute. All on 2 threads.
#include <benchmark/benchmark.h>
#include <filesystem>
#include <map>
#include <string>
#include <tbb/task_arena.h>
#include <vector>

#include "dilatant/analysis/analysis_config.hpp"
#include "dilatant/analysis/cg_frame.hpp"
#include "dilatant/analysis/coarse_grainer.hpp"
#include "dilatant/analysis/periodic_box.hpp"
#include "dilatant/analysis/pipeline.hpp"
#include "dilatant/analysis/probe_layout.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_reader.hpp"
#include "dilatant/io/frame_writer.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "dilatant/version.hpp"
#include "synthetic_granular_frame.hpp"

namespace {

using namespace dilatant;

constexpr int threads = 2;

analysis::ProbeLayout layout_for(const bench::SyntheticBox& box, bool hopper) {
  const analysis::PeriodicBox pbox = analysis::PeriodicBox::from_domain(bench::synthetic_domain(box));
  if (hopper) return analysis::hopper_layout(pbox, {});
  return analysis::layered_layout(pbox, 3.2e-3, 36.8e-3, {});
}

// Coarse graining of one in-memory frame: id lookup, cell lists, fields at all probes.
void coarse_grain_frame(benchmark::State& state, const bench::SyntheticBox& box, bool hopper) {
  const io::Frame frame = bench::synthetic_frame(box, 1, 0);
  const io::Domain domain = bench::synthetic_domain(box);
  const analysis::ProbeLayout layout = layout_for(box, hopper);
  tbb::task_arena arena(threads);
  for (auto _ : state) {
    arena.execute([&] {
      const analysis::CgFrame cg = analysis::make_cg_frame(frame, domain);
      const analysis::CoarseGrainer grainer(cg, 2.4e-3);
      benchmark::DoNotOptimize(grainer.at(layout.points));
    });
  }
  state.counters["particles"] = static_cast<double>(frame.particle_count());
  state.counters["contacts"] = static_cast<double>(frame.contact_count());
  state.counters["probes"] = static_cast<double>(layout.points.size());
}

// The same plus reading the frame from a compressed file.
void read_and_coarse_grain_frame(benchmark::State& state, const bench::SyntheticBox& box, bool hopper,
                                 const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  bench::write_synthetic_run(path, box, 1);
  const io::FrameReader reader(path);
  const analysis::ProbeLayout layout = layout_for(box, hopper);
  io::FrameParts parts;
  parts.angular_velocity = false;
  tbb::task_arena arena(threads);
  for (auto _ : state) {
    arena.execute([&] {
      const analysis::CgFrame cg = analysis::make_cg_frame(reader.read(reader.steps().front(), parts), reader.metadata().domain);
      const analysis::CoarseGrainer grainer(cg, 2.4e-3);
      benchmark::DoNotOptimize(grainer.at(layout.points));
    });
  }
  std::filesystem::remove(path);
  std::filesystem::remove(io::xdmf_path_for(path));
}

void BM_HopperFrame53125At120Probes(benchmark::State& s) { coarse_grain_frame(s, bench::hopper_box(), true); }
void BM_ShearCellFrame7400At480Probes(benchmark::State& s) { coarse_grain_frame(s, bench::shear_cell_box(), false); }
void BM_HopperFrameFromFile(benchmark::State& s) {
  read_and_coarse_grain_frame(s, bench::hopper_box(), true, "dilatant_bench_hopper.h5");
}
void BM_ShearCellFrameFromFile(benchmark::State& s) {
  read_and_coarse_grain_frame(s, bench::shear_cell_box(), false, "dilatant_bench_shear.h5");
}

// analyze_file over 200 shear-cell frames: wall pre-pass, reading, CG, averaging.
void BM_ShearCellAnalysis200Frames(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "dilatant_bench_200.h5").string();
  bench::write_synthetic_run(path, bench::shear_cell_box(), 200);
  analysis::AnalysisConfig config;
  tbb::task_arena arena(threads);
  for (auto _ : state) {
    arena.execute([&] { benchmark::DoNotOptimize(analysis::analyze_file(path, "bench", config)); });
  }
  state.counters["frames"] = 200;
  std::filesystem::remove(path);
  std::filesystem::remove(io::xdmf_path_for(path));
}

BENCHMARK(BM_HopperFrame53125At120Probes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ShearCellFrame7400At480Probes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HopperFrameFromFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ShearCellFrameFromFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ShearCellAnalysis200Frames)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  if (dilatant::print_version_if_asked(argc, argv, "dilatant_analysis_bench")) return 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
