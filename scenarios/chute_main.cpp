// dilatant-chute: the vertical chute (fixed particle walls, gravity along x). See docs/scenarios.md.
#include <memory>

#include "dilatant/scenarios/particle_wall_cell.hpp"
#include "dilatant/scenarios/runner.hpp"

int main(int argc, char** argv) {
  const auto scenario = dilatant::make_particle_wall_cell(dilatant::CellKind::chute);
  return dilatant::run_scenario_main(argc, argv, *scenario);
}
