// dilatant-box: the generic box (insertion or LIGGGHTS dump import/export). See docs/scenarios.md.
#include <memory>

#include "dilatant/scenarios/box.hpp"
#include "dilatant/scenarios/runner.hpp"

int main(int argc, char** argv) {
  const auto scenario = dilatant::make_box();
  return dilatant::run_scenario_main(argc, argv, *scenario);
}
