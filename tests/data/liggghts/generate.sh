#!/bin/sh
# Regenerate the LIGGGHTS golden data in this folder (not run in CI).
# Needs: liggghts 3.8.0 (Debian package `liggghts`), python3 (stdlib; numpy
# for analyse.py); for case hertz's 1-vs-2-rank check also mpirun (Debian's
# openmpi-bin; skipped without it).  Takes about a minute on one core.
#   sh generate.sh            # writes the dumps, reference.log and stats.txt here
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
# Debian's /usr/bin/python3 has numpy; the first python3 on PATH may not
if [ -x /usr/bin/python3 ]; then PY=${PYTHON:-/usr/bin/python3}; else PY=${PYTHON:-python3}; fi
LIGGGHTS=${LIGGGHTS:-liggghts}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W"

$LIGGGHTS -in /dev/null 2>&1 | head -1 > version.txt || true
$PY "$HERE/make_initial.py" lattice.data
$LIGGGHTS -in "$HERE/settle.in" -log settle.log > /dev/null

reference() {   # $1 = settle dump, $2 = destination folder, $3 = keep step0.dump (yes/no),
                # $4 = input script (default reference.in), $5 = copy the initial dump (default yes)
    SCRIPT=${4:-$HERE/reference.in}
    mkdir -p "$2"
    if [ "${5:-yes}" = yes ]; then cp "$1" "$2/initial.dump"; fi
    $PY "$HERE/dump2data.py" "$1" "$W/initial.data"
    rm -rf "$W/run1" "$W/run2" "$W/trace"
    for run in run1 run2; do
        mkdir -p "$W/$run"
        $LIGGGHTS -in "$SCRIPT" -var data "$W/initial.data" -var out "$W/$run" \
            -log "$W/$run/log" > /dev/null
    done
    cmp "$W/run1/ref.500.dump" "$W/run2/ref.500.dump"   # reproducible bit for bit
    cmp "$W/run1/ref.0.dump" "$W/run2/ref.0.dump"
    # the state read back must equal the dumped one exactly (first 13 columns)
    tail -n +10 "$1" | cut -d' ' -f1-13 > a.txt
    tail -n +10 "$W/run1/ref.0.dump" | cut -d' ' -f1-13 > b.txt
    cmp a.txt b.txt
    # per-step trace (extra dump only, same physics) for the rebuild analysis
    mkdir -p "$W/trace"
    sed 's|^run  *500|dump tr all custom 1 ${out}/trace.dump id x y z\ndump_modify tr sort id format "%d %.17g %.17g %.17g"\nrun 500|' \
        "$SCRIPT" > trace.in
    $LIGGGHTS -in trace.in -var data "$W/initial.data" -var out "$W/trace" -log none > /dev/null
    cmp "$W/run1/ref.500.dump" "$W/trace/ref.500.dump"
    if [ "$3" = yes ]; then cp "$W/run1/ref.0.dump" "$2/step0.dump"; fi
    cp "$W/run1/ref.500.dump" "$2/final.dump"
    # trimmed log: header, thermo and the run summary
    grep -v -E '^(Histogram|Nlocal|Nghost|Neighs|Memory|Setting up run)' "$W/run1/log" | grep -v '^ *$' |
        sed -e "s|$W/||g" -e 's/, finish time .*//' > "$2/reference.log"
    {
        cat version.txt
        if [ "${5:-yes}" = yes ]; then
            (cd "$2" && $PY "$HERE/analyse.py" initial.dump "$W/trace/trace.dump")
        else
            (cd "$(dirname "$1")" && $PY "$HERE/analyse.py" "$(basename "$1")" "$W/trace/trace.dump")
        fi
        grep -E '^(Neighbor list builds|Dangerous builds)' "$W/run1/log"
    } > "$2/stats.txt"
    cat "$2/stats.txt"
}

reference initial.dump "$HERE" yes                # case "agreement"
reference initial_static.dump "$HERE/onset" no    # case "onset" (kept small: no step0.dump)

# Case onset, the state at step 380 (before its one neighbour rebuild, at step 384):
# the same run with one extra dump, which only traces (see the cmp above).
$PY "$HERE/dump2data.py" initial_static.dump "$W/onset.data"
sed 's|^run  *500|dump s380 all custom 380 ${out}/s.*.dump id radius x y z vx vy vz fx fy fz\ndump_modify s380 sort id format "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g"\nrun 500|' \
    "$HERE/reference.in" > step380.in
mkdir -p "$W/s380"
$LIGGGHTS -in step380.in -var data "$W/onset.data" -var out "$W/s380" -log none > /dev/null
cmp "$W/s380/ref.500.dump" "$HERE/onset/final.dump"
cp "$W/s380/s.380.dump" "$HERE/onset/step380.dump"

# Case hertz: the onset state run with model hertz and its default tangential damping
# (hertz/reference.in); its initial state is onset/initial.dump, not copied again.
reference "$HERE/onset/initial.dump" "$HERE/hertz" no "$HERE/hertz/reference.in" no
# LIGGGHTS against itself: the same run on 2 ranks (split in x, then in y); the
# largest position difference at step 500 is what "round-off" means for this case.
if command -v mpirun > /dev/null 2>&1; then
    for grid in "2 1 1" "1 2 1"; do
        sed "s/^processors .*/processors      $grid/" "$HERE/hertz/reference.in" > np2.in
        rm -rf "$W/np2" && mkdir -p "$W/np2"
        mpirun --allow-run-as-root --oversubscribe -np 2 $LIGGGHTS -in np2.in -var data "$W/initial.data" \
            -var out "$W/np2" -log none > /dev/null 2>&1
        echo "2 ranks ($grid) against 1: $($PY "$HERE/compare_dumps.py" "$HERE/hertz/final.dump" "$W/np2/ref.500.dump")" \
            >> "$HERE/hertz/stats.txt"
    done
    cat "$HERE/hertz/stats.txt"
fi
