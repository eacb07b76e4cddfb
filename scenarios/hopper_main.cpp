// dilatant-hopper: the pseudo-2D hopper with outlet recycling. See docs/scenarios.md.
#include <memory>

#include "dilatant/scenarios/hopper.hpp"
#include "dilatant/scenarios/runner.hpp"

int main(int argc, char** argv) {
  const auto scenario = dilatant::make_hopper();
  return dilatant::run_scenario_main(argc, argv, *scenario);
}
