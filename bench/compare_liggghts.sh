#!/usr/bin/env bash
# Speed of dilatant against LIGGGHTS 3.8 (and LAMMPS, if installed) on the same
# state: the settled 7400-particle sheared bed of dilatant_bench, hooke/history with
# the Table 1 material, dt 1 us, skin 0.1 mm, top wall particles at 1 m/s.
# Prints a markdown table (stdout); progress goes to stderr.
#
#   bench/compare_liggghts.sh                 # build if needed, run, print the table
#   bench/compare_liggghts.sh --save          # ... and write bench/results/<date>-<machine>.md
#   options: --build-dir DIR (default: build), --steps N (LIGGGHTS/LAMMPS steps, default 2000),
#            --repeat R (runs per code, median reported, default 3), --save, --out FILE,
#            --sizes (also time BM_FullStep at 7400, 44400 and 1065600 particles: about 2 minutes more)
#   environment: LIGGGHTS (default liggghts), LAMMPS (default lmp), PYTHON (default python3),
#                MACHINE (label for --save; default <hostname>-<nproc>cpu)
#
# dilatant's numbers are BM_FullStep/7400 of dilatant_bench (2000 steps per run, set-up
# excluded, like LIGGGHTS's "Loop time"), on 1 and 2 threads, median of the repetitions.
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
BUILD=$ROOT/build
STEPS=2000
REPEAT=3
SAVE=no
SIZES=no
OUT=
while [ $# -gt 0 ]; do
    case $1 in
        --build-dir) BUILD=$2; shift 2 ;;
        --steps) STEPS=$2; shift 2 ;;
        --repeat) REPEAT=$2; shift 2 ;;
        --save) SAVE=yes; shift ;;
        --sizes) SIZES=yes; shift ;;
        --out) OUT=$2; SAVE=yes; shift 2 ;;
        -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
        *) echo "compare_liggghts.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    esac
done
case $BUILD in /*) ;; *) BUILD=$ROOT/$BUILD ;; esac
LIGGGHTS=${LIGGGHTS:-liggghts}
LAMMPS=${LAMMPS:-lmp}
PYTHON=${PYTHON:-python3}
log() { echo "compare_liggghts: $*" >&2; }

# ---- build ------------------------------------------------------------------
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
    log "configuring $BUILD (Release)"
    cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >&2
fi
log "building dilatant_bench and dilatant-export-bed in $BUILD"
cmake --build "$BUILD" -j"$(nproc)" --target dilatant_bench dilatant-export-bed >&2
BENCH=$BUILD/bench/dilatant_bench
EXPORT=$BUILD/bench/dilatant-export-bed

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

# ---- the shared state -------------------------------------------------------
log "exporting the cached bed (settles it first if the cache is missing: about a minute)"
"$EXPORT" "$WORK/bed.data" >&2
ATOMS=$(awk '/ atoms$/ { print $1; exit }' "$WORK/bed.data")

LOAD0=$(cut -d' ' -f1-3 /proc/loadavg)
if awk -v l="${LOAD0%% *}" 'BEGIN { exit !(l > 0.5) }'; then
    log "warning: load average $LOAD0 before the runs: other work on this machine will distort the numbers"
fi
# CPU seconds: the whole machine's busy time, and this script's children's time (bash `times`).
machine_busy() { awk -v hz="$(getconf CLK_TCK)" '/^cpu / { printf "%.2f", ($2 + $3 + $4 + $7 + $8 + $9) / hz }' /proc/stat; }
# `times` must run in this shell, not in a $(...) subshell, to see its children.
own_cpu() { awk 'NR == 2 { gsub(/[ms]/, " "); print $1 * 60 + $2 + $3 * 60 + $4 }' "$1"; }
times > "$WORK/times.0"; BUSY0=$(machine_busy) WALL0=$(date +%s.%N)
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) exit 1; print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]) }'; }
best() { sort -g | tail -1 | grep . ; }

# One run of a LAMMPS-family binary; prints its particle-steps/s, from the line
# "Loop time of X on P procs for N steps with M atoms".
run_lammps_family() {  # $1 = binary, $2 = input file, $3 = log name
    (cd "$WORK" && "$1" -in "$2" -var data "$WORK/bed.data" -var steps "$STEPS" -log none > "$WORK/$3.out" 2>&1) ||
        { log "$3 failed; its output:"; tail -20 "$WORK/$3.out" >&2; return 1; }
    awk '/^Loop time of/ { printf "%.6g\n", $9 * $12 / $4; found = 1 } END { exit !found }' "$WORK/$3.out" ||
        { log "$3: no 'Loop time' line in its output"; return 1; }
}

HAVE_LIG=no HAVE_LMP=no LIG_VERSION="not installed" LMP_VERSION="not installed"
command -v "$LIGGGHTS" > /dev/null && HAVE_LIG=yes || log "no '$LIGGGHTS' on PATH (apt-get install liggghts): no LIGGGHTS row"
command -v "$LAMMPS" > /dev/null && HAVE_LMP=yes || log "no '$LAMMPS' on PATH (apt-get install lammps): no LAMMPS row"

# The codes take turns within each round, so a change in machine load hits all of them.
: > "$WORK/liggghts.rates"; : > "$WORK/lammps.rates"
for r in $(seq "$REPEAT"); do
    rate=
    if [ "$HAVE_LIG" = yes ]; then
        rate=$(run_lammps_family "$LIGGGHTS" "$HERE/liggghts/sheared_bed.in" "liggghts.$r") && echo "$rate" >> "$WORK/liggghts.rates"
        log "round $r: LIGGGHTS, 1 core, $STEPS steps: ${rate:-failed} particle-steps/s"
    fi
    rate=
    if [ "$HAVE_LMP" = yes ]; then
        rate=$(run_lammps_family "$LAMMPS" "$HERE/lammps/sheared_bed.in" "lammps.$r") && echo "$rate" >> "$WORK/lammps.rates"
        log "round $r: LAMMPS, 1 core, $STEPS steps: ${rate:-failed} particle-steps/s"
    fi
    log "round $r: dilatant_bench BM_FullStep/7400, threads 1 and 2"
    "$BENCH" --benchmark_filter='^BM_FullStep/7400/' --benchmark_format=json > "$WORK/dilatant.$r.json"
done
if [ "$SIZES" = yes ]; then
    log "dilatant_bench BM_FullStep at every size (the 1M bed needs about 1 GB)"
    "$BENCH" --benchmark_filter='^BM_FullStep/' --benchmark_format=json > "$WORK/sizes.json"
fi
LOAD1=$(cut -d' ' -f1-3 /proc/loadavg)
times > "$WORK/times.1"
OTHERS=$(awk -v b0="$BUSY0" -v b1="$(machine_busy)" -v o0="$(own_cpu "$WORK/times.0")" -v o1="$(own_cpu "$WORK/times.1")" -v w0="$WALL0" -v w1="$(date +%s.%N)" \
    -v n="$(nproc)" 'BEGIN { x = ((b1 - b0) - (o1 - o0)) / ((w1 - w0) * n); printf "%.0f", 100 * (x < 0 ? 0 : x) }')
log "other processes used about $OTHERS % of the machine's CPU time during the runs"
LIG_RATE=$(median < "$WORK/liggghts.rates" || true)
LMP_RATE=$(median < "$WORK/lammps.rates" || true)
LIG_BEST=$(best < "$WORK/liggghts.rates" || true)
LMP_BEST=$(best < "$WORK/lammps.rates" || true)
LIG_BUILDS=$(awk '/^Neighbor list builds/ { print $NF }' "$WORK/liggghts.1.out" 2>/dev/null || true)
[ "$HAVE_LIG" = yes ] && LIG_VERSION=$(sed -n 's/^LIGGGHTS (Version \(.*\), compiled.*/\1/p' "$WORK/liggghts.1.out" | head -1)
[ "$HAVE_LMP" = yes ] && LMP_VERSION=$(sed -n 's/^LAMMPS (\(.*\))$/\1/p' "$WORK/lammps.1.out" | head -1)

read -r DIL1 DIL2 SIMD CONTACTS REBUILD DIL1_BEST DIL2_BEST < <("$PYTHON" - "$WORK"/dilatant.*.json <<'EOF'
import json, statistics, sys
runs = [json.load(open(p)) for p in sys.argv[1:]]
def values(threads, key):  # run names look like BM_FullStep/7400/threads:1/iterations:10/real_time
    return [b[key] for d in runs for b in d["benchmarks"]
            if b["run_name"].startswith(f"BM_FullStep/7400/threads:{threads}/")]
med = lambda t, k: statistics.median(values(t, k))
for t in (1, 2):
    print(f"compare_liggghts: dilatant {t} thread(s): " + " ".join("%.4g" % v for v in values(t, "particle_steps_per_second")),
          file=sys.stderr)
print("%.6g %.6g %s %.3g %.3g %.6g %.6g" % (med(1, "particle_steps_per_second"), med(2, "particle_steps_per_second"),
      runs[0]["context"].get("simd_arch", "?"), med(1, "contacts_per_particle"), 1000.0 / max(med(1, "rebuilds_per_1000_steps"), 1e-9),
      max(values(1, "particle_steps_per_second")), max(values(2, "particle_steps_per_second"))))
EOF
)

# ---- the table --------------------------------------------------------------
mps() { awk -v a="$1" 'BEGIN { printf "%.2f M", a / 1e6 }'; }
# The rows of one statistic: $1 LIGGGHTS, $2 LAMMPS, $3 dilatant 1 thread, $4 2 threads.
rows() {
    local lig=$1 lmp=$2
    ratio() { [ -n "$lig" ] && awk -v a="$1" -v b="$lig" 'BEGIN { printf "%.2f", a / b }' || echo "-"; }
    [ -n "$lig" ] && echo "| LIGGGHTS 3.8 | 1 | $(mps "$lig") | 1.00 |"
    [ -n "$lmp" ] && echo "| LAMMPS gran/hooke/history (constant kn = kt = 2.0277e4 N/m) | 1 | $(mps "$lmp") | $(ratio "$lmp") |"
    echo "| dilatant | 1 | $(mps "$3") | $(ratio "$3") |"
    echo "| dilatant | 2 | $(mps "$4") | $(ratio "$4") |"
}
CPU=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
COMMIT=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
git -C "$ROOT" diff --quiet HEAD -- engine kernels scenarios bench 2>/dev/null || COMMIT="$COMMIT (with uncommitted changes)"
TABLE=$WORK/table.md
{
    echo "# dilatant vs LIGGGHTS 3.8: sheared bed, $ATOMS particles"
    echo
    echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "- machine: $CPU, nproc $(nproc); load average before the runs $LOAD0, after $LOAD1;" \
         "other processes used about $OTHERS % of all cores' time during the runs"
    echo "- dilatant: commit $COMMIT, SIMD $SIMD, Release; BM_FullStep/7400 (2000 steps per run), median of $REPEAT"
    echo "- LIGGGHTS: $LIG_VERSION; LAMMPS: $LMP_VERSION; $STEPS steps per run, median of $REPEAT, 1 process"
    echo "- the codes took turns in each of the $REPEAT rounds; all from the same state"
    echo "- state: dilatant-export-bed data file; hooke/history, Table 1 material, dt 1e-6 s, skin 1e-4 m, top wall particles at 1 m/s, no gravity"
    echo
    echo "| code | threads | particle-steps/s | ratio to LIGGGHTS |"
    echo "|---|---:|---:|---:|"
    rows "$LIG_RATE" "$LMP_RATE" "$DIL1" "$DIL2"
    echo
    echo "dilatant 2 threads / 1 thread: $(awk -v a="$DIL2" -v b="$DIL1" 'BEGIN { printf "%.2f", a / b }')" \
         "(issue 2 asks >= 1.8; and >= 5 for dilatant 1 thread / LIGGGHTS)."
    echo "Contacts per particle (dilatant, after the run): $CONTACTS; steps per neighbour rebuild: dilatant $REBUILD," \
         "LIGGGHTS $(awk -v s="$STEPS" -v b="${LIG_BUILDS:-0}" 'BEGIN { if (b > 0) printf "%.3g", s / b; else print "-" }')."
    echo
    echo "The fastest of the $REPEAT runs of each code, the runs least disturbed by other load on the machine"
    echo "(the same statistic for every code):"
    echo
    echo "| code | threads | best particle-steps/s | ratio to LIGGGHTS's best |"
    echo "|---|---:|---:|---:|"
    rows "$LIG_BEST" "$LMP_BEST" "$DIL1_BEST" "$DIL2_BEST"
    echo
    echo "Best 2 threads / best 1 thread: $(awk -v a="$DIL2_BEST" -v b="$DIL1_BEST" 'BEGIN { printf "%.2f", a / b }')."
    echo
    if [ "$SIZES" = yes ]; then
        echo
        echo "## dilatant full step against bed size (BM_FullStep, same density, tiled 7400 bed)"
        echo
        "$PYTHON" - "$WORK/sizes.json" <<'EOF'
import json, sys
doc = json.load(open(sys.argv[1]))
print("| particles | threads | steps timed | particle-steps/s | contacts/particle | bytes/particle |")
print("|---:|---:|---:|---:|---:|---:|")
for b in doc["benchmarks"]:
    threads = b["run_name"].split("threads:")[1].split("/")[0]
    steps = b["iterations"] * b["steps_per_second"] * b["real_time"] / {"ms": 1e3, "s": 1, "us": 1e6}[b["time_unit"]]
    print("| %d | %s | %.0f | %.2f M | %.2f | %.0f |" % (b["particles"], threads, steps,
          b["particle_steps_per_second"] / 1e6, b["contacts_per_particle"], b["bytes_per_particle"]))
EOF
    fi
    echo
    echo "Reproduce: \`bench/compare_liggghts.sh$([ "$SIZES" = yes ] && echo " --sizes")\` (see bench/README.md)."
} > "$TABLE"
cat "$TABLE"

if [ "$SAVE" = yes ]; then
    if [ -z "$OUT" ]; then
        mkdir -p "$HERE/results"
        OUT=$HERE/results/$(date -u +%F)-${MACHINE:-$(hostname -s)-$(nproc)cpu}.md
    fi
    cp "$TABLE" "$OUT"
    log "saved $OUT"
fi
