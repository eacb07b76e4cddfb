#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang-14 and ASan+UBSan in their own
# build directory and runs each for a bounded time on a copy of the committed seed
# corpus (fuzz/corpus/<target>/). Exits non-zero on a crash, a sanitizer report or
# an unexpected exception, or an input that takes over 60 s (a hang: the limit is
# generous because CI machines are shared); the input is in <build>/artifacts/.
#
#   scripts/fuzz.sh              # 30 s per target (CI: about 2 minutes of fuzzing)
#   FUZZ_SECONDS=600 scripts/fuzz.sh   # the longer run (docs/fuzzing.md)
#
# Skipped (exit 0, with a note) when clang++-14 is not installed.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${DILATANT_FUZZ_BUILD_DIR:-"$here/build-fuzz"}
seconds=${FUZZ_SECONDS:-30}
targets=(fuzz_config fuzz_dump fuzz_data_file fuzz_checkpoint fuzz_analysis_options)
if ! command -v clang++-14 > /dev/null; then
  echo "fuzz.sh: clang++-14 not found; fuzzing skipped" >&2
  exit 0
fi
mkdir -p "$build"
sanitize="-fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DDILATANT_BUILD_TESTS=OFF -DDILATANT_BUILD_BENCH=OFF \
  -DDILATANT_BUILD_FUZZERS=ON -DDILATANT_SIMD=scalar \
  -DCMAKE_C_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS="$sanitize" > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
mkdir -p "$build/artifacts"
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  cp -n "$here/fuzz/corpus/$t/"* "$corpus/" 2> /dev/null || true
  echo "fuzz.sh: $t for $seconds s"
  # -rss_limit_mb: an input that makes a reader allocate absurd memory is a failure too.
  if ! "$build/fuzz/$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=60 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" "$corpus" > "$build/$t.log" 2>&1; then
    tail -n 40 "$build/$t.log" >&2
    echo "fuzz.sh: $t failed; the input is in $build/artifacts/" >&2
    exit 1
  fi
  grep -E "^stat::(number_of_executed_units|peak_rss_mb)|^Done" "$build/$t.log" || true
done
echo "fuzz.sh: no crash in ${#targets[@]} targets x $seconds s"
