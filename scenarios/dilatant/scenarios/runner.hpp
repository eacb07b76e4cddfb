#pragma once
#include <string>
#include "dilatant/scenarios/scenario.hpp"

namespace dilatant {

/// Parses the command line and runs the scenario. Returns the process exit code:
/// 0 done, 1 bad input or a failed run, 130/143 stopped by SIGINT/SIGTERM (after
/// writing the current frame and a checkpoint).
int run_scenario_main(int argc, char** argv, Scenario& scenario);

}  // namespace dilatant
