#!/usr/bin/env bash
# Builds a benchmark (Release) and prints its table (medians of 3 runs).
#   benchmarks/run_benchmarks.sh [BUILD_DIR] [--benchmark_filter=REGEX]
#       the pipeline: elements, elements per second, microseconds and peak heap bytes per
#       element, and the checker's share of the time, per input and level
#   MIXQUAD_THREADS="1 2" benchmarks/run_benchmarks.sh [BUILD_DIR] [...]
#       the same once per OpenMP thread count, a row per case and count (default: 1)
#   MIXQUAD_BENCH=writers benchmarks/run_benchmarks.sh [BUILD_DIR] [...]
#       the writers: file size and MB/s per format and encoding, on the pie at -a 10
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-bench}
shift || true
which=${MIXQUAD_BENCH:-pipeline}
case $which in
  pipeline) target=mixquad_bench ;;
  writers) target=mixquad_bench_writers ;;
  *) echo "run_benchmarks: MIXQUAD_BENCH must be pipeline or writers" >&2; exit 2 ;;
esac
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMIXQUAD_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target "$target" >/dev/null
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
threads=${MIXQUAD_THREADS:-1}
for t in $threads; do
  OMP_NUM_THREADS=$t "$build/benchmarks/$target" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_out="$dir/$t.json" --benchmark_out_format=json "$@" >/dev/null
done
python3 - "$dir" "$which" $threads <<'PY'
import json, sys
which, threads = sys.argv[2], sys.argv[3:]
def medians(t):
    return [b for b in json.load(open(f"{sys.argv[1]}/{t}.json"))["benchmarks"] if b.get("aggregate_name") == "median"]
if which == "writers":
    print(f"{'writer':30} {'threads':>7} {'elements':>10} {'MB':>8} {'MB/s':>8} {'ms':>8}")
    for t in threads:
        for b in medians(t):
            name = b["run_name"].replace("/real_time", "")
            print(f"{name:30} {t:>7} {b['elements']:>10.0f} {b['MB']:>8.1f} {b['bytes_per_second'] / 1e6:>8.0f} {b['real_time']:>8.1f}")
    sys.exit()
print(f"{'case':34} {'threads':>7} {'elements':>10} {'Melem/s':>8} {'us/elem':>8} {'bytes/elem':>10} {'ms':>9} {'check':>6}")
rows = {t: medians(t) for t in threads}
for i, first in enumerate(rows[threads[0]]):
    for t in threads:
        b = rows[t][i]
        name = b["run_name"].replace("/real_time", "")
        print(f"{name:34} {t:>7} {b['elements']:>10.0f} {b['items_per_second'] / 1e6:>8.2f} "
              f"{1e6 / b['items_per_second']:>8.3f} {b['bytes_per_element']:>10.0f} {b['real_time']:>9.2f} "
              f"{100 * b['check_share']:>5.1f}%")
PY
