#pragma once
// A dense bed between two layers of frozen particles, the top layer sliding in +x:
// the state the study's shear cell runs in, used by benchmarks, tests and the demo.
//
// Walls are built the way the study describes them, from the particles themselves:
// particles are inserted at random into a tall periodic box (volume fraction 0.25),
// carried down together to a loose packing of 0.5 (compaction velocities, packing.hpp),
// settled under strong gravity onto a flat plane until at rest, and then the
// particles within wall_thickness mean diameters of the bottom and of the top of the
// bed are turned into kinematic wall particles.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dilatant/engine/simulation.hpp"
#include "dilatant/scenarios/packing.hpp"

namespace dilatant {

struct ShearedBedSpec {
  std::size_t count = 7400;        // all particles, wall particles included
  double length_x = 9.6e-3;        // m, periodic
  double length_y = 9.6e-3;        // m, periodic
  double mean_diameter = 0.8e-3;   // m
  double diameter_spread = 0.2;    // diameters uniform in mean*(1 -+ spread)
  double diameter_min = 0;         // m; when both are > 0 they replace mean*(1 -+ spread)
  double diameter_max = 0;         // m
  SizeDistribution distribution = SizeDistribution::by_number;
  double timestep = 1e-6;          // s, of the settling run
  double settle_gravity = 100.0;   // m/s^2, only to settle fast; the bed has none after
  double insert_fraction = 0.25;   // volume fraction of the random insertion (it jams near 0.35)
  double compaction_time = 0.01;   // s: the loose packing is carried down to compaction_fraction in this
  double compaction_fraction = 0.5;  // time and stopped there (packing.hpp); below jamming, so no overlaps
  double settle_max_time = 0.5;    // s, simulated: settling beyond it is an error naming settle_limit_key
  std::string settle_limit_key;
  std::function<void(const SettleStatus&)> report;  // progress of the settling (may be empty)
  double wall_velocity = 1.0;      // m/s, +x velocity of the top layer
  double wall_thickness = 2.0;     // in mean diameters, of each frozen layer
  bool linear_profile = true;      // free particles start on the linear profile 0..Vw; false: at rest
  uint64_t seed = 1;
  int threads = 1;
  Material material;
};

struct ShearedBed {
  Domain domain;
  std::vector<ParticleInit> particles;  // free and kinematic, by id
  double bottom_z = 0, top_z = 0;       // m, the inner faces of the wall layers (centres)
};

/// Builds the bed (insert, settle, freeze the walls, start the free particles on a linear
/// shear profile or at rest).
ShearedBed build_sheared_bed(const ShearedBedSpec& spec);

/// The expensive half of build_sheared_bed: the settled packing (every particle free, in
/// id order) and its box. It depends on neither the wall velocity nor the wall thickness.
ShearedBed settle_sheared_bed(const ShearedBedSpec& spec);

/// The cheap half: freezes the walls of a settled packing and sets the start velocities.
ShearedBed freeze_sheared_bed(const ShearedBed& settled, const ShearedBedSpec& spec);

/// Tiles a bed nx by ny times in x and y: a bigger bed of the same density.
ShearedBed tile_bed(const ShearedBed& bed, int nx, int ny);

}  // namespace dilatant
