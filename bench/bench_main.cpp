// dilatant_bench: the Google Benchmark suite of issue 2.
//   BM_PairKernel/<law>/<scalar|simd>/threads:T  the contact kernel alone on the 7400 bed's pair list
//   BM_NeighborBuild/7400/threads:T               cell binning + Verlet list build
//   BM_FullStep/<N>/threads:T                     whole steps of the sheared bed (N = 7400, 44400, 51800, 1065600)
//   BM_Scenario/<workload>/threads:T              whole steps of a real workload in steady state (workloads.hpp):
//                                                 shear_cell, shear_cell_gravity, chute, hopper (53,125), box_planar
// Set-up (settling, tiling, the first force evaluation) is outside the timed loop;
// every benchmark uses wall-clock time, since the work runs on TBB worker threads.
#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "bench_support.hpp"
#include "dilatant/common/constants.hpp"
#include "dilatant/engine/aligned_vector.hpp"
#include "dilatant/engine/cell_grid.hpp"
#include "dilatant/engine/contact_model.hpp"
#include "dilatant/engine/domain.hpp"
#include "dilatant/engine/force_settings.hpp"
#include "dilatant/engine/force_task_plan.hpp"
#include "dilatant/engine/neighbor_list.hpp"
#include "dilatant/engine/pair_contacts.hpp"
#include "dilatant/engine/particle_rows.hpp"
#include "dilatant/engine/particle_store.hpp"
#include "dilatant/engine/scheduler.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/kernels/contact_settings.hpp"
#include "dilatant/kernels/hertz.hpp"
#include "dilatant/kernels/hooke.hpp"
#include "dilatant/kernels/pair_kernel.hpp"
#include "dilatant/kernels/simd.hpp"
#include "dilatant/scenarios/sheared_bed.hpp"
#include "dilatant/version.hpp"
#include "workloads.hpp"

namespace {

using namespace dilatant;
using benchmark::Counter;

const ShearedBed& bed_7400() {
  static const ShearedBed bed = bench::load_or_build_bed();
  return bed;
}

// A set-up simulation of the 7400 bed (particles sorted by cell, list built, first
// forces done), and the heap bytes per particle it holds.
std::unique_ptr<Simulation> set_up_7400(int threads, ContactModel model, double& bytes_per_particle) {
  const std::size_t heap0 = bench::heap_bytes_in_use();
  auto sim = bench::make_simulation(bed_7400(), bench::bench_settings(threads, model));
  sim->setup();
  bytes_per_particle = (static_cast<double>(bench::heap_bytes_in_use()) - static_cast<double>(heap0)) /
                       static_cast<double>(sim->particles().size());
  return sim;
}

// ---- contact kernel ----------------------------------------------------------

// One force pass over the pair list as the step makes it: PairContacts::compute, which
// runs find_touching and touching_pair_forces per fixed force task on the Scheduler.
// Positions stay put; tangential histories are advanced (update_history = true).
template <class Law, bool UseSimd>
void BM_PairKernel(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const ContactModel model = std::is_same_v<Law, Hertz> ? ContactModel::hertz : ContactModel::hooke;
  double bytes = 0;
  const auto sim = set_up_7400(1, model, bytes);
  ParticleStore p = sim->particles();      // our own copies: the pass writes forces and histories
  PairContacts pc = sim->pair_contacts();
  const NeighborList& nl = sim->neighbors();
  const SimulationSettings& ss = sim->settings();
  ForceSettings fs;
  fs.model = model;
  fs.contact = ss.contact;
  fs.use_simd = UseSimd;
  fs.timestep = ss.timestep;
  const MinimumImage box = sim->domain().minimum_image();
  Scheduler sched(threads);
  ParticleRows rows;
  rows.copy_all(p, sched);

  for (auto _ : state) {
    pc.compute(nl, sim->force_tasks(), p, rows, box, fs, true, true, sched);
    benchmark::ClobberMemory();
  }
  const double n = static_cast<double>(p.size()), it = static_cast<double>(state.iterations());
  const double pairs = static_cast<double>(nl.pair_count());
  state.counters["pairs_per_second"] = Counter(it * pairs, Counter::kIsRate);
  state.counters["particle_steps_per_second"] = Counter(it * n, Counter::kIsRate);
  state.counters["pairs_per_particle"] = pairs / n;
  state.counters["contacts_per_particle"] = bench::contacts_per_particle(*sim);
  state.counters["bytes_per_particle"] = bytes;
  state.SetLabel(std::string(UseSimd ? "simd " : "scalar ") + simd::arch_name());
}

// ---- neighbour build ---------------------------------------------------------

void BM_NeighborBuild(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  double bytes = 0;
  const auto sim = set_up_7400(1, ContactModel::hooke, bytes);
  const ParticleStore& p = sim->particles();
  double rmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  const double cell = 2 * rmax + sim->settings().skin;  // as Simulation::rebuild bins
  Scheduler sched(threads);
  CellGrid grid;
  NeighborList nl;
  ForceTaskPlan plan;
  for (auto _ : state) {  // as Simulation::rebuild builds them
    grid.bin(p, sim->domain(), cell);
    nl.build(p, sim->domain(), grid, sim->settings().skin, sched);
    plan.build(nl, sched);
    benchmark::ClobberMemory();
  }
  const double n = static_cast<double>(p.size()), it = static_cast<double>(state.iterations());
  state.counters["particles_per_second"] = Counter(it * n, Counter::kIsRate);
  state.counters["pairs_per_particle"] = static_cast<double>(nl.pair_count()) / n;
  state.counters["contacts_per_particle"] = bench::contacts_per_particle(*sim);
  state.counters["bytes_per_particle"] = bytes;
}

// ---- full step ---------------------------------------------------------------

struct FullStepCase {
  const char* name;
  int tiles_x, tiles_y;
  int steps_per_iteration;
  int iterations;
};

void BM_FullStep(benchmark::State& state, FullStepCase c) {
  const int threads = static_cast<int>(state.range(0));
  const ShearedBed& base = bed_7400();  // read before the heap baseline: it is not the Simulation's
  const std::size_t heap0 = bench::heap_bytes_in_use();
  std::unique_ptr<Simulation> sim;
  {
    const ShearedBed bed = c.tiles_x * c.tiles_y == 1 ? base : tile_bed(base, c.tiles_x, c.tiles_y);
    sim = bench::make_simulation(bed, bench::bench_settings(threads, ContactModel::hooke));
  }
  // No warm-up steps: the timed steps are steps 1, 2, ... from the bed's state, as in
  // a LIGGGHTS run of the same data file (its loop time also excludes the set-up).
  sim->setup();
  const std::size_t builds0 = sim->neighbors().builds();
  for (auto _ : state) sim->run(c.steps_per_iteration);
  const double n = static_cast<double>(sim->particles().size());
  const double steps = static_cast<double>(state.iterations()) * c.steps_per_iteration;
  state.counters["particle_steps_per_second"] = Counter(steps * n, Counter::kIsRate);
  state.counters["steps_per_second"] = Counter(steps, Counter::kIsRate);
  state.counters["particles"] = n;
  state.counters["contacts_per_particle"] = bench::contacts_per_particle(*sim);
  state.counters["bytes_per_particle"] = (static_cast<double>(bench::heap_bytes_in_use()) - static_cast<double>(heap0)) / n;
  state.counters["rebuilds_per_1000_steps"] = 1000.0 * static_cast<double>(sim->neighbors().builds() - builds0) / steps;
  state.SetLabel(std::string("simd ") + simd::arch_name());
}

// ---- real workloads ------------------------------------------------------------

// One workload's cached steady state (prepared on first use: see bench/README.md).
bench::Workload& workload(const std::string& name) {
  static std::map<std::string, bench::Workload> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) {
    const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    it = loaded.emplace(name, bench::load_or_prepare(name, threads)).first;
  }
  return it->second;
}

// Steps of the workload from its cached state, as the scenario executables take them
// (the shear cells' per-step top-wall control included); set-up outside the timing.
void BM_Scenario(benchmark::State& state, std::string name) {
  const int threads = static_cast<int>(state.range(0));
  bench::Workload* w = nullptr;
  try {
    w = &workload(name);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    for (auto _ : state) {
    }
    return;
  }
  const std::size_t heap0 = bench::heap_bytes_in_use();
  auto sim = bench::make_workload_simulation(*w, threads);
  const std::size_t builds0 = sim->neighbors().builds();
  for (auto _ : state) bench::advance(*w, *sim, w->steps_per_iteration);
  const double n = static_cast<double>(sim->particles().size());
  const double steps = static_cast<double>(state.iterations()) * w->steps_per_iteration;
  state.counters["particle_steps_per_second"] = Counter(steps * n, Counter::kIsRate);
  state.counters["steps_per_second"] = Counter(steps, Counter::kIsRate);
  state.counters["particles"] = n;
  state.counters["pairs_per_particle"] = static_cast<double>(sim->neighbors().pair_count()) / n;  // list slots
  state.counters["contacts_per_particle"] = bench::contacts_per_particle(*sim);
  state.counters["wall_contacts_per_particle"] = static_cast<double>(sim->wall_contact_records().size()) / n;
  state.counters["bytes_per_particle"] =
      (static_cast<double>(bench::heap_bytes_in_use()) - static_cast<double>(heap0)) / n;
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * static_cast<double>(sim->neighbors().builds() - builds0) / steps;
  state.SetLabel(std::string("simd ") + simd::arch_name() + ", " + w->origin + " state");
}

void register_all() {
  auto threads = [](benchmark::internal::Benchmark* b) {
    b->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
  };
  threads(benchmark::RegisterBenchmark("BM_PairKernel/hooke/scalar", BM_PairKernel<Hooke, false>));
  threads(benchmark::RegisterBenchmark("BM_PairKernel/hooke/simd", BM_PairKernel<Hooke, true>));
  threads(benchmark::RegisterBenchmark("BM_PairKernel/hertz/scalar", BM_PairKernel<Hertz, false>));
  threads(benchmark::RegisterBenchmark("BM_PairKernel/hertz/simd", BM_PairKernel<Hertz, true>));
  threads(benchmark::RegisterBenchmark("BM_NeighborBuild/7400", BM_NeighborBuild));
  // Fixed step counts, so every run (and repetition) times the same steps from the same state:
  //   7400 (the study's bed): 10 x 200 = 2000 steps, as compare_liggghts.sh runs LIGGGHTS;
  //   44400 = 2 x 3 tiles (~50k): 10 x 50 = 500 steps;
  //   51800 = 7 x 1 tiles, the wall-free bed nearest the hopper's 53,125: 10 x 50 = 500 steps;
  //   1065600 = 12 x 12 tiles (~1M): 5 x 20 = 100 steps (about 20 s per thread count, plus set-up).
  const FullStepCase cases[] = {
      {"7400", 1, 1, 200, 10}, {"44400", 2, 3, 50, 10}, {"51800", 7, 1, 50, 10}, {"1065600", 12, 12, 20, 5}};
  for (const FullStepCase& c : cases) {
    auto* b = benchmark::RegisterBenchmark((std::string("BM_FullStep/") + c.name).c_str(), BM_FullStep, c);
    threads(b);
    b->Iterations(c.iterations);
  }
  // The workloads time fixed chunks from their cached state too (7400 particles: 10 x 200
  // steps; the hopper: 10 x 50), so every repetition times the same steps.
  for (const std::string& name : bench::workload_names()) {
    auto* b = benchmark::RegisterBenchmark(("BM_Scenario/" + name).c_str(), BM_Scenario, name);
    threads(b);
    b->Iterations(10);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (dilatant::print_version_if_asked(argc, argv, "dilatant_bench")) return 0;
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("simd_arch", simd::arch_name());
  benchmark::AddCustomContext("bed_cache", bench::bed_cache_path());
  benchmark::AddCustomContext("workload_cache", bench::workload_cache_dir());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
