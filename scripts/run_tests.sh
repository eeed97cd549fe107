#!/usr/bin/env bash
# Builds mixquad and runs the whole test suite with CTest (which replays the committed fuzz
# corpus too). Then, in the clang build with AddressSanitizer + UndefinedBehaviorSanitizer
# (build-fuzz/): fuzzes each libFuzzer target briefly (MIXQUAD_FUZZ_SECONDS per target, default
# 15) and runs the GoogleTest suite but its guarantee matrix. MIXQUAD_FUZZ_SECONDS=0 skips both.
#   scripts/run_tests.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
"$here/scripts/install_deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIXQUAD_BUILD_BENCHMARKS=ON
cmake --build "$build" -j2
# Two tests at a time on two cores, each on one thread: OpenMP's idle threads spin, and with
# two threads a test CTest took 686 s against 508 s before the stages ran in parallel.
# cli_thread_determinism sets its own thread counts.
OMP_NUM_THREADS=1 ctest --test-dir "$build" --output-on-failure -j2
fuzz_seconds=${MIXQUAD_FUZZ_SECONDS:-15}
case $fuzz_seconds in
  '' | *[!0-9]*) echo "run_tests: MIXQUAD_FUZZ_SECONDS must be a whole number of seconds" >&2; exit 2 ;;
  0) exit 0 ;;
esac
"$here/scripts/fuzz.sh" "$fuzz_seconds"
# The library is built there already: only the tests compile.
cmake -S "$here" -B "$here/build-fuzz" -DMIXQUAD_BUILD_TESTS=ON >/dev/null
cmake --build "$here/build-fuzz" -j2 --target mixquad_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$here/build-fuzz/tests/mixquad_tests" --gtest_brief=1 --gtest_filter='-Inputs/GuaranteeMatrix*'
