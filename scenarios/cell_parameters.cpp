#include "dilatant/scenarios/cell_parameters.hpp"

namespace dilatant {

const CellTraits& traits_of(CellKind kind) {
  // The chute's walls stay where the packing put them, so its confining pressure is
  // the settling weight: it settles under the chute's own 5 m/s^2, or the bed jams.
  // With gravity the shear localises under the top wall; from the linear profile the bed
  // below takes over a second to decelerate (docs/scenarios.md), from rest it only has
  // to creep.
  static const CellTraits shear_cell{"shear_cell", true, false, 100.0, 0.3, {0, 0, 0}, 300.0, 1.5, "linear"};
  static const CellTraits shear_cell_gravity{"shear_cell_gravity", true, false, 100.0, 0.3, {0, 0, -9.81},
                                             200.0, 4.0, "rest"};
  static const CellTraits chute{"chute", false, true, 5.0, 1.0, {5.0, 0, 0}, 0, 0, ""};
  switch (kind) {
    case CellKind::shear_cell: return shear_cell;
    case CellKind::shear_cell_gravity: return shear_cell_gravity;
    case CellKind::chute: break;
  }
  return chute;
}

void add_cell_keys(Config& c, const CellTraits& t) {
  const std::string p = t.name + ".";
  c.add_real(p + "length_x", 9.6e-3, "m", "periodic length along x", Range::positive());
  c.add_real(p + "length_y", 9.6e-3, "m", "periodic length along y", Range::positive());
  c.add_real(p + "wall_thickness", 2.0, "1", "thickness of each frozen particle wall, in mean diameters",
             Range::positive());
  c.add_real(p + "settle_gravity", t.settle_gravity, "m/s^2", "gravity along -z that settles the packing before the run",
             Range::positive());
  c.add_real(p + "settle_max_time", t.settle_max_time, "s",
             "limit on the simulated time of the settling (a longer one is an error: the bed is not at rest)",
             Range::positive());
  c.add_real3(p + "gravity", t.gravity, "m/s^2", "gravity during the run");
  c.add_integer(p + "series_slabs", 8,
                "slabs between the walls whose phi and mean vx each series row records (phi_slab_k, vx_slab_k; "
                "0: none)",
                Range::closed(0, 64));
  if (t.prepared_flow) {
    // Preparation (docs/scenarios.md): the settled bed flows under the run's gravity
    // with the top wall floating under this pressure, then the wall is frozen, so the
    // fixed walls hold a bed at its flowing packing fraction.
    c.add_real(p + "prepare_pressure_ratio", 0.8, "1",
               "pressure on the floating top wall while preparing, as a fraction of the wall shear stress the "
               "weight needs (free mass |G| / (2 Lx Ly)); 0: no preparation, walls frozen as settled",
               Range::non_negative());
    c.add_real(p + "prepare_time", 0.05, "s",
               "duration of the preparation, after which the top wall is frozen where it is", Range::non_negative());
  }
  if (t.floating_top_wall) {
    c.add_real(p + "wall_pressure", t.wall_pressure, "Pa", "pressure Pw applied on the top wall", Range::positive());
    c.add_real(p + "wall_velocity", t.wall_velocity, "m/s", "top wall velocity Vw along x", Range::non_negative());
    c.add_text(p + "initial_velocity", t.initial_velocity,
               "velocity of the free particles at the start: 'linear' (the profile 0..Vw across the bed) or 'rest'",
               {"linear", "rest"});
    c.add_real(p + "wall_mass", 0.0, "kg", "mass M of the top wall in its z motion; 0: its particles' mass",
               Range::non_negative());
    c.add_real(p + "wall_damping_time", 1e-3, "s",
               "relaxation time tau of the top wall's z velocity (damping M/tau; 0: undamped)", Range::non_negative());
  }
}

CellParameters CellParameters::read(const Config& c, const CellTraits& t) {
  const std::string p = t.name + ".";
  CellParameters q;
  q.length_x = c.real(p + "length_x");
  q.length_y = c.real(p + "length_y");
  q.wall_thickness = c.real(p + "wall_thickness");
  q.settle_gravity = c.real(p + "settle_gravity");
  q.settle_max_time = c.real(p + "settle_max_time");
  q.gravity = c.real3(p + "gravity");
  q.series_slabs = static_cast<std::size_t>(c.integer(p + "series_slabs"));
  if (t.floating_top_wall) {
    q.wall_pressure = c.real(p + "wall_pressure");
    q.wall_velocity = c.real(p + "wall_velocity");
    q.wall_mass = c.real(p + "wall_mass");
    q.wall_damping_time = c.real(p + "wall_damping_time");
    q.linear_start = c.text(p + "initial_velocity") == "linear";
  }
  if (t.prepared_flow) {
    q.prepare_pressure_ratio = c.real(p + "prepare_pressure_ratio");
    q.prepare_time = c.real(p + "prepare_time");
  }
  return q;
}

}  // namespace dilatant
