#!/bin/sh
# Makes the LIGGGHTS-settled box_planar bed that dilatant_bench (BM_Scenario/box_planar)
# and bench/compare_workloads.sh prefer over the dilatant-settled one:
#   sh bench/liggghts/settle_box.sh [BUILD_DIR=build]
# dilatant inserts the 7400 spheres (seed 1), LIGGGHTS 3.8 settles them (settle_box.in:
# 100,000 steps, about 3-5 minutes on one core), and the settled dump goes into the
# build's cache as bench-cache/box_planar_7400_liggghts.dump (%.17g; the cache dir can
# be moved with $DILATANT_BENCH_CACHE_DIR). Delete that file to use the dilatant-settled bed.
set -eu
# SETTLE_FAST / SETTLE_SLOW (steps) shorten the schedule for a test only: the cached bed is then not settled.
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=${1:-$HERE/../../build}
CACHE=${DILATANT_BENCH_CACHE_DIR:-$BUILD/bench-cache}
OUT=$CACHE/box_planar_7400_liggghts.dump
mkdir -p "$CACHE"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$BUILD/bench/dilatant-bench-workload" box-insertion "$TMP/insertion.data"
echo "settle_box: settling 7400 spheres in LIGGGHTS (100,000 steps, a few minutes on one core)..." >&2
(cd "$TMP" && ${LIGGGHTS:-liggghts} -in "$HERE/settle_box.in" -var data "$TMP/insertion.data" \
    -var out "$TMP/settled.dump" -var fast "${SETTLE_FAST:-60000}" -var slow "${SETTLE_SLOW:-40000}" -log none > "$TMP/settle.log" 2>&1) ||
    { tail -20 "$TMP/settle.log" >&2; exit 1; }
grep -E '^ +[0-9]+ +7400 ' "$TMP/settle.log" | tail -3 >&2 || true
mv "$TMP/settled.dump" "$OUT"
echo "settle_box: wrote $OUT" >&2
