#!/usr/bin/python3
"""Each region of each multi-region input's mesh, judged by meshcheck.py on its own.

    /usr/bin/python3 tests/regions/check_regions.py MIXQUAD_BIN SOURCE_DIR SHARED_DIR ["-s 5" ...]

For every data/regions/*.poly and option set: mixquad writes a legacy VTK (with its `region`
cell data); then, per region label, the cells of that label are written as an OFF file and
the label's part of the domain as a .poly (the faces carrying the label, found here with
shapely from the loops, the hole points and the regional attributes, independently of
mixquad), and meshcheck.py must accept the pair: closed outline on the interfaces, coverage,
fidelity, features, nothing outside. Exit 0 when every region of every mesh passes.
"""
import json
import os
import subprocess
import sys
import tempfile

try:
    import meshio
    import numpy as np
    import shapely.geometry
    import shapely.ops
except ImportError as missing:
    print(f"regions: skipped ({missing})")
    sys.exit(77)


def read_poly(path):
    """Loops (lists of (x, y)), hole points and seeds (x, y, label) of a .poly file."""
    rows = [l.split("#")[0].split() for l in open(path)]
    rows = [r for r in rows if r]
    nv = int(rows[0][0])
    pts = {int(r[0]): (float(r[1]), float(r[2])) for r in rows[1:1 + nv]}
    ns = int(rows[1 + nv][0])
    succ = {int(r[1]): int(r[2]) for r in rows[2 + nv:2 + nv + ns]}
    at = 2 + nv + ns
    nh = int(rows[at][0]) if at < len(rows) else 0
    holes = [(float(r[1]), float(r[2])) for r in rows[at + 1:at + 1 + nh]]
    at += 1 + nh
    nr = int(rows[at][0]) if at < len(rows) else 0
    seeds = [(float(r[1]), float(r[2]), int(float(r[3]))) for r in rows[at + 1:at + 1 + nr]]
    seen, loops = set(), []
    for a in succ:
        if a in seen:
            continue
        loop, v = [], a
        while v not in seen:
            seen.add(v)
            loop.append(pts[v])
            v = succ[v]
        loops.append(loop)
    return loops, holes, seeds


def labelled_faces(loops, holes, seeds):
    """{label: shapely geometry} of the domain's faces, by Triangle's rules and the seeds."""
    polys = [shapely.geometry.Polygon(l) for l in loops]
    parent = []
    for k, p in enumerate(polys):
        around = [j for j, q in enumerate(polys) if j != k and q.contains(p)]
        parent.append(min(around, key=lambda j: polys[j].area) if around else -1)
    faces = []
    for k, p in enumerate(polys):
        children = [polys[c] for c in range(len(polys)) if parent[c] == k]
        faces.append(p.difference(shapely.ops.unary_union(children)) if children else p)
    depth = []
    for k in range(len(polys)):
        d, j = 0, parent[k]
        while j >= 0:
            d, j = d + 1, parent[j]
        depth.append(d)
    label = {}
    for k, f in enumerate(faces):
        pts = lambda items: [q for q in items if f.contains(shapely.geometry.Point(q[0], q[1]))]
        seeded = pts(seeds)
        if pts(holes):
            continue
        if seeded:
            label.setdefault(seeded[0][2], []).append(f)
        elif holes or depth[k] % 2 == 0:
            label.setdefault(0, []).append(f)
    return {l: shapely.ops.unary_union(fs) for l, fs in label.items()}


def write_region_poly(path, geometry):
    polygons = list(geometry.geoms) if hasattr(geometry, "geoms") else [geometry]
    rings, holes = [], []
    for p in polygons:
        rings.append(list(p.exterior.coords)[:-1])
        for interior in p.interiors:
            rings.append(list(interior.coords)[:-1])
            # The hole is the part of the ring's inside next to the ring (islands of this label
            # may lie further in, with more holes inside them).
            gap = shapely.geometry.Polygon(interior).difference(geometry)
            parts = list(gap.geoms) if hasattr(gap, "geoms") else [gap]
            ring = shapely.geometry.LinearRing(interior.coords)
            holes.append(min(parts, key=lambda g: g.exterior.distance(ring)).representative_point())
    lines, segs, base = [], [], 0
    points = [q for r in rings for q in r]
    lines.append(f"{len(points)} 2 0 0")
    lines += [f"{i + 1} {x!r} {y!r}" for i, (x, y) in enumerate(points)]
    for r in rings:
        segs += [(base + k + 1, base + (k + 1) % len(r) + 1) for k in range(len(r))]
        base += len(r)
    lines.append(f"{len(segs)} 0")
    lines += [f"{i + 1} {a} {b}" for i, (a, b) in enumerate(segs)]
    lines.append(f"{len(holes)}")
    lines += [f"{i + 1} {h.x!r} {h.y!r}" for i, h in enumerate(holes)]
    open(path, "w").write("\n".join(lines) + "\n")


def write_off(path, points, cells):
    used = sorted({n for c in cells for n in c})
    index = {n: i for i, n in enumerate(used)}
    lines = ["OFF", f"{len(used)} {len(cells)} 0"]
    lines += [f"{points[n][0]!r} {points[n][1]!r} 0" for n in used]
    lines += [f"{len(c)} " + " ".join(str(index[n]) for n in c) for c in cells]
    open(path, "w").write("\n".join(lines) + "\n")


def judge_regions(vtk, poly, meshcheck, tmp):
    """meshcheck.py's --json reports of each region label's cells in the VTK mesh against that
    label's part of the domain of POLY: {label: report}; a ValueError when the mesh's labels
    are not the domain's."""
    faces = labelled_faces(*read_poly(poly))
    mesh = meshio.read(vtk)
    cells, labels = [], []
    # A mesh of one unlabelled region carries no region data: every cell is label 0.
    regions = mesh.cell_data.get("region", [np.zeros(len(b.data), dtype=int) for b in mesh.cells])
    for block, region in zip(mesh.cells, regions):
        cells += [list(c) for c in block.data]
        labels += [int(v) for v in np.ravel(region)]
    if set(labels) != set(faces):
        raise ValueError(f"labels {sorted(set(labels))}, expected {sorted(faces)}")
    reports = {}
    for label, geometry in sorted(faces.items()):
        write_region_poly(os.path.join(tmp, "region.poly"), geometry)
        write_off(os.path.join(tmp, "region.off"), mesh.points, [c for c, l in zip(cells, labels) if l == label])
        run = subprocess.run(["/usr/bin/python3", meshcheck, os.path.join(tmp, "region.off"), "--input",
                              os.path.join(tmp, "region.poly"), "--domain", "holes", "--json"],
                             capture_output=True, text=True)
        reports[label] = json.loads(run.stdout)
    return reports


def main():
    binary, source, shared = sys.argv[1:4]
    option_sets = sys.argv[4:] or ["-s 2", "-s 5", "-a 2 -s 4"]
    meshcheck = os.path.join(shared, "tools", "meshcheck.py")
    if not os.path.isfile(meshcheck):
        print(f"regions: skipped (no {meshcheck})")
        return 77
    folder = os.path.join(source, "data", "regions")
    inputs = sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".poly"))
    failed = checked = 0
    with tempfile.TemporaryDirectory() as tmp:
        for poly in inputs:
            for options in option_sets:
                base = os.path.join(tmp, "mesh")
                subprocess.run([binary, "-p", poly, "-u", base, "-v", "--quiet", *options.split()], check=True)
                name = f"{os.path.basename(poly)} [{options}]"
                try:
                    reports = judge_regions(base + ".vtk", poly, meshcheck, tmp)
                except ValueError as e:
                    print(f"FAIL {name}: {e}")
                    failed += 1
                    continue
                for label, report in reports.items():
                    checked += 1
                    bad = [k for k, v in report["criteria"].items() if not v]
                    if bad:
                        failed += 1
                        print(f"FAIL {name} region {label}: {', '.join(bad)}")
    print(f"regions: {checked} region meshes checked, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
