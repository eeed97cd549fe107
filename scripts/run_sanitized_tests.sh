#!/usr/bin/env bash
# Builds mixquad with AddressSanitizer + UndefinedBehaviorSanitizer and runs the test suite.
#   scripts/run_sanitized_tests.sh [BUILD_DIR] [CTEST_ARGS...]
# Left out unless CTEST_ARGS say otherwise: the two matrix tests (hundreds of meshes, minutes
# in a plain build) and install_find_package (its consumer links the sanitized library
# without the sanitizer runtime). Pass -R . to run everything.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-asan}
shift || true
"$here/scripts/install_deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIXQUAD_SANITIZE=ON -DMIXQUAD_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The sanitizers slow start-up and reading: the bad-input time limit of the CLI test is 5 s here.
export MIXQUAD_BAD_INPUT_MS=5000
if [ $# -eq 0 ]; then set -- -E 'GuaranteeMatrix|meshcheck_guarantee_matrix|install_find_package'; fi
ctest --test-dir "$build" --output-on-failure -j2 "$@"
