#!/usr/bin/env bash
# The main job: installs what is missing, builds dilatant (Release), runs a short
# shear cell (3000 particles between frozen particle walls, top wall at 1.5 m/s under
# 300 Pa, 50 ms), coarse-grains its frames and draws phi(I) and mu(I).
# Outputs go to out/main/ (or $DILATANT_MAIN_OUT); a rerun replaces them.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${DILATANT_BUILD_DIR:-"$here/build"}
out=${DILATANT_MAIN_OUT:-"$here/out/main"}
"$here/scripts/setup.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)" --target dilatant-shear-cell dilatant-analyze
mkdir -p "$out"
"$build/scenarios/dilatant-shear-cell" --out "$out/shear_cell" --overwrite --threads "$(nproc)" \
  --duration 0.05 --frame-every 0.005 --set particles.count=3000
# The last 6 frames (25-50 ms), after the top wall has settled under the pressure.
"$build/analysis/dilatant-analyze" "$out/shear_cell/frames.h5" --out "$out/analysis" --window -6: \
  --overwrite --plot
echo "main job done: frames in $out/shear_cell, profiles, fits and figures in $out/analysis"
