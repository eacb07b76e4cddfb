// dilatant-shear-cell: the shear cell without gravity (top wall at Vw, floating under Pw). See docs/scenarios.md.
#include <memory>

#include "dilatant/scenarios/particle_wall_cell.hpp"
#include "dilatant/scenarios/runner.hpp"

int main(int argc, char** argv) {
  const auto scenario = dilatant::make_particle_wall_cell(dilatant::CellKind::shear_cell);
  return dilatant::run_scenario_main(argc, argv, *scenario);
}
