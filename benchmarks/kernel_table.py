#!/usr/bin/python3
"""Per-stage times of the three kernels and their ratios to the fast one.

usage: benchmarks/kernel_table.py BUILD/mixquad [--repeat 3] [--levels "-s 6" "-s 8"] [--inputs INPUT.poly ...]

Runs mixquad with --kernel fast, epick and epeck on each input and level, takes the median of
each stage time (from the summary line) over the repetitions, and prints one table: stage
medians in ms per kernel, then the end-to-end ratios epick/fast and epeck/fast. Default
inputs: a glyph, a country outline and the large synthetic circle of the shared corpus.
"""
import argparse, os, re, statistics, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "..", "..", "shared", "data", "corpus")
DEFAULT_INPUTS = ["glyph_A_dejavusans.poly", "geo_switzerland_50m.poly", "syn_noisy_circle_100k.poly"]
KERNELS = ["fast", "epick", "epeck"]


def stage_times(binary, poly, levels, kernel, out):
    cmd = [binary, "-p", poly, *levels.split(), "--kernel", kernel, "-u", out, "--no-oct"]
    text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    line = next(l for l in text.splitlines() if l.strip().startswith("time"))
    return {name.strip(): float(sec) for name, sec in re.findall(r"([a-z+ ]+?) ([0-9.]+) s", line.strip()[4:])}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--inputs", nargs="*", default=[])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--levels", nargs="+", default=["-s 6", "-s 8"])
    args = ap.parse_args()
    inputs = args.inputs or [os.path.join(CORPUS, f) for f in DEFAULT_INPUTS]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "mesh")
        header_done = False
        for poly in inputs:
            for levels in args.levels:
                medians = {}
                for k in KERNELS:
                    runs = [stage_times(args.binary, poly, levels, k, out) for _ in range(args.repeat)]
                    medians[k] = {s: statistics.median(r[s] for r in runs) for s in runs[0]}
                stages = list(medians["fast"])
                if not header_done:
                    print(f"{'input':28} {'levels':8} {'kernel':6} " + " ".join(f"{s[:12]:>12}" for s in stages) +
                          f" {'total ms':>9} {'/fast':>6}")
                    header_done = True
                total_fast = sum(medians["fast"].values())
                for k in KERNELS:
                    total = sum(medians[k].values())
                    print(f"{os.path.basename(poly)[:28]:28} {levels:8} {k:6} " +
                          " ".join(f"{1000 * medians[k][s]:12.1f}" for s in stages) +
                          f" {1000 * total:9.1f} {total / total_fast:6.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
