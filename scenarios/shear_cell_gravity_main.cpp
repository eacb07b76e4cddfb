// dilatant-shear-cell-gravity: the shear cell with gravity along -z. See docs/scenarios.md.
#include <memory>

#include "dilatant/scenarios/particle_wall_cell.hpp"
#include "dilatant/scenarios/runner.hpp"

int main(int argc, char** argv) {
  const auto scenario = dilatant::make_particle_wall_cell(dilatant::CellKind::shear_cell_gravity);
  return dilatant::run_scenario_main(argc, argv, *scenario);
}
