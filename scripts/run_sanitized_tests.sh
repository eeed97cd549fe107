#!/usr/bin/env bash
# Builds mixquad with AddressSanitizer + UndefinedBehaviorSanitizer and runs the test suite.
#   scripts/run_sanitized_tests.sh [BUILD_DIR] [CTEST_ARGS...]
# The two matrix tests (hundreds of meshes, several minutes in a plain build) are left out
# unless CTEST_ARGS say otherwise; pass -R . to run everything.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-asan}
shift || true
"$here/scripts/install_deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIXQUAD_SANITIZE=ON -DMIXQUAD_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if [ $# -eq 0 ]; then set -- -E 'GuaranteeMatrix|meshcheck_guarantee_matrix'; fi
ctest --test-dir "$build" --output-on-failure -j2 "$@"
