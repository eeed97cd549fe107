#!/usr/bin/python3
"""Converts Triangle .poly files of closed loops into GeoJSON: one Feature whose MultiPolygon
has a polygon per outer loop, its interior rings the loops directly inside it (by nesting,
as mixquad reads both). Each ring keeps the loop's first vertex and walking direction, and the
loops keep mixquad's order (segments in file order) where nesting allows, so that mixquad
meshes the .poly and the .geojson alike.

usage: poly_to_geojson.py INPUT.poly... --out DIR   (writes DIR/NAME.geojson)
"""
import argparse
import json
import os
import sys


def data_lines(path):
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                yield line.split()


def read_poly(path):
    """Points (by file number) and segments, as the file has them."""
    lines = data_lines(path)
    n, dim, attributes, markers = (int(v) for v in next(lines)[:4])
    if dim != 2:
        sys.exit(f"{path}: dimension {dim}, expected 2")
    points = {}
    for _ in range(n):
        fields = next(lines)
        points[int(fields[0])] = (float(fields[1]), float(fields[2]))
    m = int(next(lines)[0])
    segments = [(int(f[1]), int(f[2])) for f in (next(lines) for _ in range(m))]
    holes = next(lines, ["0"])
    if int(holes[0]) > 0:
        print(f"{path}: warning: its hole points are dropped (GeoJSON holes are rings)", file=sys.stderr)
    return points, segments


def loops_in_file_order(segments):
    """mixquad's loop walk: each loop starts at the first unvisited segment's first vertex."""
    at = {}
    for s, (a, b) in enumerate(segments):
        at.setdefault(a, []).append(s)
        at.setdefault(b, []).append(s)
    if any(len(v) != 2 for v in at.values()):
        sys.exit("the segments do not form closed loops")
    visited = [False] * len(segments)
    loops = []
    for s, (start, v) in enumerate(segments):
        if visited[s]:
            continue
        visited[s] = True
        loop, current = [start], s
        while v != start:
            loop.append(v)
            pair = at[v]
            current = pair[1] if pair[0] == current else pair[0]
            visited[current] = True
            a, b = segments[current]
            v = b if a == v else a
        loops.append(loop)
    return loops


def inside(point, ring):
    """Even-odd test of a point against a ring of (x, y)."""
    x, y = point
    result = False
    for (x1, y1), (x2, y2) in zip(ring, ring[1:] + ring[:1]):
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            result = not result
    return result


def polygons(rings):
    """Groups rings by nesting depth: even depths are outer rings, odd ones their holes."""
    parents = []
    for k, ring in enumerate(rings):
        around = [j for j, other in enumerate(rings) if j != k and inside(ring[0], other)]
        parents.append(around)
    depth = [len(p) for p in parents]
    grouped = {}
    for k in range(len(rings)):
        if depth[k] % 2 == 0:
            grouped.setdefault(k, [k])
        else:
            parent = max(parents[k], key=lambda j: depth[j])  # the innermost loop around it
            grouped.setdefault(parent, [parent]).append(k)
    return [[close(rings[k]) for k in members] for _, members in sorted(grouped.items())]


def close(ring):
    return [list(p) for p in ring] + [list(ring[0])]


def convert(path):
    points, segments = read_poly(path)
    rings = [[points[v] for v in loop] for loop in loops_in_file_order(segments)]
    name = os.path.splitext(os.path.basename(path))[0]
    return {"type": "FeatureCollection", "features": [{
        "type": "Feature",
        "properties": {"name": name, "converted_from": os.path.basename(path)},
        "geometry": {"type": "MultiPolygon", "coordinates": polygons(rings)},
    }]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("inputs", nargs="+")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for path in args.inputs:
        target = os.path.join(args.out, os.path.splitext(os.path.basename(path))[0] + ".geojson")
        with open(target + ".tmp", "w", encoding="utf-8") as f:
            json.dump(convert(path), f, separators=(",", ":"))
            f.write("\n")
        os.replace(target + ".tmp", target)
        print(target)


if __name__ == "__main__":
    main()
