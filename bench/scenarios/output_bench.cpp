// What the scenario layer adds to the engine on the study's 7400-particle bed:
//   BM_EngineStep            the engine alone (reference)
//   BM_StepWithTopWallControl one step plus the shear cell's per-step wall control
//   BM_FrameOutput           one frame: capture, HDF5 append (compressed, flushed), XDMF
//   BM_SeriesRow             one time-series row
// BM_FrameOutput reports output_share: (one frame + the rows between two frames) over
// the engine time of the steps between two frames at the default cadence (0.1 s of
// 1 us steps, rows every 1 ms). The issue asks for output_share < 0.1.
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>

#include "bench_support.hpp"
#include "dilatant/common/constants.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_writer.hpp"
#include "dilatant/io/run_metadata.hpp"
#include "dilatant/scenarios/frame_capture.hpp"
#include "dilatant/scenarios/particle_wall_cell.hpp"
#include "dilatant/scenarios/run_parameters.hpp"
#include "dilatant/scenarios/scenario.hpp"
#include "dilatant/scenarios/sheared_bed.hpp"
#include "dilatant/version.hpp"

namespace {

using namespace dilatant;

constexpr double frame_steps = 100000;  // 0.1 s / 1 us
constexpr double rows_per_frame = 100;  // 0.1 s / 1 ms

std::unique_ptr<Simulation> bed_simulation() {
  static const ShearedBed bed = bench::load_or_build_bed();
  auto sim = bench::make_simulation(bed, bench::bench_settings(1));
  sim->run(100);
  return sim;
}

double seconds_per_step(Simulation& sim) {
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(200);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 200;
}

struct ShearCell {
  std::unique_ptr<Scenario> scenario = make_particle_wall_cell(CellKind::shear_cell);
  Config config;
  explicit ShearCell(Simulation& sim) {
    add_common_keys(config);
    scenario->add_keys(config);
    scenario->start(sim, config);
  }
};

void BM_EngineStep(benchmark::State& state) {
  auto sim = bed_simulation();
  for (auto _ : state) sim->run(1);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(sim->particles().size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_StepWithTopWallControl(benchmark::State& state) {
  auto sim = bed_simulation();
  ShearCell cell(*sim);
  for (auto _ : state) {
    sim->run(1);
    cell.scenario->after_step(*sim);
  }
}

void BM_SeriesRow(benchmark::State& state) {
  auto sim = bed_simulation();
  ShearCell cell(*sim);
  for (auto _ : state) benchmark::DoNotOptimize(cell.scenario->series_row(*sim));
}

void BM_FrameOutput(benchmark::State& state) {
  auto sim = bed_simulation();
  ShearCell cell(*sim);
  const double step = seconds_per_step(*sim);
  const auto t_row0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 20; ++k) benchmark::DoNotOptimize(cell.scenario->series_row(*sim));
  const double row = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_row0).count() / 20;

  const std::string path = (std::filesystem::temp_directory_path() /
                            ("dilatant_output_bench_" + std::to_string(::getpid()) + ".h5")).string();
  io::WriterOptions options;
  options.mode = io::OpenMode::overwrite;
  io::FrameWriter writer(path, io::RunMetadata{}, options);
  int64_t fake_step = 0;
  double frame_seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    io::Frame f = capture_frame(*sim);
    f.step = ++fake_step;  // the same state stored as successive frames
    writer.append(f);
    frame_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double per_frame = frame_seconds / static_cast<double>(state.iterations());
  state.counters["engine_s_per_step"] = step;
  state.counters["row_s"] = row;
  state.counters["output_share"] = (per_frame + rows_per_frame * row) / (frame_steps * step);
  std::filesystem::remove(path);
  std::filesystem::remove(io::xdmf_path_for(path));
}

BENCHMARK(BM_EngineStep)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_StepWithTopWallControl)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SeriesRow)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameOutput)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace

int main(int argc, char** argv) {
  if (dilatant::print_version_if_asked(argc, argv, "dilatant_scenario_bench")) return 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
