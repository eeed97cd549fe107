#!/usr/bin/python3
"""mixquad over inputs x option sets, every mesh judged by the independent meshcheck.py: full
validity, and the quality floors (every angle >= min(--min-angle, half the smallest input
angle), every quad's scaled Jacobian >= --min-sj).

usage: meshcheck_matrix.py BINARY MESHCHECK --inputs DIR_OR_FILE... --opts "-s 3" [--opts ...]
                           [--min-angle 15] [--min-sj 0.3] [--jobs 2] [--timeout 300]

Prints one line per failing case and "N passed, M failed" last; exits 0 only when every case
passes. (Our own copy of the shared mesh_matrix.py's judgement, so that the test depends on
meshcheck.py alone.)
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "stress"))
import families  # noqa: E402  (read_poly_loops)
import run_stress  # noqa: E402  (smallest_angle)


def poly_files(paths):
    out = []
    for p in paths:
        if os.path.isdir(p):
            out += sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith(".poly"))
        else:
            out.append(p)
    return out


def run_case(args, poly, opts):
    name = os.path.basename(poly)[:-5]
    with tempfile.TemporaryDirectory() as tmp:
        base = os.path.join(tmp, "out")
        cmd = [args.binary, "-p", poly, *shlex.split(opts), "-u", base, "-v", "--quiet", "--no-oct"]
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
        except subprocess.TimeoutExpired:
            return name, opts, f"mixquad timed out after {args.timeout} s", None
        if r.returncode != 0:
            return name, opts, f"mixquad exit {r.returncode}: {(r.stderr.strip().splitlines() or [''])[-1][:200]}", None
        try:
            m = subprocess.run(["/usr/bin/python3", args.meshcheck, base + ".vtk", "--input", poly, "--json"],
                               capture_output=True, text=True, timeout=args.timeout * 3)
            rep = json.loads(m.stdout)
        except Exception as e:
            return name, opts, f"meshcheck failed: {e}", None
    problems = [k for k, v in rep["criteria"].items() if not v]
    q = rep["quality"]
    floor = min(args.min_angle, run_stress.smallest_angle(families.read_poly_loops(poly)[0]) / 2.0)
    if q["min_angle"] is not None and q["min_angle"] < floor - 1e-9:
        problems.append(f"min_angle {q['min_angle']:.2f} < {floor:.2f}")
    sj = q.get("quad_scaled_jacobian_min")
    if rep["elements"]["quad"] and sj is not None and sj < args.min_sj:
        problems.append(f"quad SJ {sj:.3f} < {args.min_sj}")
    return name, opts, "; ".join(problems), rep


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("meshcheck")
    ap.add_argument("--inputs", nargs="+", required=True)
    ap.add_argument("--opts", action="append", required=True)
    ap.add_argument("--min-angle", type=float, default=15.0)
    ap.add_argument("--min-sj", type=float, default=0.3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=300)
    args = ap.parse_args()
    cases = [(p, o) for p in poly_files(args.inputs) for o in args.opts]
    failed, worst_angle, worst_sj, quads, elements = 0, 180.0, 1.0, 0, 0
    with cf.ThreadPoolExecutor(args.jobs) as pool:
        for name, opts, problem, rep in pool.map(lambda c: run_case(args, *c), cases):
            if rep:
                q = rep["quality"]
                if q["min_angle"] is not None:
                    worst_angle = min(worst_angle, q["min_angle"])
                if q.get("quad_scaled_jacobian_min") is not None:
                    worst_sj = min(worst_sj, q["quad_scaled_jacobian_min"])
                quads += rep["elements"]["quad"]
                elements += rep["mesh"]["elements"]
            if problem:
                failed += 1
                print(f"FAIL {name} [{opts}]: {problem}", flush=True)
    share = quads / elements if elements else 0.0
    print(f"worst angle {worst_angle:.2f}, worst quad SJ {worst_sj:.3f}, quad share {share:.3f}")
    print(f"{len(cases) - failed} passed, {failed} failed")
    sys.exit(0 if failed == 0 and cases else 1)


if __name__ == "__main__":
    main()
