#!/usr/bin/env bash
# Builds mixquad and runs the whole test suite with CTest (which replays the committed fuzz
# corpus too), then fuzzes each libFuzzer target briefly under ASan + UBSan
# (MIXQUAD_FUZZ_SECONDS per target, default 15; 0 skips it).
#   scripts/run_tests.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
"$here/scripts/install_deps.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIXQUAD_BUILD_BENCHMARKS=ON
cmake --build "$build" -j2
ctest --test-dir "$build" --output-on-failure -j2
fuzz_seconds=${MIXQUAD_FUZZ_SECONDS:-15}
[ "$fuzz_seconds" -eq 0 ] || "$here/scripts/fuzz.sh" "$fuzz_seconds"
