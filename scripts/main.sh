#!/usr/bin/env bash
# The main job: installs what is missing, builds dilatant (Release) and runs a short
# demonstration: a dense bed between frozen particle walls, settled and sheared.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${DILATANT_BUILD_DIR:-"$here/build"}
"$here/scripts/setup.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)" --target dilatant-demo
"$build/scenarios/dilatant-demo" --count 2000 --steps 5000 --threads "$(nproc)"
