#!/usr/bin/env bash
# Speed of dilatant against LIGGGHTS 3.8 on two real workloads of issue 12, side by
# side in one run from the same state, the codes taking turns in every round:
#   box     the planar-wall box: 7400 spheres settled (by LIGGGHTS when it is installed)
#           on a fixed plane, a second plane on the bed sliding at 1 m/s, gravity
#           (bench/liggghts/box_planar_walls.in against dilatant-box)
#   hopper  the study's hopper, 53,125 spheres discharging with recycling
#           (bench/liggghts/hopper.in against dilatant-hopper --set hopper.import_data=...)
# both hooke/history, Table 1 material, dt 1 us, skin 0.1 mm. Each round runs LIGGGHTS on
# 1 process and the dilatant executable on 1 and 2 threads (whole processes, timed from
# outside), then dilatant_bench BM_Scenario/<workload> (engine only, like LIGGGHTS's
# "Loop time"). Prints a markdown table (stdout); progress goes to stderr.
#
#   bench/compare_workloads.sh                # both workloads, 3 rounds
#   bench/compare_workloads.sh --save         # ... and write bench/results/<date>-<machine>-workloads-<commit>.md
#   options: --build-dir DIR (default build), --repeat R (rounds, default 3),
#            --box-steps N (default 5000), --hopper-steps N (default 1000),
#            --only box|hopper, --geometries (also BM_Scenario for every workload and
#            the wall-free beds BM_FullStep/7400 and /51800, once), --save, --out FILE,
#            --liggghts-ranks 2 (also LIGGGHTS on 2 MPI processes, mpirun, split along x:
#            the fair partner of dilatant's 2 threads), --pin-cpu N|none (default 0:
#            every 1-process and 1-thread run on CPU N, so that both codes get the same
#            core; each round also times one core after the other, see below)
#   environment: LIGGGHTS (default liggghts), PYTHON (default python3), MACHINE (label for --save)
#
# The cores of a shared VM need not run at one speed (one has been seen at 0.66 of the
# other for minutes): each round runs BM_Scenario/box_planar on 1 thread, one copy pinned
# to each CPU, all at once, and the table gives the 2-thread ceiling these rates allow,
# (sum of the cores' rates) / (the pinned core's rate alone), and the time a cache line takes
# from one CPU to the other (dilatant-core-latency), which every line one thread
# writes and the other reads pays.
#
# Preparing the states (once, cached in <build>/bench-cache): the box bed is settled by
# bench/liggghts/settle_box.sh (LIGGGHTS, a few minutes) when LIGGGHTS is installed;
# the hopper by `dilatant-bench-workload prepare hopper` (20-40 minutes on 2 cores).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
BUILD=$ROOT/build
REPEAT=3
BOX_STEPS=5000
HOPPER_STEPS=1000
ONLY=
GEOMETRIES=no
SAVE=no
OUT=
LIG_RANKS=1
PIN_CPU=0
while [ $# -gt 0 ]; do
    case $1 in
        --build-dir) BUILD=$2; shift 2 ;;
        --repeat) REPEAT=$2; shift 2 ;;
        --box-steps) BOX_STEPS=$2; shift 2 ;;
        --hopper-steps) HOPPER_STEPS=$2; shift 2 ;;
        --only) ONLY=$2; shift 2 ;;
        --geometries) GEOMETRIES=yes; shift ;;
        --save) SAVE=yes; shift ;;
        --out) OUT=$2; SAVE=yes; shift 2 ;;
        --liggghts-ranks) LIG_RANKS=$2; shift 2 ;;
        --pin-cpu) PIN_CPU=$2; shift 2 ;;
        -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
        *) echo "compare_workloads.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    esac
done
case $BUILD in /*) ;; *) BUILD=$ROOT/$BUILD ;; esac
case $ONLY in ""|box|hopper) ;; *) echo "compare_workloads.sh: --only box or hopper" >&2; exit 2 ;; esac
case $LIG_RANKS in 1|2) ;; *) echo "compare_workloads.sh: --liggghts-ranks 1 or 2 (got '$LIG_RANKS')" >&2; exit 2 ;; esac
LIGGGHTS=${LIGGGHTS:-liggghts}
PIN=()
if [ "$PIN_CPU" != none ]; then
    case $PIN_CPU in ''|*[!0-9]*) echo "compare_workloads.sh: --pin-cpu a CPU number or none (got '$PIN_CPU')" >&2; exit 2 ;; esac
    if [ "$PIN_CPU" -ge "$(nproc)" ]; then
        echo "compare_workloads.sh: --pin-cpu $PIN_CPU: this machine has CPUs 0 to $(( $(nproc) - 1 ))" >&2; exit 2
    fi
    if command -v taskset > /dev/null; then PIN=(taskset -c "$PIN_CPU")
    else echo "compare_workloads: no taskset (util-linux): 1-thread runs not pinned" >&2; PIN_CPU=none; fi
fi
PYTHON=${PYTHON:-python3}
log() { echo "compare_workloads: $*" >&2; }
WORKLOADS=${ONLY:-box hopper}

# ---- build ------------------------------------------------------------------
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
    log "configuring $BUILD (Release)"
    cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >&2
fi
log "building dilatant_bench, dilatant-bench-workload, dilatant-box, dilatant-hopper in $BUILD"
cmake --build "$BUILD" -j"$(nproc)" --target dilatant_bench dilatant-bench-workload dilatant-box dilatant-hopper dilatant-core-latency >&2
BENCH=$BUILD/bench/dilatant_bench
TOOL=$BUILD/bench/dilatant-bench-workload
SIMD_OPTION=$(sed -n 's/^DILATANT_SIMD:[A-Z]*=//p' "$BUILD/CMakeCache.txt" | head -1)
HAVE_LIG=no
command -v "$LIGGGHTS" > /dev/null && HAVE_LIG=yes || log "no '$LIGGGHTS' on PATH (apt-get install liggghts): dilatant only"

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

# ---- the shared states --------------------------------------------------------
CACHE=${DILATANT_BENCH_CACHE_DIR:-$BUILD/bench-cache}
for w in $WORKLOADS; do
    case $w in
        box)
            if [ "$HAVE_LIG" = yes ] && [ ! -f "$CACHE/box_planar_7400_liggghts.dump" ]; then
                log "settling the box bed in LIGGGHTS (once; a few minutes)"
                sh "$HERE/liggghts/settle_box.sh" "$BUILD"
            fi
            "$TOOL" export box_planar "$WORK/box.data" > "$WORK/box.info"
            cat "$WORK/box.info" >&2 ;;
        hopper)
            [ -f "$CACHE/hopper.dump" ] || log "preparing the hopper's state (once; 20-40 minutes on 2 cores)"
            "$TOOL" export hopper "$WORK/hopper.data" --stl "$WORK/hopper.stl" > "$WORK/hopper.info"
            cat "$WORK/hopper.info" >&2 ;;
    esac
done
BOX_ORIGIN=$(awk '/^workload box_planar/ { sub(/,$/, "", $5); print $5 }' "$WORK/box.info" 2>/dev/null || true)

LOAD0=$(cut -d' ' -f1-3 /proc/loadavg)
if awk -v l="${LOAD0%% *}" 'BEGIN { exit !(l > 0.5) }'; then
    log "warning: load average $LOAD0 before the runs: other work on this machine will distort the numbers"
fi
machine_busy() { awk -v hz="$(getconf CLK_TCK)" '/^cpu / { printf "%.2f", ($2 + $3 + $4 + $7 + $8 + $9) / hz }' /proc/stat; }
own_cpu() { awk 'NR == 2 { gsub(/[ms]/, " "); print $1 * 60 + $2 + $3 * 60 + $4 }' "$1"; }
times > "$WORK/times.0"; BUSY0=$(machine_busy) WALL0=$(date +%s.%N)

now() { date +%s.%N; }
# Whole-process rate: particles x steps / wall seconds. $1 particles, $2 steps, $3 start, $4 end.
rate_of() { awk -v n="$1" -v s="$2" -v a="$3" -v b="$4" 'BEGIN { printf "%.6g\n", n * s / (b - a) }'; }
atoms_of() { awk '/ atoms$/ { print $1; exit }' "$1"; }

run_liggghts() {  # $1 workload, $2 round, $3 MPI processes; appends "whole loop" rates
    local w=$1 r=$2 np=${3:-1} steps input extra
    if [ "$w" = box ]; then steps=$BOX_STEPS input=$HERE/liggghts/box_planar_walls.in extra=
    else steps=$HOPPER_STEPS input=$HERE/liggghts/hopper.in extra="-var stl $WORK/hopper.stl"; fi
    local tag=lig launch=("${PIN[@]}")
    if [ "$np" -gt 1 ]; then
        tag=lig$np launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
    fi
    local t0 t1
    t0=$(now)
    # shellcheck disable=SC2086
    (cd "$WORK" && "${launch[@]}" "$LIGGGHTS" -in "$input" -var data "$WORK/$w.data" -var steps "$steps" -var px "$np" \
        $extra -log none > "$WORK/$tag.$w.$r.out" 2>&1) ||
        { log "LIGGGHTS $w ($np processes) failed:"; tail -20 "$WORK/$tag.$w.$r.out" >&2; return 1; }
    t1=$(now)
    local loop
    loop=$(awk '/^Loop time of/ { printf "%.6g", $9 * $12 / $4 }' "$WORK/$tag.$w.$r.out")
    echo "$(rate_of "$(atoms_of "$WORK/$w.data")" "$steps" "$t0" "$t1") $loop" >> "$WORK/$tag.$w.rates"
    log "round $r: $w: LIGGGHTS $np proc: whole process $(tail -1 "$WORK/$tag.$w.rates" | cut -d' ' -f1), loop $loop particle-steps/s"
}

run_dilatant() {  # $1 workload, $2 threads, $3 round
    local w=$1 t=$2 r=$3 steps
    local out=$WORK/dil.$w.$t
    local t0 t1 launch=()
    [ "$t" -eq 1 ] && launch=("${PIN[@]}")
    t0=$(now)
    if [ "$w" = box ]; then
        steps=$BOX_STEPS
        read -r ZLO ZHI < <(awk '/ zlo zhi$/ { print $1, $2 }' "$WORK/box.data")
        "${launch[@]}" "$BUILD/scenarios/dilatant-box" --out "$out" --overwrite --quiet --threads "$t" --steps "$steps" \
            --set box.import_data="$WORK/box.data" --set 'box.periodic=[true,true,false]' \
            --set box.bounded_axis_walls=false \
            --set "box.walls=[{point=[0,0,$ZLO],normal=[0,0,1]},{point=[0,0,$ZHI],normal=[0,0,1],velocity=[1,0,0]}]" \
            --set 'box.gravity=[0,0,-9.81]' --set run.frame_every=1.0 --set contact.history=keep_until_rebuild --set box.export= \
            > "$WORK/dil.$w.$t.$r.out" 2>&1 || { log "dilatant-box failed:"; tail -20 "$WORK/dil.$w.$t.$r.out" >&2; return 1; }
    else
        steps=$HOPPER_STEPS
        "${launch[@]}" "$BUILD/scenarios/dilatant-hopper" --out "$out" --overwrite --quiet --threads "$t" --steps "$steps" \
            --set hopper.import_data="$WORK/hopper.data" --set run.frame_every=1.0 --set contact.history=keep_until_rebuild \
            > "$WORK/dil.$w.$t.$r.out" 2>&1 || { log "dilatant-hopper failed:"; tail -20 "$WORK/dil.$w.$t.$r.out" >&2; return 1; }
    fi
    t1=$(now)
    rate_of "$(atoms_of "$WORK/$w.data")" "$steps" "$t0" "$t1" >> "$WORK/dil.$w.$t.rates"
    log "round $r: $w: dilatant $t thread(s): whole process $(tail -1 "$WORK/dil.$w.$t.rates") particle-steps/s"
}

bench_name() { [ "$1" = box ] && echo box_planar || echo hopper; }

for r in $(seq "$REPEAT"); do
    for w in $WORKLOADS; do
        [ "$HAVE_LIG" = yes ] && run_liggghts "$w" "$r" 1
        [ "$HAVE_LIG" = yes ] && [ "$LIG_RANKS" -gt 1 ] && run_liggghts "$w" "$r" "$LIG_RANKS"
        run_dilatant "$w" 1 "$r"
        run_dilatant "$w" 2 "$r"
        log "round $r: $w: dilatant_bench BM_Scenario/$(bench_name "$w"), threads 1 and 2"
        for t in 1 2; do
            launch=()
            [ "$t" -eq 1 ] && launch=("${PIN[@]}")
            "${launch[@]}" "$BENCH" --benchmark_filter="^BM_Scenario/$(bench_name "$w")/threads:$t/" --benchmark_format=json \
                > "$WORK/bench.$w.$r.$t.json" 2> "$WORK/bench.$w.$r.err" || { cat "$WORK/bench.$w.$r.err" >&2; exit 1; }
        done
    done
    if command -v taskset > /dev/null; then
        # One copy per CPU, all at once: each core's rate while the others are busy too.
        pids=()
        for c in $(seq 0 $(( $(nproc) - 1 ))); do
            taskset -c "$c" "$BENCH" --benchmark_filter='^BM_Scenario/box_planar/threads:1/' --benchmark_format=json \
                > "$WORK/core.$c.$r.json" 2> "$WORK/core.$c.err" &
            pids+=($!)
        done
        for p in "${pids[@]}"; do wait "$p" || { cat "$WORK"/core.*.err >&2; exit 1; }; done
        if [ "$(nproc)" -gt 1 ]; then
            "$BUILD/bench/dilatant-core-latency" 0 1 > "$WORK/latency.$r.txt" || { log "dilatant-core-latency failed"; exit 1; }
            log "round $r: $(cat "$WORK/latency.$r.txt")"
        fi
        log "round $r: each core's own rate (box, 1 thread): $("$PYTHON" -c "
import glob, json, sys
print(' '.join('cpu%s %.2f M' % (p.split('.')[-3], json.load(open(p))['benchmarks'][0]['particle_steps_per_second'] / 1e6)
               for p in sorted(glob.glob('$WORK/core.*.$r.json'))))")"
    fi
done
if [ "$GEOMETRIES" = yes ]; then
    log "dilatant_bench: every workload and the wall-free beds (7400, 51800), threads 1 and 2"
    "$BENCH" --benchmark_filter='^BM_Scenario/|^BM_FullStep/(7400|51800)/' --benchmark_format=json \
        > "$WORK/geometries.json"
fi
LOAD1=$(cut -d' ' -f1-3 /proc/loadavg)
times > "$WORK/times.1"
OTHERS=$(awk -v b0="$BUSY0" -v b1="$(machine_busy)" -v o0="$(own_cpu "$WORK/times.0")" -v o1="$(own_cpu "$WORK/times.1")" -v w0="$WALL0" -v w1="$(date +%s.%N)" \
    -v n="$(nproc)" 'BEGIN { x = ((b1 - b0) - (o1 - o0)) / ((w1 - w0) * n); printf "%.0f", 100 * (x < 0 ? 0 : x) }')
log "other processes used about $OTHERS % of the machine's CPU time during the runs"

# ---- the tables -----------------------------------------------------------------
CPU=$(LC_ALL=C lscpu 2>/dev/null | sed -n 's/^Model name:[[:space:]]*//p' | head -1)
[ -n "$CPU" ] || CPU=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
COMMIT=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
git -C "$ROOT" diff --quiet HEAD -- engine kernels scenarios bench 2>/dev/null || COMMIT="$COMMIT (with uncommitted changes)"
LIG_VERSION="not installed"
if [ "$HAVE_LIG" = yes ]; then
    for f in "$WORK"/lig.*.1.out; do
        LIG_VERSION=$(sed -n 's/^LIGGGHTS (Version \(.*\), compiled.*/\1/p' "$f" | head -1); break
    done
fi
TABLE=$WORK/table.md
PIN_CPU=$PIN_CPU "$PYTHON" - "$WORK" "$WORKLOADS" "$HAVE_LIG" > "$WORK/body.md" <<'EOF'
import glob, json, os, statistics, sys
work, workloads, have_lig = sys.argv[1], sys.argv[2].split(), sys.argv[3] == "yes"
def rates(path, col=0):
    if not os.path.exists(path): return []
    return [float(l.split()[col]) for l in open(path) if l.strip() and len(l.split()) > col]
def bench(w, threads):
    name = {"box": "box_planar", "hopper": "hopper"}[w]
    out = []
    for p in sorted(glob.glob(f"{work}/bench.{w}.*.json")):
        for b in json.load(open(p))["benchmarks"]:
            if b["run_name"].startswith(f"BM_Scenario/{name}/threads:{threads}/"): out.append(b)
    return out
simd = "?"
for p in glob.glob(f"{work}/bench.*.json"):
    simd = json.load(open(p))["context"].get("simd_arch", "?"); break
print(f"SIMD_ARCH={simd}", file=sys.stderr)
M = lambda v: "%.2f M" % (v / 1e6) if v else "-"
R = lambda a, b: "%.2f" % (a / b) if a and b else "-"
title = {"box": "planar-wall box", "hopper": "hopper"}
for stat, f in (("median", statistics.median), ("fastest run", max)):
    print(f"### {stat} of each code's runs (particle-steps/s)\n")
    print("| workload | particles | code | threads | whole process | ratio to LIGGGHTS | engine only | ratio to LIGGGHTS's loop |")
    print("|---|---:|---|---:|---:|---:|---:|---:|")
    for w in workloads:
        n = next((int(l.split()[0]) for l in open(f"{work}/{w}.data") if l.strip().endswith(" atoms")), 0)
        lw, ll = rates(f"{work}/lig.{w}.rates", 0), rates(f"{work}/lig.{w}.rates", 1)
        lw_s, ll_s = (f(lw) if lw else None), (f(ll) if ll else None)
        if have_lig:
            print(f"| {title[w]} | {n} | LIGGGHTS 3.8 | 1 | {M(lw_s)} | 1.00 | {M(ll_s)} (loop time) | 1.00 |")
        d = {}
        for t in (1, 2):
            dw = rates(f"{work}/dil.{w}.{t}.rates")
            be = [b["particle_steps_per_second"] for b in bench(w, t)]
            d[t] = (f(dw) if dw else None, f(be) if be else None)
            print(f"| {title[w]} | {n} | dilatant | {t} | {M(d[t][0])} | {R(d[t][0], lw_s)} | {M(d[t][1])} (BM_Scenario) | {R(d[t][1], ll_s)} |")
        print(f"| {title[w]} | | dilatant 2 threads / 1 thread | | | {R(d[2][0], d[1][0])} | | {R(d[2][1], d[1][1])} |")
        mw, ml = rates(f"{work}/lig2.{w}.rates", 0), rates(f"{work}/lig2.{w}.rates", 1)
        if mw:
            mw_s, ml_s = f(mw), f(ml)
            print(f"| {title[w]} | {n} | LIGGGHTS 3.8, 2 MPI processes | 2 | {M(mw_s)} | {R(mw_s, lw_s)} | {M(ml_s)} (loop time) | {R(ml_s, ll_s)} |")
            print(f"| {title[w]} | | dilatant 2 threads / LIGGGHTS 2 processes | | | {R(d[2][0], mw_s)} | | {R(d[2][1], ml_s)} |")
    print()
print("Engine-only details (dilatant_bench, 1 thread, last round): ", end="")
parts = []
for w in workloads:
    b = bench(w, 1)
    if b:
        b = b[-1]
        parts.append("%s: %.2f contacts/particle, %.3f wall contacts/particle, %.0f bytes/particle, %.3g rebuilds per 1000 steps, %s" % (
            title[w], b["contacts_per_particle"], b["wall_contacts_per_particle"], b["bytes_per_particle"], b["rebuilds_per_1000_steps"], b.get("label", "")))
print("; ".join(parts) + ".")
print()
cores = {}
for p in glob.glob(f"{work}/core.*.json"):
    cores.setdefault(int(p.split(".")[-3]), []).append(json.load(open(p))["benchmarks"][0]["particle_steps_per_second"])
if cores:
    pin = os.environ.get("PIN_CPU", "none")
    med = {c: statistics.median(v) for c, v in sorted(cores.items())}
    print("Each core's own rate (BM_Scenario/box_planar, 1 thread, one copy pinned to each CPU, all at once; median of the rounds): " +
          ", ".join("CPU %d %.2f M" % (c, v / 1e6) for c, v in med.items()) + ".", end="")
    lat = [float(l.split(",")[1].split()[0]) for p in glob.glob(f"{work}/latency.*.txt") for l in open(p) if "one way" in l]
    if lat:
        print(" A cache line takes %.0f ns from CPU 0 to CPU 1 (dilatant-core-latency, median of the rounds)." % statistics.median(lat), end="")
    alone = None
    if "box" in workloads and bench("box", 1): alone = statistics.median(b["particle_steps_per_second"] for b in bench("box", 1))
    if pin.isdigit():
        print(" The 1-process and 1-thread runs ran on CPU %s." % pin, end="")
        if alone:
            print(" The 2-thread ceiling these rates allow: %.2f ((sum of the cores' rates) / BM_Scenario/box_planar/threads:1"
                  " alone on CPU %s, %.2f M)." % (sum(med.values()) / alone, pin, alone / 1e6), end="")
        print()
    else:
        print(" The 1-process and 1-thread runs were not pinned.")
    print()
    # Per round: the latency beside the box's 2/1 ratio (the host may move the vCPUs
    # between rounds, and the ratio follows the latency).
    per_round = []
    for p in sorted(glob.glob(f"{work}/latency.*.txt"), key=lambda p: int(p.split(".")[-2])):
        r = p.split(".")[-2]
        one = [b["particle_steps_per_second"] for q in glob.glob(f"{work}/bench.box.{r}.1.json") for b in json.load(open(q))["benchmarks"]]
        two = [b["particle_steps_per_second"] for q in glob.glob(f"{work}/bench.box.{r}.2.json") for b in json.load(open(q))["benchmarks"]]
        ns = [float(l.split(",")[1].split()[0]) for l in open(p) if "one way" in l]
        if one and two and ns:
            per_round.append("round %s: %.0f ns, %.2f" % (r, ns[0], two[0] / one[0]))
    if per_round:
        print("Per round, the line's one-way latency and the box's engine-only 2/1 thread ratio: " + "; ".join(per_round) + ".")
        print()
for w in workloads:
    for r in sorted(glob.glob(f"{work}/lig.{w}.*.out"))[:1]:
        builds = [l.split()[-1] for l in open(r) if l.startswith("Neighbor list builds")]
        if builds: print(f"LIGGGHTS {title[w]}: {builds[0]} neighbour list builds in its run.")
print()
EOF
SIMD_ARCH=$(sed -n 's/^SIMD_ARCH=//p' "$WORK/body.md" 2>/dev/null || true)
{
    echo "# dilatant vs LIGGGHTS 3.8: real workloads (planar-wall box, hopper)"
    echo
    echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "- machine: $CPU, nproc $(nproc); load average before the runs $LOAD0, after $LOAD1;" \
         "other processes used about $OTHERS % of all cores' time during the runs"
    echo "- dilatant: commit $COMMIT, Release, DILATANT_SIMD=${SIMD_OPTION:-?} (kernels built for $(python3 -c "
import glob, json
for p in glob.glob('$WORK/bench.*.json'):
    print(json.load(open(p))['context'].get('simd_arch', '?')); break" 2>/dev/null || echo '?'))"
    echo "- LIGGGHTS: $LIG_VERSION, 1 process$([ "$LIG_RANKS" -gt 1 ] && echo " and $LIG_RANKS MPI processes (mpirun, processors $LIG_RANKS 1 1)"); $REPEAT rounds, in each: LIGGGHTS, dilatant 1 thread, dilatant 2 threads (executables), then dilatant_bench"
    if [ "$PIN_CPU" != none ]; then echo "- LIGGGHTS on 1 process and dilatant on 1 thread (executables and dilatant_bench) pinned to CPU $PIN_CPU (taskset); then, each round, each CPU's own rate"
    else echo "- nothing pinned: the 1-process and 1-thread runs ran where the kernel put them"; fi
    case " $WORKLOADS " in *" box "*)
        echo "- planar-wall box: $BOX_STEPS steps per run, state ${BOX_ORIGIN:-?}-settled (7400 spheres, bottom plane fixed, top plane on the bed sliding at 1 m/s in x, gravity 9.81)" ;; esac
    case " $WORKLOADS " in *" hopper "*)
        echo "- hopper: $HOPPER_STEPS steps per run from the cached state after filling and 0.1 s of discharge (53,125 spheres, gravity 9.81, recycling)" ;; esac
    echo "- both: hooke/history, Table 1 material (Y 1e9 Pa, nu 0.5, e 0.1, mu 0.4, v_char 1 m/s), no tangential damping, dt 1e-6 s, skin 1e-4 m, neighbour check every step"
    echo "- whole process: wall time of the executable (read the data file, set up, run, write its outputs) for the run's particle-steps;" \
         "engine only: LIGGGHTS's \"Loop time\", dilatant_bench BM_Scenario (10 x 200 steps box, 10 x 50 hopper, from the same state)"
    echo
    cat "$WORK/body.md"
    if [ "$GEOMETRIES" = yes ]; then
        echo "## Every workload against the wall-free bed (dilatant_bench, one run)"
        echo
        "$PYTHON" - "$WORK/geometries.json" <<'EOF'
import json, sys
doc = json.load(open(sys.argv[1]))
ref = {}
rows = []
for b in doc["benchmarks"]:
    parts = b["run_name"].split("/")
    threads = int(b["run_name"].split("threads:")[1].split("/")[0])
    if parts[0] == "BM_FullStep": ref[(int(b["particles"]), threads)] = b["particle_steps_per_second"]
    else: rows.append((parts[1], threads, b))
print("| workload | threads | particles | particle-steps/s | / wall-free bed | contacts/particle | wall contacts/particle | bytes/particle |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for name, t, b in rows:
    n = int(b["particles"]); r = ref.get((7400 if n == 7400 else 51800, t))
    print("| %s | %d | %d | %.2f M | %s | %.2f | %.3f | %.0f |" % (name, t, n, b["particle_steps_per_second"] / 1e6,
          "%.2f" % (b["particle_steps_per_second"] / r) if r else "-", b["contacts_per_particle"], b["wall_contacts_per_particle"], b["bytes_per_particle"]))
for (n, t), v in sorted(ref.items()):
    print("| wall-free bed (BM_FullStep/%d) | %d | %d | %.2f M | 1.00 | | | |" % (n, t, n, v / 1e6))
print()
print("The wall-free beds are the tiled sheared bed of BM_FullStep (particle walls, no gravity); the hopper is compared with 51,800 (7 x 1 tiles).")
EOF
        echo
    fi
    echo "Reproduce: \`bench/compare_workloads.sh --repeat $REPEAT --box-steps $BOX_STEPS --hopper-steps $HOPPER_STEPS$([ "$LIG_RANKS" -gt 1 ] && echo " --liggghts-ranks $LIG_RANKS")$([ "$GEOMETRIES" = yes ] && echo " --geometries")$([ "$PIN_CPU" != 0 ] && echo " --pin-cpu $PIN_CPU")\` (bench/README.md)."
} > "$TABLE"
cat "$TABLE"

if [ "$SAVE" = yes ]; then
    if [ -z "$OUT" ]; then
        mkdir -p "$HERE/results"
        OUT=$HERE/results/$(date -u +%F)-${MACHINE:-$(hostname -s)-$(nproc)cpu}-workloads-${COMMIT%% *}.md
    fi
    cp "$TABLE" "$OUT"
    log "saved $OUT"
fi
