#!/bin/bash
# The reproduction campaign through Snakemake (reproduction/README.md):
#   bash reproduction/run.sh [--quick | --profile quick|short|study] [--cores N] [--hours H]
#        [--build-dir DIR] [--no-build] [--work DIR] [--results DIR] [--docdir DIR] [-- SNAKEMAKE ARGS]
# Builds the executables into --build-dir (default build-repro/), then runs every rule
# not yet done; --hours H stops the runs after H hours of wall time with their
# checkpoints stored (exit status non-zero: rerun the same command to continue).
set -euo pipefail
here=$(dirname "$(readlink -f "$0")")
repo=$(dirname "$here")
profile=short; cores=2; build="$repo/build-repro"; no_build=0; hours=""; cfg=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) profile=quick ;;
    --profile) profile=$2; shift ;;
    --cores) cores=$2; shift ;;
    --hours) hours=$2; shift ;;
    --build-dir) build=$(readlink -f "$2"); shift ;;
    --no-build) no_build=1 ;;
    --work|--results|--docdir) cfg+=("${1#--}=$(readlink -f "$2")"); shift ;;
    --) shift; break ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1 (see --help; snakemake options go after --)" >&2; exit 2 ;;
  esac
  shift
done
if [ "$no_build" = 0 ]; then
  [ -f "$build/CMakeCache.txt" ] || cmake -S "$repo" -B "$build" -DDILATANT_BUILD_BENCH=OFF -DDILATANT_BUILD_TESTS=OFF >/dev/null
  cmake --build "$build" -j "$cores" --target dilatant-shear-cell dilatant-shear-cell-gravity dilatant-chute \
    dilatant-hopper dilatant-analyze >/dev/null
fi
if [ -n "$hours" ]; then
  # Each run stops at its next frame once the deadline minus a margin is reached (Snakefile: MARGIN).
  cfg+=("deadline=$(python3 -c "import time; print(int(time.time() + 3600 * $hours))")")
fi
# Runs already begun (a stored state, no done.json) go first, so that a campaign continued
# over many sittings finishes runs rather than starting new ones.
results="$here/results/$profile"
for c in "${cfg[@]}"; do case "$c" in results=*) results=${c#results=} ;; esac; done
started=()
for state in "$results"/*/state.json; do
  [ -f "$state" ] && [ ! -f "$(dirname "$state")/done.json" ] && started+=("$(dirname "$state")/done.json")
done
# The greedy scheduler: Snakemake 7's ILP scheduler overflows on --prioritize's infinite
# priority and then starts every prioritized job at once, whatever --cores says.
[ ${#started[@]} -gt 0 ] && set -- --scheduler greedy --prioritize "${started[@]}" "$@"
exec snakemake -s "$here/Snakefile" --cores "$cores" --keep-going --rerun-triggers mtime \
  --directory "$here" --config profile="$profile" build="$build" "${cfg[@]}" "$@"
