#pragma once
// Packing generation: random sequential insertion without overlap, then settling.
#include <cstdint>
#include <functional>
#include <vector>

#include "dilatant/engine/simulation.hpp"

namespace dilatant {

struct InsertionRegion {
  Vec3d lo, hi;  // m; particle centres are placed so whole spheres fit inside
};

struct InsertionSpec {
  std::size_t count = 0;
  double diameter_min = 0.64e-3;  // m
  double diameter_max = 0.96e-3;  // m; diameters uniform by number in [min, max]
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

/// Runs a packing under gravity `g` (m/s^2) until it is at rest: the rms speed of
/// its particles, whose mean mass is `mean_mass`, below 1 % of the speed gained
/// falling one mean diameter, after at least 20,000 steps and at most `max_steps`.
void settle(Simulation& sim, double g, double mean_diameter, double mean_mass, int64_t max_steps);

/// Volume of the spheres in `particles` (m^3).
double solid_volume(const std::vector<ParticleInit>& particles);

/// Copies the current state of a simulation back into particle records, in id order.
std::vector<ParticleInit> snapshot(const Simulation& sim);

}  // namespace dilatant
