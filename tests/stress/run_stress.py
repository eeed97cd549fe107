#!/usr/bin/python3
"""The stress campaign: seeded cases of every family in families.py, each meshed at a random
option set (-s 2..9, -a 2..5 with -s), judged by mixquad's own checker (a mesh it rejects
exits 1) and by the independent ../shared/tools/meshcheck.py (validity and the quality floors:
every angle at least min(15, half the smallest input angle), every quad's scaled Jacobian at
least 0.3).

usage: run_stress.py BINARY [--cases N] [--first K] [--seed S] [--jobs J] [--families a,b] [--keep DIR]
                     [--timeout SEC] [--no-meshcheck] [--log FILE]

Prints one line per failing case (with the command that repeats it), a table per family
(cases, inputs the reader rejected, failures, slowest case) and exits 0 only when no case
failed (with --validity-only, quality floors missed are listed as "floor" lines and counted, but
do not fail). Inputs that mixquad rejects (exit 2: loops that touch after rounding, say) are
counted, not failed. --keep DIR copies each failing input there, for data/robustness/.
--log FILE appends one JSON line per case (family, case, options, status, seconds, message), so
that long runs made in pieces (several seeds) can be summed up by summarize_stress.py.
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import families  # noqa: E402
import meshcheck_worker  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "regions"))

MESHCHECK = os.path.join(families.SOURCE, "..", "shared", "tools", "meshcheck.py")
WORKERS = threading.local()  # per job thread: its meshcheck.py worker process
OPTION_SETS = [f"-s {s}" for s in range(2, 10)] + [f"-a {a} -s {s}" for a in range(2, 6) for s in (3, 5, 7, 9)]


def smallest_angle(loops):
    if isinstance(loops, families.Pslg):
        return loops.smallest_angle()
    best = 180.0
    for loop in loops:
        n = len(loop)
        for k in range(n):
            (x, y), (x1, y1), (x2, y2) = loop[k], loop[k - 1], loop[(k + 1) % n]
            d = abs(math.degrees(math.atan2(y1 - y, x1 - x) - math.atan2(y2 - y, x2 - x))) % 360.0
            best = min(best, d, 360.0 - d)
    return best


def make_case(seed, index, names):
    rng = random.Random(seed * 1_000_003 + index)
    family = names[index % len(names)]
    made = families.FAMILIES[family](rng)
    loops, note = made[0], made[1]
    seeds = made[2] if len(made) > 2 else ()
    opts = rng.choice(OPTION_SETS)
    return family, loops, note, seeds, opts


def meshcheck_report(vtk, poly, by_face, tmp, timeout):
    """meshcheck.py's report of the mesh, or for a multi-region case (or one with junctions,
    which meshcheck.py does not read) the worst of its faces' reports (each face's cells
    against the face): a criterion fails if it fails in any face, the quality is the worst
    face's."""
    if not by_face:
        if not hasattr(WORKERS, "meshcheck"):
            WORKERS.meshcheck = meshcheck_worker.MeshcheckWorker(MESHCHECK)
        m = WORKERS.meshcheck.run([vtk, "--input", poly, "--json"], timeout)
        if m["status"] not in (0, 1):
            raise RuntimeError(f"meshcheck.py exit {m['status']}: {m['stderr'].strip()[-300:]}")
        return json.loads(m["stdout"])
    import check_regions  # shapely and meshio: needed for multi-region cases only
    reports = list(check_regions.judge_regions(vtk, poly, MESHCHECK, tmp).values())
    merged = {"criteria": {k: all(r["criteria"][k] for r in reports) for k in reports[0]["criteria"]},
              "elements": {k: sum(r["elements"][k] for r in reports) for k in ("quad", "tri")}, "quality": {}}
    for key in ("min_angle", "quad_scaled_jacobian_min"):
        values = [r["quality"].get(key) for r in reports if r["quality"].get(key) is not None]
        merged["quality"][key] = min(values) if values else None
    return merged


def constraint_problems(vtk, constraints):
    """meshcheck.py knows no constraints: here, each constraint polyline must be covered end to
    end by mesh edges lying along it (both nodes and the midpoint within 1e-9 of the shape's
    size, or an ulp, of the polyline; its vertices that are not sharp need not be nodes)."""
    import meshio
    import numpy as np
    mesh = meshio.read(vtk)
    xy = mesh.points[:, :2]
    edges = set()
    for block in mesh.cells:
        for cell in block.data:
            for a, b in zip(cell, np.roll(cell, -1)):
                edges.add((min(a, b), max(a, b)))
    edges = np.array(sorted(edges))
    tolerance = max(1e-9 * float(np.ptp(xy, axis=0).max()), 2 * float(np.spacing(np.abs(xy).max())))

    def distance(points, line):
        best = np.full(len(points), np.inf)
        for p, q in zip(line, line[1:]):
            p, q = np.array(p), np.array(q)
            d = q - p
            t = np.clip(((points - p) @ d) / (d @ d), 0.0, 1.0)
            best = np.minimum(best, np.hypot(*(points - (p + t[:, None] * d)).T))
        return best

    problems = []
    for line in constraints:
        on = distance(xy, line) <= tolerance
        along = edges[on[edges[:, 0]] & on[edges[:, 1]]]
        along = along[distance(0.5 * (xy[along[:, 0]] + xy[along[:, 1]]), line) <= tolerance]
        covered = float(np.hypot(*(xy[along[:, 0]] - xy[along[:, 1]]).T).sum())
        length = sum(float(np.hypot(q[0] - p[0], q[1] - p[1])) for p, q in zip(line, line[1:]))
        if abs(covered - length) > 1e-6 * length:
            problems.append(f"constraint from {line[0]} covered {covered:.6g} of {length:.6g}")
    return problems[:3]


def judge(binary, case_id, family, loops, note, seeds, opts, args):
    with tempfile.TemporaryDirectory() as tmp:
        poly = os.path.join(tmp, f"{case_id}.poly")
        families.write_poly(poly, loops, note, seeds)
        base = os.path.join(tmp, "out")
        cmd = [binary, "-p", poly, *opts.split(), "-u", base, "-v", "--quiet", "--no-oct"]
        constraints = isinstance(loops, families.Pslg) and loops.constraints
        if constraints:
            families.write_constraints(os.path.join(tmp, f"{case_id}_constraints.poly"), loops)
            cmd += ["--constraint", os.path.join(tmp, f"{case_id}_constraints.poly")]
        start = time.monotonic()
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
        except subprocess.TimeoutExpired:
            return keep(poly, case_id, family, opts, f"no answer in {args.timeout} s", args.timeout, args)
        seconds = time.monotonic() - start
        if r.returncode == 2:
            return {"family": family, "status": "rejected", "seconds": seconds, "message": r.stderr.strip()[:200]}
        if r.returncode != 0:
            last = (r.stderr.strip().splitlines() or ["(no message)"])[-1][:300]
            return keep(poly, case_id, family, opts, f"exit {r.returncode}: {last}", seconds, args)
        if args.no_meshcheck or not os.path.exists(MESHCHECK):
            return {"family": family, "status": "ok", "seconds": seconds}
        try:
            by_face = bool(seeds) or isinstance(loops, families.Pslg)
            rep = meshcheck_report(base + ".vtk", poly, by_face, tmp, args.timeout * 3)
        except Exception as e:  # a checker that cannot judge is a failure to look at
            return keep(poly, case_id, family, opts, f"meshcheck failed: {e}", seconds, args)
        problems = [k for k, v in rep["criteria"].items() if not v]
        if "--all-quad" in opts.split() and rep["elements"]["tri"]:
            problems.append(f"{rep['elements']['tri']} triangles in an all-quad mesh")
        if constraints:
            problems += constraint_problems(base + ".vtk", loops.constraints)
        floors = []
        q = rep["quality"]
        floor = min(15.0, smallest_angle(loops) / 2.0)
        if q["min_angle"] is not None and q["min_angle"] < floor - 1e-9:
            floors.append(f"min_angle {q['min_angle']:.3g} < {floor:.3g}")
        sj = q.get("quad_scaled_jacobian_min")
        # All-quad meshes have a quad in every sharp input corner: its floor is the angle's.
        sj_floor = min(0.3, math.sin(math.radians(floor))) if "--all-quad" in opts.split() else 0.3
        if rep["elements"]["quad"] and sj is not None and sj < sj_floor:
            floors.append(f"quad SJ {sj:.3f} < {sj_floor:.3g}")
        if problems or (floors and not args.validity_only):
            return keep(poly, case_id, family, opts, "; ".join(problems + floors), seconds, args)
        return {"family": family, "status": "floor" if floors else "ok", "seconds": seconds,
                "message": "; ".join(floors)}


def keep(poly, case_id, family, opts, problem, seconds, args):
    kept = ""
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        kept = os.path.join(args.keep, f"{case_id}.poly")
        shutil.copy(poly, kept)
        constraints = os.path.join(os.path.dirname(poly), f"{case_id}_constraints.poly")
        if os.path.exists(constraints):
            shutil.copy(constraints, args.keep)
    return {"family": family, "status": "fail", "seconds": seconds, "message": problem, "opts": opts, "kept": kept}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--first", type=int, default=0, help="number of the first case (to go on with a long run)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--families", default=",".join(families.FAMILIES))
    ap.add_argument("--extra", default="", help="options added to every case's (--extra=--all-quad: quads only, checked)")
    ap.add_argument("--keep", help="copy failing inputs into this folder")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--case", type=int, help="run only this case number (to repeat a failure)")
    ap.add_argument("--no-meshcheck", action="store_true", help="judge by mixquad's own checker only")
    ap.add_argument("--log", help="append one JSON line per case to this file")
    ap.add_argument("--validity-only", action="store_true",
                    help="report quality floors missed, but fail only on invalid meshes, errors and time-outs")
    args = ap.parse_args()
    names = args.families.split(",")
    unknown = [n for n in names if n not in families.FAMILIES]
    if unknown:
        sys.exit(f"run_stress: unknown families {unknown}; known: {', '.join(families.FAMILIES)}")
    if not args.no_meshcheck and not os.path.exists(MESHCHECK):
        print(f"run_stress: {MESHCHECK} not found: judging by mixquad's own checker only")

    def one(i):
        family, loops, note, seeds, opts = make_case(args.seed, i, names)
        opts = f"{opts} {args.extra}".strip()
        case_id = f"{family}_s{args.seed}_{i}"
        result = judge(args.binary, case_id, family, loops, note, seeds, opts, args)
        result.update(case=i, note=note, opts=opts, vertices=len(loops.points) if isinstance(loops, families.Pslg) else sum(len(l) for l in loops))
        return result

    table = {n: {"cases": 0, "rejected": 0, "fail": 0, "floor": 0, "slowest": (0.0, "")} for n in names}
    failures = 0
    log = open(args.log, "a") if args.log else None
    with cf.ThreadPoolExecutor(args.jobs) as pool:
        for r in pool.map(one, [args.case] if args.case is not None else range(args.first, args.first + args.cases)):
            if log:
                log.write(json.dumps({"seed": args.seed, **r}) + "\n")
                log.flush()
            row = table[r["family"]]
            row["cases"] += 1
            if r["status"] == "rejected":
                row["rejected"] += 1
            if r["status"] == "floor":
                row["floor"] += 1
                print(f"floor {r['family']} case {r['case']} [{r['opts']}]: {r['message']}", flush=True)
            if r["status"] == "fail":
                row["fail"] += 1
                failures += 1
                print(f"FAIL {r['family']} case {r['case']} [{r['opts']}] ({r['note']}): {r['message']}\n"
                      f"     repeat: {sys.argv[0]} {args.binary} --seed {args.seed} --case {r['case']}"
                      f" --families {','.join(names)}" + (f"  input: {r['kept']}" if r.get("kept") else ""),
                      flush=True)
            if r["seconds"] > row["slowest"][0]:
                row["slowest"] = (r["seconds"], f"case {r['case']} [{r['opts']}] {r['vertices']} vertices")
    print(f"\n{'family':<18} {'cases':>6} {'rejected':>9} {'failed':>7} {'floors':>7}  slowest")
    for n in names:
        row = table[n]
        print(f"{n:<18} {row['cases']:>6} {row['rejected']:>9} {row['fail']:>7} {row['floor']:>7}  "
              f"{row['slowest'][0]:.2f} s {row['slowest'][1]}")
    meshed = sum(r["cases"] - r["rejected"] for r in table.values())
    print(f"{meshed - failures} passed, {failures} failed, {sum(r['rejected'] for r in table.values())} rejected")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
