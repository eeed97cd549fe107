#!/usr/bin/env bash
# Builds mixquad (Release, with assertions) and runs the whole test suite with CTest.
#   scripts/run_tests.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
"$here/scripts/install_deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIXQUAD_BUILD_BENCHMARKS=ON
cmake --build "$build" -j2
ctest --test-dir "$build" --output-on-failure -j2
