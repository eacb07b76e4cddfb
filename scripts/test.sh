#!/usr/bin/env bash
# Installs what is missing, builds dilatant (Release, SIMD for this machine) and
# runs the whole test suite under ctest, then fuzzes the input readers for about
# two minutes (scripts/fuzz.sh; skipped without clang-14).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${DILATANT_BUILD_DIR:-"$here/build"}
"$here/scripts/setup.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDILATANT_BUILD_TESTS=ON -DDILATANT_BUILD_BENCH=ON
cmake --build "$build" -j "$(nproc)"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 900
"$here/scripts/fuzz.sh"
