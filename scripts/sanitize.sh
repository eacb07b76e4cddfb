#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer in its
# own build directory and runs it under ctest. Any memory error, leak or undefined
# behaviour ends the test that hit it with a report and a stack trace.
#
#   scripts/sanitize.sh                    # the whole suite (slow tests included)
#   scripts/sanitize.sh --quick            # without the tests labelled "slow"
#   scripts/sanitize.sh -R scenario_tests  # only the tests matching a regex
#
# Not part of scripts/test.sh: instrumented code runs 3-10 times slower, so the whole
# suite takes well over CI's 30 minutes on 2 cores. Run it before a release and after
# changes to the readers, the checkpoint code or the engine's memory layout.
# Options:
#   --build-dir DIR   build directory (default build-asan/ in the source tree)
#   --compiler gcc|clang   g++ (default) or clang++-14
#   --quick           exclude the tests labelled "slow" (ctest -LE slow)
#   -R REGEX / -E REGEX / -L LABEL   passed to ctest
#   --jobs N          build and test jobs (default: the number of cores)
#   --timeout S       per-test time limit in seconds (default 3600)
#   --no-build        run ctest on an existing build
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build-asan"
compiler=gcc
jobs=$(nproc)
timeout=3600
do_build=1
ctest_filter=()
usage() { sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//' >&2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build=$2; shift 2 ;;
    --compiler) compiler=$2; shift 2 ;;
    --quick) ctest_filter+=(-LE slow); shift ;;
    -R | -E | -L | -LE) ctest_filter+=("$1" "$2"); shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --timeout) timeout=$2; shift 2 ;;
    --no-build) do_build=0; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "sanitize.sh: unknown option '$1'" >&2; usage; exit 2 ;;
  esac
done
case "$compiler" in
  gcc) cc=gcc; cxx=g++ ;;
  clang) cc=clang-14; cxx=clang++-14 ;;
  *) echo "sanitize.sh: --compiler '$compiler' is not one of gcc, clang" >&2; exit 2 ;;
esac
if ! [[ "$timeout" =~ ^[1-9][0-9]*$ ]]; then
  echo "sanitize.sh: --timeout '$timeout' is not a whole number of seconds" >&2; exit 2
fi
command -v "$cxx" > /dev/null || { echo "sanitize.sh: $cxx not found" >&2; exit 1; }

if [[ $do_build == 1 ]]; then
  mkdir -p "$build"
  sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  # -O1 -g: fast enough for the suite, with line numbers in the reports. The test
  # timeouts set in the CMake files are scaled by 20 (the sanitizers' slow-down plus a
  # shared machine); --timeout covers the tests that set none.
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$cc" \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" -DCMAKE_C_FLAGS="$sanitize" \
    -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DDILATANT_BUILD_TESTS=ON -DDILATANT_BUILD_BENCH=OFF -DDILATANT_TEST_TIMEOUT_SCALE=20 \
    > "$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
  cmake --build "$build" -j "$jobs"
fi

# halt_on_error + print_stacktrace: the first finding stops the process with its
# whole stack; abort_on_error=0 keeps the exit code (not a core dump) for ctest.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:print_summary=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:print_summary=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
if [[ -f "$here/scripts/lsan.supp" ]]; then
  export LSAN_OPTIONS="suppressions=$here/scripts/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
fi
# The packaging test builds a consumer project against the installed (instrumented)
# libraries: CMake takes its compiler and flags from these on its first configure.
export CC="$cc" CXX="$cxx" CFLAGS="-fsanitize=address,undefined" CXXFLAGS="-fsanitize=address,undefined" \
  LDFLAGS="-fsanitize=address,undefined"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout "$timeout" "${ctest_filter[@]}"
