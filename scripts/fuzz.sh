#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS seconds
# (default 60) from its committed seeds (fuzz/corpus/TARGET/); the inputs that find new code
# go to build-fuzz/corpus/TARGET/, which later runs start from too.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      targets: poly mdl off geojson wkt reg oct txt pipeline
# A crash, leak, hang (>60 s per input) or sanitizer report stops the target and leaves the
# input as fuzz/crash-*; keep each as a regression input under fuzz/corpus/TARGET/.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(poly mdl off geojson wkt reg oct txt pipeline)
build=$here/build-fuzz
CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIXQUAD_FUZZ=ON \
  -DMIXQUAD_BUILD_BENCHMARKS=OFF -DMIXQUAD_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" -j2 --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for t in "${targets[@]}"; do
  seeds=$here/fuzz/corpus/$t
  grown=$build/corpus/$t
  mkdir -p "$seeds" "$grown"
  echo "fuzz_$t: ${seconds} s, $(ls "$seeds" | wc -l) seeds, $(ls "$grown" | wc -l) grown inputs"
  (cd "$here/fuzz" && "$build/fuzz/fuzz_$t" "$grown" "$seeds" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=4096 \
     -max_len=65536 -print_final_stats=1 2>"$build/fuzz_$t.log") ||
    { echo "fuzz_$t: FINDING, see $build/fuzz_$t.log and fuzz/crash-*"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::new_units_added" "$build/fuzz_$t.log" | tr '\n' ' '
  echo
done
