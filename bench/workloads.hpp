#pragma once
// The real workloads of issue 12 for dilatant_bench and the LIGGGHTS comparison:
// each geometry of the study (scenarios/) brought to a steady state once, cached in
// the build directory, and rebuilt from the cache for every timed run.
//
//   shear_cell, shear_cell_gravity, chute   7400 particles between particle walls
//                                           (the scenario defaults), after a warm-up
//   hopper                                  53,125 particles, filled (the scenario's own
//                                           fill) and then discharging for 0.1 s
//   box_planar                              7400 free spheres settled on a plane, a
//                                           second plane on top of the bed sliding at 1 m/s
//
// A cached state is a LIGGGHTS dump (`<name>.dump`: id type radius mass x y z v omega at
// %.17g; type 1 free, 2 bottom wall particles, 3 top wall particles) and, beside it, a
// RunState file (`<name>.state`: domain, gravity, walls, the scenario's own state).
// Only the public API is used (Simulation, Wall, the scenario builders).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dilatant/config/config.hpp"
#include "dilatant/engine/simulation.hpp"
#include "dilatant/scenarios/run_parameters.hpp"
#include "dilatant/scenarios/run_state.hpp"
#include "dilatant/scenarios/scenario.hpp"

namespace dilatant::bench {

/// Names of the workloads, in the order the benchmarks list them.
const std::vector<std::string>& workload_names();

/// A workload's state, ready to build Simulations from.
struct Workload {
  std::string name;
  std::string origin;                  // who made the state: "dilatant" or "liggghts" (box_planar)
  std::string cache_path;              // the dump it was read from
  Config config;                       // the scenario's resolved configuration
  RunParameters run;                   // derived from it (settings.threads is set per Simulation)
  std::unique_ptr<Scenario> scenario;  // its per-step control (shear cells) and series
  ScenarioSetup setup;                 // domain, gravity, walls, particles (by id)
  RunState state;                      // the scenario's saved state (e.g. the top wall's z velocity)
  int steps_per_iteration = 200;       // the benchmark's timed chunk (10 of them per run)
};

/// Directory of the cached states: $DILATANT_BENCH_CACHE_DIR or <build dir>/bench-cache.
std::string workload_cache_dir();

/// Reads the workload from the cache, or prepares it first (settling, warm-up; progress
/// and estimates on stderr) and writes the cache. `threads` is used for preparing only.
/// box_planar: a LIGGGHTS-settled bed (box_planar_7400_liggghts.dump, made by
/// bench/liggghts/settle_box.sh) is used when present, else the dilatant-settled one.
Workload load_or_prepare(const std::string& name, int threads);

/// A Simulation of the workload's state, set up (first list and forces done) and the
/// scenario started and its state restored.
std::unique_ptr<Simulation> make_workload_simulation(Workload& w, int threads);

/// `steps` steps as the scenario runner takes them (with the per-step control when the
/// scenario has one).
void advance(Workload& w, Simulation& sim, int64_t steps);

/// The state as a LIGGGHTS data file (atom_style granular: id type diameter density
/// x y z, Velocities; ids + 1, %.17g) for read_data, and the walls as an ASCII STL
/// (mesh/surface; rectangles as coplanar strips of two triangles, about as long as wide;
/// empty string: none written).
void export_workload(const Workload& w, const std::string& data_path, const std::string& stl_path);

/// The insertion (before settling) of the box_planar bed: 7400 spheres in a
/// 9.6 x 9.6 x 100 mm box, periodic in x and y, at rest (settle_box.sh settles it in LIGGGHTS).
void export_box_insertion(const std::string& data_path);

/// Settling schedule of box_planar (both codes): steps under 100 m/s^2, then under 9.81 m/s^2.
constexpr int64_t box_settle_fast_steps = 60000;
constexpr int64_t box_settle_slow_steps = 40000;

}  // namespace dilatant::bench
