#pragma once
// Packing generation: random sequential insertion without overlap, then settling.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dilatant/engine/simulation.hpp"
#include "dilatant/scenarios/size_distribution.hpp"

namespace dilatant {

struct InsertionRegion {
  Vec3d lo, hi;  // m; particle centres are placed so whole spheres fit inside
};

struct InsertionSpec {
  std::size_t count = 0;
  double diameter_min = 0.64e-3;  // m
  double diameter_max = 0.96e-3;  // m
  SizeDistribution distribution = SizeDistribution::by_number;  // of the diameters in [min, max]
  uint64_t seed = 1;
  int64_t first_id = 0;
  int material = 0;
  std::size_t max_attempts_per_particle = 2000;
  // Optional shape inside the region: a centre x of radius r is kept only if accept(x, r).
  std::function<bool(const Vec3d&, double)> accept;
};

/// Places spheres one by one at random positions where they overlap nothing placed
/// before (nor `existing`), periodic along the axes flagged in `domain`. Throws
/// SimulationError when the region cannot take them (random insertion jams near a
/// volume fraction of 0.3 to 0.38).
std::vector<ParticleInit> insert_random(const InsertionRegion& region, const Domain& domain,
                                        const InsertionSpec& spec, const std::vector<ParticleInit>& existing = {});

/// What settle() reports while it runs (progress lines, docs/scenarios.md "Preparation").
struct SettleStatus {
  const char* phase = "";
  double time = 0;         // s, simulated time in this phase
  double max_time = 0;     // s, the phase's limit
  double rms_speed = 0;    // m/s, of the free particles
  double target = 0;       // m/s, the rms speed at which the bed counts as settled
};

/// How settle() decides that a packing is at rest, and its limit.
struct SettleSpec {
  const char* phase = "settling";
  double gravity = 0;        // m/s^2, magnitude of the settling gravity
  double mean_diameter = 0;  // m
  double mean_mass = 0;      // kg
  double rest_fraction = 0.01;  // settled: rms speed below this fraction of sqrt(g d)
  double min_time = 0.005;   // s, simulated; never settled before this
  double max_time = 0.5;     // s, simulated; beyond it settle() throws
  std::string limit_key;     // the config key of max_time, named in the error
  double check_every = 2.5e-4;  // s, simulated, between rms checks
  std::function<void(const SettleStatus&)> report;  // called after every check (may be empty)
};

/// Runs a packing under its gravity until it is at rest: the rms speed of its free
/// particles below rest_fraction of the speed gained falling one mean diameter,
/// sqrt(g d), after at least min_time. Throws SimulationError naming limit_key when
/// max_time of simulated time passes first. Returns the simulated time it took.
double settle(Simulation& sim, const SettleSpec& spec);

/// The rms speed of the free particles of `sim`, whose mean mass is `mean_mass`.
double rms_speed(const Simulation& sim, double mean_mass);

/// Sets the velocity and angular velocity of every free particle to zero (between runs).
void stop_free_particles(Simulation& sim);

/// Runs the compaction set by set_compaction_velocities for `duration`, reporting as
/// phase "compacting", then stops every free particle: the packing is then close to
/// its settled state and only has to fall the gaps the collapse left.
void run_compaction(Simulation& sim, double duration, double mean_mass,
                    const std::function<void(const SettleStatus&)>& report);

/// Kinematic compaction of a loose random packing: gives each particle the velocity
/// that carries it to `target(position)` in `duration` seconds. With a smooth map
/// (e.g. z -> 0.4 z above a floor) neighbours approach at speeds of order
/// |grad target| d / duration, so the packing closes in one gentle, nearly uniform
/// collapse instead of a free fall of its whole height.
void set_compaction_velocities(std::vector<ParticleInit>& particles, double duration,
                               const std::function<Vec3d(const Vec3d&)>& target);

/// Volume of the spheres in `particles` (m^3).
double solid_volume(const std::vector<ParticleInit>& particles);

/// Copies the current state of a simulation back into particle records, in id order.
std::vector<ParticleInit> snapshot(const Simulation& sim);

}  // namespace dilatant
