#pragma once
// What a geometry supplies to the shared runner (runner.hpp): its keys and checks,
// its initial state, an optional per-step control, and its time-series columns.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dilatant/engine/simulation.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/scenarios/packing.hpp"
#include "dilatant/scenarios/run_parameters.hpp"
#include "dilatant/scenarios/run_state.hpp"

namespace dilatant {

/// Everything a Simulation is constructed from, plus the particles of a new run.
struct ScenarioSetup {
  Domain domain;
  Vec3d gravity{0, 0, 0};
  std::size_t material_count = 1;  // copies of the one material (e.g. one per dump type)
  std::vector<Wall> walls;
  std::vector<ParticleInit> particles;  // empty when resuming
};

/// A prepared bed: the expensive part of a new run's initial state (the settled
/// packing, the chute's prepared flow, the filled hopper), which bed_file.hpp saves,
/// reloads and caches.
struct Bed {
  Domain domain;
  std::vector<ParticleInit> particles;  // in id order
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  /// Name in outputs and messages ("shear_cell", "hopper", ...).
  virtual std::string name() const = 0;
  /// Declares the geometry's keys and changes common defaults (after add_common_keys).
  virtual void add_keys(Config& config) const = 0;
  /// Checks that need the derived parameters (e.g. geometry that cannot hold the
  /// particles); throws ConfigError. Runs before any output is written.
  virtual void check(const Config&, const RunParameters&) const {}
  /// Checks what the run will write (e.g. a directory to export into), once the
  /// output directory exists and before the run starts; throws ConfigError.
  virtual void check_output(const Config&, const std::string& /*out_dir*/) const {}
  /// The file a new run's particles come from (an import), to name in messages about
  /// them; empty when they are generated.
  virtual std::string input_source(const Config&) const { return {}; }
  /// Builds the initial state (packing, walls) of a new run: by default from_bed(prepare()).
  virtual ScenarioSetup build(const Config& config, const RunParameters& run) {
    return from_bed(prepare(config, run), config, run);
  }
  /// The keys whose values make this run's bed (prepare() reads no others); empty when
  /// the run has no bed to save or reuse (the box, an imported state): then build() is used.
  virtual std::vector<std::string> bed_keys(const Config&) const { return {}; }
  /// The expensive part (insertion, settling, ...), reporting its progress to the
  /// preparation report.
  virtual Bed prepare(const Config&, const RunParameters&) { return {}; }
  /// The cheap part: the run's initial state from a prepared bed.
  virtual ScenarioSetup from_bed(const Bed&, const Config&, const RunParameters&) { return {}; }
  /// Where prepare() reports its progress (docs/scenarios.md "Preparation").
  void set_preparation_report(std::function<void(const SettleStatus&)> report) { report_ = std::move(report); }
  /// Called once the Simulation holds its particles (new run or checkpoint).
  virtual void start(Simulation&, const Config&) {}
  /// True when after_step must run after every step (a controlled wall).
  virtual bool controls_each_step() const { return false; }
  /// After each step's forces: may read forces and kinematic particles and set
  /// kinematic velocities only (the free particles have begun the next step; see
  /// engine/dilatant/engine/kinematic_control.hpp).
  virtual void after_step(Simulation&) {}
  /// The time-series columns; called after start (they may depend on the started state).
  virtual std::vector<std::string> series_columns() const = 0;
  /// One time-series row (averages since the last row where the scenario keeps them).
  virtual std::vector<double> series_row(const Simulation& sim) = 0;
  /// Scenario state a checkpoint must carry (e.g. the top wall's velocity).
  virtual void save_state(RunState&) const {}
  virtual void load_state(const RunState&) {}
  /// At the end of the run (e.g. export a dump into the output directory).
  virtual void finish(const Simulation&, const Config&, const std::string& /*out_dir*/) {}

 protected:
  std::function<void(const SettleStatus&)> report_;
};

/// The keys every bed depends on (particles, material, contact, timestep, skin, seed)
/// plus every key of `section` except those named in `except`.
std::vector<std::string> common_bed_keys(const Config& config, const std::string& section,
                                         const std::vector<std::string>& except = {});

/// Runs `steps` steps with the scenario's per-step control, if it has one, in one
/// Simulation::run call (one pass over the particles per step).
inline void run_steps(Scenario& scenario, Simulation& sim, int64_t steps) {
  struct Control final : KinematicControl {
    explicit Control(Scenario& s) : scenario(s) {}
    void after_forces(Simulation& sim) override { scenario.after_step(sim); }
    Scenario& scenario;
  } control(scenario);
  sim.run(steps, scenario.controls_each_step() ? &control : nullptr);
}

}  // namespace dilatant
