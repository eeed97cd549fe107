#!/usr/bin/python3
"""Writes the multi-region inputs of data/regions/ (Triangle .poly with regional attributes).

    /usr/bin/python3 scripts/make_region_inputs.py [SHARED_DIR]

- lonso.poly: MixedQuadTree's own sample (LGPL-3.0), unchanged but for a header: an L-shape
  with a hexagonal interface loop and two regional attributes.
- nested_rings.poly: five concentric 40-gons turned by different angles, the innermost a
  hole; the four rings between them labelled 1, 2, 1, 2 from the outside in.
- rotor_bars.poly: the shared corpus's quarter rotor (Gmsh demo machine.geo, GPL-2.0-or-later)
  with its eight bar slots made copper regions (label 2) instead of holes; the iron is label 1.
- lattice_inserts.poly: square inserts on lattice lines (so quadtree cells meet their sides
  from both regions), nested three deep, one with a size bound.
- squares_in_square.poly: a square plate holding a 3 x 3 array of square inserts off the
  lattice, labelled 1..9, the plate 10, one insert's corner a vertex of degree 2 at 1e-3 of
  its neighbour (a small feature next to an interface).

Shapely finds a point inside the rotor's iron; every other seed is placed by construction.
"""
import math
import os
import sys

import shapely.geometry

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "regions"))
from check_regions import read_poly  # noqa: E402  (the one .poly reader of the region tools)
OUT = os.path.join(HERE, "..", "data", "regions")


def write_poly(path, header, loops, holes, seeds):
    """loops: lists of (x, y); holes: (x, y); seeds: (x, y, label, max_area)."""
    points = [p for loop in loops for p in loop]
    lines = [f"# {h}" for h in header]
    lines.append(f"{len(points)} 2 0 0")
    lines += [f"{i + 1} {x!r} {y!r}" for i, (x, y) in enumerate(points)]
    segments = []
    base = 0
    for loop in loops:
        n = len(loop)
        segments += [(base + k + 1, base + (k + 1) % n + 1) for k in range(n)]
        base += n
    lines.append(f"{len(segments)} 0")
    lines += [f"{i + 1} {a} {b}" for i, (a, b) in enumerate(segments)]
    lines.append(f"{len(holes)}")
    lines += [f"{i + 1} {x!r} {y!r}" for i, (x, y) in enumerate(holes)]
    lines.append(f"{len(seeds)}")
    lines += [f"{i + 1} {x!r} {y!r} {label} {area!r}" for i, (x, y, label, area) in enumerate(seeds)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def circle(radius, n, phase):
    return [(radius * math.cos(phase + 2 * math.pi * k / n), radius * math.sin(phase + 2 * math.pi * k / n))
            for k in range(n)]


def nested_rings():
    radii = [5.0, 4.0, 3.0, 2.0, 1.0]
    loops = [circle(r, 40, 0.1 * i + 0.013) for i, r in enumerate(radii)]
    seeds = [(0.5 * (radii[i] + radii[i + 1]), 0.0, 1 + i % 2, -1.0) for i in range(4)]
    write_poly(os.path.join(OUT, "nested_rings.poly"),
               ["nested_rings: five concentric 40-gons, the innermost a hole; rings labelled 1, 2, 1, 2 outside in",
                "written by scripts/make_region_inputs.py for mixquad"],
               loops, [(0.0, 0.0)], seeds)


def squares_in_square():
    plate = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)]
    loops = [plate]
    seeds = [(0.5, 0.5, 10, -1.0)]
    for j in range(3):
        for i in range(3):
            x0, y0 = 1.17 + 2.9 * i, 1.23 + 2.9 * j
            square = [(x0, y0), (x0 + 2.1, y0), (x0 + 2.1, y0 + 2.1), (x0, y0 + 2.1)]
            if i == 1 and j == 1:
                square.insert(1, (x0 + 1e-3, y0))  # a vertex 1e-3 from its neighbour
            loops.append(square)
            seeds.append((x0 + 1.05, y0 + 1.05, 1 + i + 3 * j, -1.0))
    write_poly(os.path.join(OUT, "squares_in_square.poly"),
               ["squares_in_square: a plate (label 10) holding 3 x 3 square inserts off the lattice, labels 1..9",
                "written by scripts/make_region_inputs.py for mixquad"],
               loops, [], seeds)


def lattice_inserts():
    plate = [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)]
    inserts = [(1, 1, 2), (5, 1, 2), (1, 5, 2), (5, 5, 2), (5.5, 5.5, 1), (5.75, 5.75, 0.5)]
    loops = [plate] + [[(x, y), (x + a, y), (x + a, y + a), (x, y + a)] for x, y, a in inserts]
    seeds = [(0.5, 0.5, 1, -1.0), (2.0, 2.0, 2, -1.0), (6.0, 2.0, 3, -1.0), (2.0, 6.0, 2, 0.01),
             (5.25, 5.25, 4, -1.0), (5.6, 5.6, 5, -1.0), (6.0, 6.0, 6, -1.0)]
    write_poly(os.path.join(OUT, "lattice_inserts.poly"),
               ["lattice_inserts: a plate holding square inserts whose sides lie on quadtree lattice lines,",
                "one nested three deep; labels 1..6, one insert with a maximum area of 0.01",
                "written by scripts/make_region_inputs.py for mixquad"],
               loops, [], seeds)


def rotor_bars(shared):
    src = os.path.join(shared, "data", "corpus", "classic_gmsh_machine_rotor.poly")
    loops, holes, _ = read_poly(src)
    outer = max(loops, key=lambda l: shapely.geometry.Polygon(l).area)
    slots = [l for l in loops if l is not outer]
    iron = shapely.geometry.Polygon(outer, slots).representative_point()
    seeds = [(iron.x, iron.y, 1, -1.0)] + [(x, y, 2, -1.0) for x, y in holes]
    write_poly(os.path.join(OUT, "rotor_bars.poly"),
               ["rotor_bars: quarter rotor of Gmsh's demo machine.geo (F. Henrotte, GPL-2.0-or-later), via the",
                "shared corpus's classic_gmsh_machine_rotor.poly; iron label 1, the eight bar slots copper label 2",
                "written by scripts/make_region_inputs.py for mixquad"],
               loops, [], seeds)


def main():
    shared = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "shared")
    os.makedirs(OUT, exist_ok=True)
    nested_rings()
    squares_in_square()
    lattice_inserts()
    rotor_bars(shared)


if __name__ == "__main__":
    main()
