#!/usr/bin/python3
"""Each region of each multi-region input's mesh, judged by meshcheck.py on its own.

    /usr/bin/python3 tests/regions/check_regions.py MIXQUAD_BIN SOURCE_DIR SHARED_DIR ["-s 5" ...]

For every data/regions/*.poly and option set: mixquad writes a legacy VTK (with its `region`
cell data); then each face of the domain (found here with shapely's polygonize from the
segments, which may meet at T- and X-junctions, the hole points and the regional attributes,
independently of mixquad) takes the cells whose centroid it holds, which must all carry its
label; those cells are written as an OFF file and the face as a .poly, and meshcheck.py must
accept the pair: closed outline on the interfaces, coverage, fidelity, features, nothing
outside. Every cell must lie in a face. Exit 0 when every face of every mesh passes.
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
    import shapely.vectorized
except ImportError as missing:
    print(f"regions: skipped ({missing})")
    sys.exit(77)


def read_sections(path):
    """Points {number: (x, y)}, segments (number pairs), hole points and seeds (x, y, label)
    of a .poly file."""
    rows = [l.split("#")[0].split() for l in open(path)]
    rows = [r for r in rows if r]
    nv = int(rows[0][0])
    pts = {int(r[0]): (float(r[1]), float(r[2])) for r in rows[1:1 + nv]}
    ns = int(rows[1 + nv][0])
    segments = [(int(r[1]), int(r[2])) for r in rows[2 + nv:2 + nv + ns]]
    at = 2 + nv + ns
    nh = int(rows[at][0]) if at < len(rows) else 0
    holes = [(float(r[1]), float(r[2])) for r in rows[at + 1:at + 1 + nh]]
    at += 1 + nh
    nr = int(rows[at][0]) if at < len(rows) else 0
    seeds = [(float(r[1]), float(r[2]), int(float(r[3]))) for r in rows[at + 1:at + 1 + nr]]
    return pts, segments, holes, seeds


def read_poly(path):
    """Loops (lists of (x, y)), hole points and seeds (x, y, label) of a .poly file whose
    segments run head to tail around loops."""
    pts, segments, holes, seeds = read_sections(path)
    succ = dict(segments)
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


def read_pslg(path):
    """Segments (pairs of (x, y)), hole points and seeds of a .poly file, whose segments may
    meet at junctions."""
    pts, segments, holes, seeds = read_sections(path)
    return [(pts[a], pts[b]) for a, b in segments], holes, seeds


def labelled_faces(segments, holes, seeds):
    """[(face, label)] of the domain, by Triangle's rules and the seeds: the faces of the
    segments' plane graph (shapely's polygonize); without hole points, faces nested in an odd
    number of others are holes unless seeded; a face holding a hole point is removed."""
    faces = list(shapely.ops.polygonize([shapely.geometry.LineString(s) for s in segments]))
    shells = [shapely.geometry.Polygon(f.exterior) for f in faces]
    out = []
    for k, f in enumerate(faces):
        inside = lambda items: [q for q in items if f.contains(shapely.geometry.Point(q[0], q[1]))]
        if inside(holes):
            continue
        seeded = inside(seeds)
        inner = f.representative_point()
        depth = sum(1 for j, shell in enumerate(shells) if j != k and shell.contains(inner))
        if seeded:
            out.append((f, seeded[0][2]))
        elif holes or depth % 2 == 0:
            out.append((f, 0))
    return out


def write_region_poly(path, face):
    """One face (a polygon with holes) as a .poly, a hole point inside each hole ring."""
    rings = [list(face.exterior.coords)[:-1]] + [list(r.coords)[:-1] for r in face.interiors]
    holes = [shapely.geometry.Polygon(r).representative_point() for r in face.interiors]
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
    """meshcheck.py's --json reports of the VTK mesh's cells in each face of the domain of
    POLY (a cell is in the face holding its centroid), judged against that face alone:
    {"face K (label L)": report}; a ValueError when a cell lies in no face or carries another
    face's label, or the mesh's labels are not the domain's."""
    faces = labelled_faces(*read_pslg(poly))
    mesh = meshio.read(vtk)
    cells, labels = [], []
    # A mesh of one unlabelled region carries no region data: every cell is label 0.
    regions = mesh.cell_data.get("region", [np.zeros(len(b.data), dtype=int) for b in mesh.cells])
    for block, region in zip(mesh.cells, regions):
        cells += [list(c) for c in block.data]
        labels += [int(v) for v in np.ravel(region)]
    if set(labels) != {label for _, label in faces}:
        raise ValueError(f"labels {sorted(set(labels))}, expected {sorted({label for _, label in faces})}")
    xy = mesh.points[:, :2]
    centroids = np.array([xy[c].mean(axis=0) for c in cells])
    labels = np.array(labels)
    placed = np.zeros(len(cells), dtype=bool)
    reports = {}
    for k, (face, label) in enumerate(faces):
        mine = shapely.vectorized.contains(face, centroids[:, 0], centroids[:, 1])
        if np.any(labels[mine] != label):
            raise ValueError(f"face {k} (label {label}) holds cells labelled {sorted(set(labels[mine]) - {label})}")
        placed |= mine
        write_region_poly(os.path.join(tmp, "region.poly"), face)
        write_off(os.path.join(tmp, "region.off"), mesh.points, [c for c, m in zip(cells, mine) if m])
        run = subprocess.run(["/usr/bin/python3", meshcheck, os.path.join(tmp, "region.off"), "--input",
                              os.path.join(tmp, "region.poly"), "--domain", "holes", "--json"],
                             capture_output=True, text=True)
        reports[f"face {k} (label {label})"] = json.loads(run.stdout)
    if not np.all(placed):
        raise ValueError(f"{int(np.count_nonzero(~placed))} cells lie in no face of the domain")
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
                for face, report in reports.items():
                    checked += 1
                    bad = [k for k, v in report["criteria"].items() if not v]
                    if bad:
                        failed += 1
                        print(f"FAIL {name} {face}: {', '.join(bad)}")
    print(f"regions: {checked} face meshes checked, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
