#pragma once
// The command line and run loop every scenario executable shares:
//   dilatant-<geometry> [--config FILE] [--set key=value]... [--out DIR] [--threads N]
//       [--seed N] [--duration SECONDS | --steps N] [--frame-every SECONDS]
//       [--quiet] [--resume] [--overwrite] [--print-config]
// Output directory: config.toml (resolved), frames.h5 + frames.xmf, series.csv,
// checkpoint.latest with its checkpoint-STEP.{engine,state}.
#include <string>

#include "dilatant/scenarios/scenario.hpp"

namespace dilatant {

/// Parses the command line and runs the scenario. Returns the process exit code:
/// 0 done, 1 bad input or a failed run, 130/143 stopped by SIGINT/SIGTERM (after
/// writing the current frame and a checkpoint).
int run_scenario_main(int argc, char** argv, Scenario& scenario);

}  // namespace dilatant
