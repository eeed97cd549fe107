#!/usr/bin/env bash
# Builds the benchmark (Release) and prints one table: elements, elements per second,
# microseconds and peak heap bytes per element, per input and level.
#   benchmarks/run_benchmarks.sh [BUILD_DIR] [--benchmark_filter=REGEX]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-bench}
shift || true
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMIXQUAD_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target mixquad_bench >/dev/null
json=$(mktemp)
trap 'rm -f "$json"' EXIT
"$build/benchmarks/mixquad_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$json" --benchmark_out_format=json "$@" >/dev/null
python3 - "$json" <<'PY'
import json, sys
rows = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"]
print(f"{'case':34} {'elements':>10} {'Melem/s':>8} {'us/elem':>8} {'bytes/elem':>10} {'ms':>9}")
for b in rows:
    name = b["run_name"].replace("/real_time", "")
    print(f"{name:34} {b['elements']:>10.0f} {b['items_per_second'] / 1e6:>8.2f} "
          f"{1e6 / b['items_per_second']:>8.3f} {b['bytes_per_element']:>10.0f} {b['real_time']:>9.2f}")
PY
