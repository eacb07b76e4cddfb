#pragma once
// The keys every scenario shares (Table 1 of the study and the run controls) and the
// engine settings derived from them, with the checks that involve several keys
// (diameters, the timestep against the shortest contact duration, cadences).
#include <cstdint>

#include "dilatant/engine/simulation.hpp"
#include "dilatant/config/config.hpp"
#include "dilatant/scenarios/size_distribution.hpp"

namespace dilatant {

/// Declares [run], [particles], [material], [contact] and [numerics] with the study's values.
void add_common_keys(Config& config);

struct RunParameters {
  Material material;
  SimulationSettings settings;  // gravity is the scenario's
  double mean_diameter = 0;     // m
  double diameter_min = 0, diameter_max = 0;  // m
  SizeDistribution size_distribution = SizeDistribution::by_number;
  std::size_t count = 0;
  uint64_t seed = 1;
  int64_t end_step = 0;         // the run stops after this step (total, over restarts)
  int64_t frame_steps = 0;      // steps between frames
  int64_t series_steps = 0;     // steps between time-series rows
  int64_t checkpoint_every = 0; // frames between checkpoints
  double contact_duration = 0;  // s, the shortest (two smallest particles)
};

/// Validates the cross-key rules and derives the engine settings; throws ConfigError.
RunParameters derive_run_parameters(const Config& config);

/// Duration of a head-on contact of two particles of diameter d: Hooke from its
/// constants (damped oscillator), Hertz for an elastic impact at `impact_velocity`.
double contact_duration(const Material& m, const ContactSettings& s, ContactModel model, double diameter,
                        double impact_velocity);

/// Mean of d^3 of the run's diameters: the mean particle volume is pi/6 of it.
inline double mean_diameter_cubed(const RunParameters& run) {
  return mean_diameter_cubed(run.diameter_min, run.diameter_max, run.size_distribution);
}

}  // namespace dilatant
