#!/usr/bin/python3
"""mixquad beside Gmsh (Debian's gmsh) on the same inputs at similar element counts: elements,
quad share, smallest and largest angle, worst quad scaled Jacobian and seconds, for the
quad-dominant mode (Gmsh: Frontal-Delaunay with simple recombination) and the all-quad mode
(Gmsh: Frontal-Delaunay with Blossom full-quad recombination). Prints a Markdown table.

    /usr/bin/python3 benchmarks/compare_gmsh.py build/mixquad [--shared ../shared] [--mode mixed|all-quad|both]

Both meshes are measured here, by the same code: corner angles of every element, a quad's
scaled Jacobian as its smallest corner sine. Gmsh's size is diagonal / 30 (the issue's
reference runs); mixquad's level (-s 2..9) is the one whose element count is nearest Gmsh's. Gmsh's seconds are its own "Done meshing 2D" wall time (no start-up);
mixquad's are its pipeline's, reading done to mesh checked.
"""
import argparse, json, math, os, re, subprocess, sys, tempfile

import meshio
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "stress"))
import families  # noqa: E402  (read_poly_loops)

INPUTS = ["glyph_A_dejavusans", "geo_switzerland_50m", "geo_greece_50m", "geo_chile_50m", "classic_gmsh_machine_rotor"]
LEVELS = range(2, 10)


def corner_measures(points, cells):
    """(elements, quads, min angle, max angle, worst quad corner sine) of polygons (node lists)."""
    worst_min, worst_max, worst_sine, quads = 180.0, 0.0, 1.0, 0
    for c in cells:
        p = points[c]
        u = np.roll(p, -1, axis=0) - p
        v = np.roll(p, 1, axis=0) - p
        cross = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
        dot = (u * v).sum(axis=1)
        angles = np.degrees(np.arctan2(np.abs(cross), dot))
        worst_min, worst_max = min(worst_min, angles.min()), max(worst_max, angles.max())
        if len(c) == 4:
            quads += 1
            worst_sine = min(worst_sine, (cross / np.linalg.norm(u, axis=1) / np.linalg.norm(v, axis=1)).min())
    return len(cells), quads, worst_min, worst_max, worst_sine


def loops_nested(loops):
    """Each loop's depth (how many loops hold its first vertex) and its parent at depth - 1."""
    def inside(pt, loop):
        x, y, odd = pt[0], pt[1], False
        for (x1, y1), (x2, y2) in zip(loop, loop[1:] + loop[:1]):
            if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
                odd = not odd
        return odd
    holders = [[j for j, other in enumerate(loops) if j != i and inside(loop[0], other)] for i, loop in enumerate(loops)]
    depth = [len(h) for h in holders]
    parent = [max(h, key=lambda j: depth[j]) if h else None for h in holders]
    return depth, parent


def write_geo(poly, geo, size, full_quad):
    loops, _ = families.read_poly_loops(poly)
    depth, parent = loops_nested(loops)
    out, point, line = [], 0, 0
    loop_ids = []
    for loop in loops:
        first = point + 1
        for x, y in loop:
            point += 1
            out.append(f"Point({point}) = {{{x!r}, {y!r}, 0, {size!r}}};")
        ids = []
        for k in range(len(loop)):
            line += 1
            out.append(f"Line({line}) = {{{first + k}, {first + (k + 1) % len(loop)}}};")
            ids.append(line)
        loop_ids.append(len(loop_ids) + 1)
        out.append(f"Curve Loop({loop_ids[-1]}) = {{{', '.join(map(str, ids))}}};")
    surface = 0
    for i in range(len(loops)):
        if depth[i] % 2:
            continue
        holes = [loop_ids[j] for j in range(len(loops)) if parent[j] == i]
        surface += 1
        out.append(f"Plane Surface({surface}) = {{{', '.join(map(str, [loop_ids[i]] + holes))}}};")
    out += ["Mesh.Algorithm = 6;", "Mesh.RecombineAll = 1;",
            f"Mesh.RecombinationAlgorithm = {3 if full_quad else 0};", "Mesh.MeshSizeExtendFromBoundary = 1;"]
    open(geo, "w").write("\n".join(out) + "\n")


def bbox_diagonal(poly):
    pts = np.array([p for loop in families.read_poly_loops(poly)[0] for p in loop])
    return float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


def run_gmsh(poly, size, full_quad, work):
    geo, msh = os.path.join(work, "g.geo"), os.path.join(work, "g.msh")
    write_geo(poly, geo, size, full_quad)
    log = subprocess.run(["gmsh", geo, "-2", "-format", "msh22", "-o", msh], capture_output=True, text=True,
                         timeout=1800).stdout
    seconds = float(re.findall(r"Done meshing 2D \(Wall ([0-9.eE+-]+)s", log)[-1])
    m = meshio.read(msh)
    cells = [c for block in m.cells if block.type in ("triangle", "quad") for c in block.data]
    return corner_measures(m.points[:, :2], cells) + (seconds,)


def run_mixquad(binary, poly, level, all_quad, work):
    report = os.path.join(work, "r.json")
    cmd = [binary, "-p", poly, "-s", str(level), "-u", os.path.join(work, "m"), "--report-json", report, "--quiet"]
    subprocess.run(cmd + (["--all-quad"] if all_quad else []), check=True, timeout=1800, capture_output=True)
    m = meshio.read(os.path.join(work, "m.vtk"))
    cells = [c for block in m.cells for c in block.data]
    return corner_measures(m.points[:, :2], cells) + (json.load(open(report))["total_seconds"],)


def row(name, level, mode, mq, gm):
    def cols(r):
        n, q, lo, hi, sj, s = r
        return f"{n} | {100.0 * q / n:.0f} % | {lo:.1f}° | {hi:.1f}° | {sj:.2f} | {s:.3f}"
    return f"| {name} | {mode} | `-s {level}` | {cols(mq)} | {cols(gm)} |"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mixquad")
    ap.add_argument("--shared", default=os.path.join(HERE, "..", "..", "shared"))
    ap.add_argument("--mode", choices=["mixed", "all-quad", "both"], default="both")
    args = ap.parse_args()
    modes = ["mixed", "all-quad"] if args.mode == "both" else [args.mode]
    print("| input | mode | mixquad level | elements | quads | min angle | max angle | quad SJ | seconds "
          "| Gmsh elements | quads | min angle | max angle | quad SJ | seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for name in INPUTS:
            poly = os.path.join(args.shared, "data", "corpus", name + ".poly")
            for mode in modes:
                all_quad = mode == "all-quad"
                gm = run_gmsh(poly, bbox_diagonal(poly) / 30.0, all_quad, work)
                # mixquad at the level whose element count is nearest Gmsh's.
                runs = {level: run_mixquad(args.mixquad, poly, level, all_quad, work) for level in LEVELS}
                level = min(runs, key=lambda l: abs(math.log(runs[l][0] / gm[0])))
                print(row(name, level, mode, runs[level], gm), flush=True)


if __name__ == "__main__":
    main()
