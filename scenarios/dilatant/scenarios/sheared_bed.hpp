#pragma once
// A dense bed between two layers of frozen particles, the top layer sliding in +x:
// the state the study's shear cell runs in, used by benchmarks, tests and the demo.
//
// Walls are built the way the study describes them, from the particles themselves:
// particles are inserted at random into a tall periodic box, settled under strong
// gravity onto a flat plane, and then the particles within one mean diameter of the
// bottom and of the top of the bed are turned into kinematic wall particles.
#include <cstdint>
#include <vector>

#include "dilatant/engine/simulation.hpp"

namespace dilatant {

struct ShearedBedSpec {
  std::size_t count = 7400;        // all particles, wall particles included
  double length_x = 9.6e-3;        // m, periodic
  double length_y = 9.6e-3;        // m, periodic
  double mean_diameter = 0.8e-3;   // m
  double diameter_spread = 0.2;    // diameters uniform in mean*(1 -+ spread)
  double diameter_min = 0;         // m; when both are > 0 they replace mean*(1 -+ spread)
  double diameter_max = 0;         // m
  double timestep = 1e-6;          // s, of the settling run
  double settle_gravity = 100.0;   // m/s^2, only to settle fast; the bed has none after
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

/// Tiles a bed nx by ny times in x and y: a bigger bed of the same density.
ShearedBed tile_bed(const ShearedBed& bed, int nx, int ny);

}  // namespace dilatant
