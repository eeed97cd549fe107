#!/usr/bin/python3
"""A campaign on real inputs from outside the project: country, state and county outlines at
three scales (Natural Earth's 1:10m, 1:50m and 1:110m through npm's world-atlas@2.0.2, US
Census outlines through us-atlas@3.0.1) and glyphs of fonts the stress families do not read
(any .ttf/.otf given), written as .poly files in the shared corpus's conventions, optionally
moved by ../shared/tools/transform_poly.py, meshed and judged by meshcheck.py.

    external_campaign.py atlas TOPOJSON OBJECT OUTDIR PREFIX   # e.g. countries-10m.json countries
    external_campaign.py glyphs OUTDIR PER_FONT SEED FONT...
    external_campaign.py run BINARY LOG.jsonl SEED RUNS_PER_INPUT POLY_DIR... [--transform] [--options "-s 3" ...]
    external_campaign.py summary LOG.jsonl [--min-angle 15 --min-sj 0.3]

The data is not in the repository: `npm pack world-atlas@2.0.2 us-atlas@3.0.1` fetches it
(the npm registry is reachable here; nothing is fetched at build or test time). Conventions of
the written files: equirectangular metres around the centre of the feature's lon/lat box, x
scaled by cos(lat0), rounded to 0.01 m; outer loops counter-clockwise, holes clockwise with a
hole point inside the hole (off its islands); every loop simple and apart from the others
(shapely), features where that fails are skipped and counted. `run` appends one JSON line a
case (input, options, exit status, meshcheck criteria, quality), so that `summary` can judge
any floors afterwards; it resumes a log where it stopped.
"""
import argparse
import json
import math
import os
import random
import shlex
import subprocess
import sys
import tempfile
import time
import warnings

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import families  # noqa: E402
import meshcheck_worker  # noqa: E402
import run_stress  # noqa: E402

SHARED_TOOLS = os.path.join(families.SOURCE, "..", "shared", "tools")
EARTH_RADIUS = 6371008.8
OPTION_SETS = ["-s 2", "-s 3", "-s 4", "-s 5", "-s 6", "-s 7", "-s 8", "-a 3 -s 6", "-a 5 -s 8",
               "-s 4 --all-quad", "-s 6 --all-quad"]


def signed_area(loop):
    return 0.5 * sum(loop[i - 1][0] * loop[i][1] - loop[i][0] * loop[i - 1][1] for i in range(len(loop)))


def oriented_with_hole_points(loops):
    """Loops oriented by nesting depth (even: counter-clockwise) and a point inside each hole
    and off its islands, or None when a loop repeats a vertex, is not simple or meets another."""
    from shapely.geometry import LinearRing, Polygon
    from shapely.strtree import STRtree
    rings = []
    for loop in loops:
        if len(loop) < 3 or len(set(loop)) != len(loop) or signed_area(loop) == 0 or not LinearRing(loop).is_simple:
            return None
        rings.append(LinearRing(loop))
    index = {id(r): i for i, r in enumerate(rings)}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # shapely 1.8 warns of 2.0's STRtree, which answers indices
        tree = STRtree(rings)
    for i, r in enumerate(rings):
        # shapely 1.8 answers geometries, 2.0 indices
        near = [index[id(o)] if hasattr(o, "geom_type") else int(o) for o in tree.query(r)]
        if any(j != i and r.intersects(rings[j]) for j in near):
            return None
    polygons = [Polygon(loop) for loop in loops]
    out, holes = [], []
    for i, loop in enumerate(loops):
        depth = sum(1 for j, p in enumerate(polygons) if j != i and p.contains(polygons[i]))
        if (depth % 2 == 0) != (signed_area(loop) > 0):
            loop = loop[::-1]
        out.append(loop)
        if depth % 2 == 1:
            face = Polygon(loop)
            for j, p in enumerate(polygons):
                if j != i and polygons[i].contains(p):
                    face = face.difference(p)
            point = face.representative_point()
            holes.append((point.x, point.y))
    return out, holes


def write_poly(path, loops, holes, comment, digits):
    nv = sum(len(loop) for loop in loops)
    with open(path, "w") as f:
        f.write(f"# {comment}\n{nv} 2 0 0\n")
        k = 1
        for loop in loops:
            for x, y in loop:
                f.write(f"{k} {x:.{digits}f} {y:.{digits}f}\n")
                k += 1
        f.write(f"{nv} 0\n")
        k, s = 1, 1
        for loop in loops:
            for i in range(len(loop)):
                f.write(f"{s} {k + i} {k + (i + 1) % len(loop)}\n")
                s += 1
            k += len(loop)
        f.write(f"{len(holes)}\n")
        for i, (x, y) in enumerate(holes):
            f.write(f"{i + 1} {x:.9g} {y:.9g}\n")


def topojson_arcs(topo):
    t = topo.get("transform")
    arcs = []
    for arc in topo["arcs"]:
        points, x, y = [], 0, 0
        for p in arc:
            if t:  # quantized, delta-encoded
                x += p[0]
                y += p[1]
                points.append((x * t["scale"][0] + t["translate"][0], y * t["scale"][1] + t["translate"][1]))
            else:
                points.append((p[0], p[1]))
        arcs.append(points)
    return arcs


def projected_loops(rings):
    """Lon/lat rings in metres around their box's centre, rounded to 0.01 m, repeats dropped."""
    lons = [q[0] for r in rings for q in r]
    lats = [q[1] for r in rings for q in r]
    lon0, lat0 = (min(lons) + max(lons)) / 2, (min(lats) + max(lats)) / 2
    c = math.cos(math.radians(lat0))
    loops = []
    for ring in rings:
        loop = []
        for lon, lat in ring:
            p = (round(math.radians(lon - lon0) * EARTH_RADIUS * c, 2), round(math.radians(lat - lat0) * EARTH_RADIUS, 2))
            if not loop or p != loop[-1]:
                loop.append(p)
        if len(loop) > 1 and loop[0] == loop[-1]:
            loop.pop()
        loops.append(loop)
    return loops


def atlas(args):
    topo = json.load(open(args.topojson))
    arcs = topojson_arcs(topo)

    def ring(indices):
        points = []
        for i in indices:
            arc = arcs[i] if i >= 0 else arcs[~i][::-1]
            points.extend(arc if not points else arc[1:])
        return points

    os.makedirs(args.outdir, exist_ok=True)
    written = skipped = 0
    for g in topo["objects"][args.object]["geometries"]:
        polygons = {"Polygon": [g.get("arcs")], "MultiPolygon": g.get("arcs")}.get(g.get("type"))
        if not polygons:
            continue
        name = (g.get("properties") or {}).get("name") or str(g.get("id"))
        made = oriented_with_hole_points(projected_loops([ring(r) for p in polygons for r in p]))
        if made is None:
            skipped += 1
            continue
        slug = "".join(ch if ch.isalnum() else "_" for ch in name.lower())[:40]
        write_poly(os.path.join(args.outdir, f"{args.prefix}_{slug}_{g.get('id')}.poly"), *made,
                   f"{name} from {os.path.basename(args.topojson)}", 2)
        written += 1
    print(f"{args.topojson}: {written} written, {skipped} skipped (loops not simple or meeting)")


def glyphs(args):
    from fontTools.ttLib import TTFont
    rng = random.Random(args.seed)
    os.makedirs(args.outdir, exist_ok=True)
    for path in args.fonts:
        try:
            font = TTFont(path, fontNumber=0, lazy=True)
        except Exception as e:  # a font fontTools cannot read is no input
            print(f"{path}: skipped ({e})")
            continue
        cmap = font.getBestCmap() or {}
        codes = sorted(c for c in cmap if 0x21 <= c < 0x250)
        glyphset = font.getGlyphSet()
        made = 0
        for _ in range(4 * args.per_font):
            if made >= args.per_font or not codes:
                break
            code, steps = rng.choice(codes), rng.choice([2, 4, 8])
            loops = families.flattened_glyph(glyphset, cmap[code], steps)
            result = oriented_with_hole_points([families.dedupe([(round(x, 3), round(y, 3)) for x, y in loop]) for loop in loops])
            if not loops or result is None:
                continue
            base = os.path.splitext(os.path.basename(path))[0]
            write_poly(os.path.join(args.outdir, f"g_{base}_{code:04X}_{steps}.poly"), *result,
                       f"U+{code:04X} of {base}, {steps} steps per curve", 3)
            made += 1


def run(args):
    rng = random.Random(args.seed)
    inputs = sorted(os.path.join(d, f) for d in args.poly_dirs for f in os.listdir(d) if f.endswith(".poly"))
    option_sets = args.options or OPTION_SETS
    done = set()
    if os.path.exists(args.log):
        for line in open(args.log):
            done.add(json.loads(line)["case"])
    worker = meshcheck_worker.MeshcheckWorker(os.path.join(SHARED_TOOLS, "meshcheck.py"))
    with open(args.log, "a") as log, tempfile.TemporaryDirectory() as tmp:
        for k, source in enumerate(inputs):
            for r, opts in enumerate(rng.sample(option_sets, min(args.runs_per_input, len(option_sets)))):
                case = f"{os.path.basename(source)}#{r}"
                if case in done:
                    continue
                poly = source
                if args.transform:
                    poly = os.path.join(tmp, "moved.poly")
                    subprocess.run(["/usr/bin/python3", os.path.join(SHARED_TOOLS, "transform_poly.py"), source, poly,
                                    "--seed", str(args.seed * 100003 + 7 * k + r)], check=True, capture_output=True)
                rec = {"case": case, "input": source, "moved": open(poly).readline().strip() if args.transform else "",
                       "opts": opts, "input_angle": run_stress.smallest_angle(families.read_poly_loops(poly)[0])}
                start = time.time()
                try:
                    p = subprocess.run([args.binary, "-p", poly, *shlex.split(opts), "-u", os.path.join(tmp, "m"), "-v"],
                                       capture_output=True, text=True, timeout=args.timeout)
                    rec["exit"], rec["message"] = p.returncode, (p.stderr.strip().splitlines() or [""])[-1][:200]
                except subprocess.TimeoutExpired:
                    rec["exit"] = "timeout"
                rec["seconds"] = round(time.time() - start, 3)
                if rec["exit"] == 0:
                    m = worker.run([os.path.join(tmp, "m.vtk"), "--input", poly, "--json"], 10 * args.timeout)
                    report = json.loads(m["stdout"])
                    q = report["quality"]
                    rec.update(criteria=report["criteria"], min_angle=q["min_angle"], max_angle=q["max_angle"],
                               sj=q.get("quad_scaled_jacobian_min"), quads=report["elements"]["quad"],
                               elements=report["mesh"]["elements"])
                log.write(json.dumps(rec) + "\n")
                log.flush()


def summary(args):
    cases = [json.loads(line) for line in open(args.log)]
    failed = 0
    for c in cases:
        problems = []
        if c["exit"] != 0:
            problems.append(f"exit {c['exit']}: {c.get('message', '')}")
        else:
            problems += [f"{k} failed" for k, ok in c["criteria"].items() if not ok]
            floor = min(args.min_angle, c["input_angle"] / 2)
            if c["min_angle"] < floor - 1e-9:
                problems.append(f"min angle {c['min_angle']:.2f} < {floor:.2f}")
            if c["sj"] is not None and c["sj"] < args.min_sj:
                problems.append(f"quad SJ {c['sj']:.3f} < {args.min_sj}")
        if problems:
            failed += 1
            print(f"{c['case']} [{c['opts']}] {c.get('moved', '')[:80]}: {'; '.join(problems)}")
    slowest = max(cases, key=lambda c: c["seconds"]) if cases else None
    print(f"{len(cases)} cases, {failed} below the floors or failed (min angle {args.min_angle} or half the input's, "
          f"quad SJ {args.min_sj})" + (f"; slowest {slowest['seconds']} s ({slowest['case']} [{slowest['opts']}])" if slowest else ""))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    a = sub.add_parser("atlas")
    a.add_argument("topojson")
    a.add_argument("object")
    a.add_argument("outdir")
    a.add_argument("prefix")
    g = sub.add_parser("glyphs")
    g.add_argument("outdir")
    g.add_argument("per_font", type=int)
    g.add_argument("seed", type=int)
    g.add_argument("fonts", nargs="+")
    r = sub.add_parser("run")
    r.add_argument("binary")
    r.add_argument("log")
    r.add_argument("seed", type=int)
    r.add_argument("runs_per_input", type=int)
    r.add_argument("poly_dirs", nargs="+")
    r.add_argument("--transform", action="store_true")
    r.add_argument("--options", action="append")
    r.add_argument("--timeout", type=int, default=300)
    s = sub.add_parser("summary")
    s.add_argument("log")
    s.add_argument("--min-angle", type=float, default=15.0)
    s.add_argument("--min-sj", type=float, default=0.3)
    args = ap.parse_args()
    {"atlas": atlas, "glyphs": glyphs, "run": run, "summary": summary}[args.command](args)


if __name__ == "__main__":
    main()
