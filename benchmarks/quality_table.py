#!/usr/bin/env python3
"""Quality table: per input and level, elements, quad share, min angle, min scaled Jacobian
(quads) and time, from mixquad's own --report. Inputs default to data/ and ../shared/data/corpus.

    benchmarks/quality_table.py BUILD/mixquad [--levels "-s 2" "-s 6" "-a 3 -s 6"] [INPUT.poly ...]
"""
import argparse, glob, os, re, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def run(binary, poly, levels, out):
    cmd = [binary, "-p", poly, *levels.split(), "-u", out, "--report"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        return None
    text = r.stdout
    cells = int(re.search(r"quality\s+(\d+) cells: (\d+) quads", text).group(1))
    quads = int(re.search(r"quality\s+\d+ cells: (\d+) quads", text).group(1))
    m = re.search(r"angles ([\d.]+) \.\. [\d.]+ deg, min scaled Jacobian ([-\d.]+) \(quads ([-\d.]+)\)", text)
    seconds = sum(float(t) for t in re.findall(r"([\d.]+) s", text.split("time", 1)[1].split("\n", 1)[0]))
    return cells, quads, float(m.group(1)), float(m.group(3)), seconds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("inputs", nargs="*")
    ap.add_argument("--levels", nargs="+", default=["-s 2", "-s 4", "-s 6", "-s 8", "-a 3 -s 6"])
    args = ap.parse_args()
    inputs = args.inputs or sorted(glob.glob(os.path.join(HERE, "..", "data", "*.poly")) +
                                   glob.glob(os.path.join(HERE, "..", "..", "shared", "data", "corpus", "*.poly")))
    print(f"{'input':40} {'levels':10} {'elements':>9} {'quads %':>8} {'min angle':>9} {'min SJ quad':>11} {'time s':>7}")
    with tempfile.TemporaryDirectory() as tmp:
        for poly in inputs:
            for levels in args.levels:
                r = run(args.binary, poly, levels, os.path.join(tmp, "m"))
                name = os.path.basename(poly)[:-5]
                if r is None:
                    print(f"{name:40} {levels:10} failed")
                    continue
                cells, quads, angle, sj, seconds = r
                print(f"{name:40} {levels:10} {cells:>9} {100.0 * quads / cells:>8.1f} {angle:>9.2f} {sj:>11.3f} {seconds:>7.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
