#!/usr/bin/env bash
# The main job (about a minute on 2 cores once built): installs what is missing,
# builds dilatant (Release), prepares (or takes from the bed cache) a 3000-particle
# shear cell bed, shears it at two wall speeds (0.5 and 1.5 m/s under 300 Pa, 0.2 s
# each, the two runs side by side), coarse-grains the last 100 ms of each and draws
# phi(I) and mu(I) against the study's lines (docs/reproduction/study_constants.json).
# Outputs go to out/main/ (or $DILATANT_MAIN_OUT); a rerun replaces them.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${DILATANT_BUILD_DIR:-"$here/build"}
out=${DILATANT_MAIN_OUT:-"$here/out/main"}
"$here/scripts/setup.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)" --target dilatant-shear-cell dilatant-analyze
mkdir -p "$out"
cell=("$build/scenarios/dilatant-shear-cell" --set particles.count=3000 --overwrite)
# The bed: settled once (a few seconds), then from the cache ($DILATANT_CACHE_DIR or
# ~/.cache/dilatant); the wall speed is not a preparation key, so both runs share it.
"${cell[@]}" --out "$out/bed" --duration 0 --quiet
speeds=(0.5 1.5)
duration=0.2
pids=()
for v in "${speeds[@]}"; do
  # One thread each, side by side: two cores, two runs.
  "${cell[@]}" --out "$out/shear_V$v" --bed "$out/bed/bed.bin" --threads 1 --quiet \
    --set shear_cell.wall_velocity="$v" --duration "$duration" --frame-every 0.005 &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p"; done
# The last 20 frames of each (100-200 ms): the top wall finds its height within about
# 10 ms, and the layer-averaged phi and mu are steady from about 30 ms on.
"$build/analysis/dilatant-analyze" "$out/shear_V0.5/frames.h5" "$out/shear_V1.5/frames.h5" \
  --labels "Vw 0.5 m/s,Vw 1.5 m/s" --out "$out/analysis" --window -20: --overwrite \
  --reference-fits "$here/docs/reproduction/study_constants.json" --plot
/usr/bin/python3 "$here/scripts/main_summary.py" "$out" "$here/docs/reproduction/study_constants.json" "$duration" "${speeds[@]}"
echo "main job done: runs in $out/shear_V*, profiles, fits and figures (phi_I.png, mu_I.png) in $out/analysis"
