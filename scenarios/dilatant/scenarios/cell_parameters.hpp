#pragma once
// What distinguishes the three particle-wall cells (particle_wall_cell.hpp), as data:
// each geometry's defaults, and its config section read once into a typed struct.
#include <cstddef>
#include <string>

#include "dilatant/config/config.hpp"
#include "dilatant/scenarios/particle_wall_cell.hpp"

namespace dilatant {

/// A geometry's own defaults and the parts of the model it uses.
struct CellTraits {
  std::string name;                   // the config section and the executable's name
  bool floating_top_wall = false;     // shear cells: the top wall slides at Vw and floats under Pw
  bool prepared_flow = false;         // chute: fixed walls around a bed that flowed before the run
  double settle_gravity = 0;          // m/s^2
  double settle_max_time = 0;         // s
  Real3 gravity{0, 0, 0};             // m/s^2, during the run
  double wall_pressure = 0;           // Pa (floating_top_wall)
  double wall_velocity = 0;           // m/s (floating_top_wall)
  std::string initial_velocity;       // "linear" or "rest" (floating_top_wall)
};
const CellTraits& traits_of(CellKind kind);

/// The geometry's section of the config, read once (add_keys declares it).
struct CellParameters {
  double length_x = 0, length_y = 0;  // m
  double wall_thickness = 0;          // mean diameters
  double settle_gravity = 0;          // m/s^2
  double settle_max_time = 0;         // s
  Real3 gravity{0, 0, 0};             // m/s^2
  std::size_t series_slabs = 0;
  // Floating top wall (shear cells); zero and "rest" for the chute.
  double wall_pressure = 0, wall_velocity = 0, wall_mass = 0, wall_damping_time = 0;
  bool linear_start = false;
  // The chute's preparation; zero for the shear cells.
  double prepare_pressure_ratio = 0, prepare_time = 0;

  static CellParameters read(const Config& c, const CellTraits& traits);
};

/// Declares the geometry's keys with its defaults.
void add_cell_keys(Config& c, const CellTraits& traits);

}  // namespace dilatant
