#!/usr/bin/python3
"""Exact vs. fast predicates: per-stage medians of the three kernels and their ratios.

usage: benchmarks/kernel_table.py [BUILD_DIR] [--repeat 3] [--filter REGEX]

Builds benchmarks/mixquad_bench_stages (Release) in BUILD_DIR (default build-bench), runs it
with --benchmark_repetitions, and prints one table: per input and levels, the median time of
each stage in ms for the fast, epick and epeck kernels, the end-to-end time, and the ratios
epick/fast and epeck/fast (targets: 1.3 and 3). The classify column is the separate case that
classifies the final quadtree's leaves from scratch.
"""
import argparse, json, os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
KERNELS = ["fast", "epick", "epeck"]
STAGES = ["domain", "root grid", "refine", "balance", "conform", "fit boundary", "smooth", "write"]


def build(build_dir):
    subprocess.run(["cmake", "-S", os.path.join(HERE, ".."), "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                    "-DMIXQUAD_BUILD_TESTS=OFF"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build_dir, "-j2", "--target", "mixquad_bench_stages"], check=True,
                   stdout=subprocess.DEVNULL)
    return os.path.join(build_dir, "benchmarks", "mixquad_bench_stages")


def run(binary, repeat, regex):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        cmd = [binary, f"--benchmark_repetitions={repeat}", "--benchmark_report_aggregates_only=true",
               f"--benchmark_out={out.name}", "--benchmark_out_format=json"]
        if regex:
            cmd.append(f"--benchmark_filter={regex}")
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        return json.load(open(out.name))["benchmarks"]


def medians(results):
    """{(input/levels): {kernel: {column: ms}}} from the median aggregates."""
    table = {}
    for b in results:
        if b.get("aggregate_name") != "median" or b.get("error_occurred"):
            continue
        kind, kernel, case = b["run_name"].replace("/real_time", "").split("/", 2)
        row = table.setdefault(case, {}).setdefault(kernel, {})
        if kind == "classify":
            row["classify"] = b["real_time"]
        else:
            for s in STAGES:
                row[s] = 1000 * b.get(s, 0.0)
            row["total"] = b["real_time"]
    return table


def print_table(table):
    columns = STAGES + ["total", "classify"]
    print(f"{'input/levels':34} {'kernel':6} " + " ".join(f"{c[:9]:>9}" for c in columns) + f" {'/fast':>6}")
    for case, kernels in table.items():
        fast = kernels.get("fast", {})
        for k in KERNELS:
            if k not in kernels:
                continue
            row = kernels[k]
            ratio = row["total"] / fast["total"] if row.get("total") and fast.get("total") else float("nan")
            print(f"{case[:34]:34} {k:6} " + " ".join(f"{row.get(c, float('nan')):9.2f}" for c in columns) +
                  f" {ratio:6.2f}")
    print("\nend to end (domain + meshing + writing), ratio to the fast kernel:")
    worst = {"epick": 0.0, "epeck": 0.0}
    for case, kernels in table.items():
        if "total" not in kernels.get("fast", {}):
            continue
        parts = []
        for k in ("epick", "epeck"):
            if "total" in kernels.get(k, {}):
                r = kernels[k]["total"] / kernels["fast"]["total"]
                worst[k] = max(worst[k], r)
                parts.append(f"{k}/fast {r:.2f}")
        print(f"  {case:34} " + "  ".join(parts))
    print(f"  worst: epick/fast {worst['epick']:.2f} (target 1.3), epeck/fast {worst['epeck']:.2f} (target 3)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build_dir", nargs="?", default=os.path.join(HERE, "..", "build-bench"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--filter", default="", help="Google Benchmark filter regex, e.g. glyph_A")
    args = ap.parse_args()
    if args.repeat < 2:
        ap.error("--repeat must be at least 2 (Google Benchmark reports medians of two or more runs)")
    binary = build(os.path.abspath(args.build_dir))
    print_table(medians(run(binary, args.repeat, args.filter)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
