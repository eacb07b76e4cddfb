#!/usr/bin/env bash
# cmake --install into a fresh prefix, then: the executables answer --version, the
# analysis finds the installed plot script, the Python reader is there, and a project
# outside the tree builds and runs against find_package(dilatant).
#   install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }

for exe in dilatant-shear-cell dilatant-shear-cell-gravity dilatant-chute dilatant-hopper dilatant-box \
           dilatant-analyze dilatant-demo; do
  line=$("$prefix/bin/$exe" --version)
  [[ $line =~ ^$exe\ [0-9]+\.[0-9]+\.[0-9]+\ \(git\ .+\)$ ]] || { echo "$exe --version: '$line'"; exit 1; }
done
help=$("$prefix/bin/dilatant-analyze" --help)
grep -q -- "--plot-script TEXT=$prefix/share/dilatant/plot_profiles.py" <<< "$help" ||
  { echo "installed dilatant-analyze does not default to the installed plot script:"; echo "$help"; exit 1; }
for f in share/dilatant/plot_profiles.py share/dilatant/python/dilatant_frames.py \
         include/dilatant/engine/simulation.hpp include/dilatant/io/frame_reader.hpp \
         include/dilatant/analysis/pipeline.hpp lib/cmake/dilatant/dilatantConfig.cmake; do
  [ -f "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
if grep -rq "$source" "$prefix/lib/cmake/dilatant"; then
  echo "the installed package refers to the source tree:"; grep -rn "$source" "$prefix/lib/cmake/dilatant"; exit 1
fi

cmake -S "$source/tests/packaging/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE= > "$work.consumer.log" 2>&1 || { cat "$work.consumer.log"; exit 1; }
cmake --build "$work/consumer" >> "$work.consumer.log" 2>&1 || { cat "$work.consumer.log"; exit 1; }
# No optimisation (empty build type): the compile dominates this test, not the run.
"$work/consumer/two_particles"
echo "install test: ok"
