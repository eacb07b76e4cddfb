#!/bin/sh
# Time LIGGGHTS 3.8 on a sheared-bed data file and print particle-steps per second.
#   sh run.sh DATA [STEPS=10000] [VW=1.0]
# Parses LIGGGHTS's "Loop time of X on P procs for N steps with M atoms" line.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
DATA=$1; STEPS=${2:-10000}; VW=${3:-1.0}
${LIGGGHTS:-liggghts} -in "$HERE/sheared_bed.in" -var data "$DATA" -var steps "$STEPS" -var vw "$VW" -log none |
    awk '/^Loop time of/ { t = $4; p = $6; n = $9; m = $12;
                           printf "liggghts: %d atoms, %d steps, %d procs, loop %.4f s, %.4g particle-steps/s\n", m, n, p, t, n * m / t }
         /^Neighbor list builds/ { print "liggghts: " $0 }'
