#!/usr/bin/env bash
# Writes the seeds of fuzz_checkpoint from a real run: a 20-particle periodic box of
# 4 mm (the simulation fuzz_checkpoint.cpp loads into), its engine checkpoint without
# the 8-byte checksum behind a 0 byte, its run state without the checksum line
# behind a 1 byte. Run again when the checkpoint format changes (its version).
#   fuzz/make_checkpoint_seeds.sh build/scenarios/dilatant-box
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
box=${1:?path to dilatant-box}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$box" --out "$tmp/run" --quiet --steps 200 --set particles.count=20 --set 'box.hi=[0.004,0.004,0.004]' \
  --set 'box.periodic=[true,true,true]' --set 'box.gravity=[0,0,0]' --set box.export=
out="$here/corpus/fuzz_checkpoint"
mkdir -p "$out"
engine=$(ls "$tmp"/run/checkpoint-*.engine)
{ printf '\0'; head -c -8 "$engine"; } > "$out/engine"
{ printf '\1'; grep -v '^# checksum ' "${engine%.engine}.state"; } > "$out/state"
ls -l "$out"
