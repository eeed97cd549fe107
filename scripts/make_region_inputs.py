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

- grid_3x3.poly: 3 x 3 touching squares labelled 1..9, meeting at X-junctions.
- stator_slots.poly: an annulus with six slots open to the bore and closed by its circle
  (T-junctions); iron, copper and air labelled.
- neighbours.poly: three countries sharing bent borders that meet at a triple point, a lake
  in one (a hole point), turned off the axes; neighbours.geojson, the same countries as
  GeoJSON polygons sharing their borders.

Shapely finds a point inside the rotor's iron; every other seed is placed by construction.
"""
import math
import os
import sys

import shapely.geometry

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "regions"))
from check_regions import labelled_faces, read_poly, read_pslg  # noqa: E402  (the region tools' .poly readers)
OUT = os.path.join(HERE, "..", "data", "regions")


def write_pslg(path, header, points, segments, holes, seeds):
    """points: (x, y); segments: 0-based index pairs; holes: (x, y); seeds: (x, y, label, max_area)."""
    lines = [f"# {h}" for h in header]
    lines.append(f"{len(points)} 2 0 0")
    lines += [f"{i + 1} {x!r} {y!r}" for i, (x, y) in enumerate(points)]
    lines.append(f"{len(segments)} 0")
    lines += [f"{i + 1} {a + 1} {b + 1}" for i, (a, b) in enumerate(segments)]
    lines.append(f"{len(holes)}")
    lines += [f"{i + 1} {x!r} {y!r}" for i, (x, y) in enumerate(holes)]
    lines.append(f"{len(seeds)}")
    lines += [f"{i + 1} {x!r} {y!r} {label} {area!r}" for i, (x, y, label, area) in enumerate(seeds)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_poly(path, header, loops, holes, seeds):
    """loops: lists of (x, y); holes: (x, y); seeds: (x, y, label, max_area)."""
    points = [p for loop in loops for p in loop]
    segments = []
    base = 0
    for loop in loops:
        n = len(loop)
        segments += [(base + k, base + (k + 1) % n) for k in range(n)]
        base += n
    write_pslg(path, header, points, segments, holes, seeds)


class Drawing:
    """Points (merged by exact coordinates) and the segments between them."""

    def __init__(self):
        self.points, self.segments, self.index = [], [], {}

    def point(self, p):
        if p not in self.index:
            self.index[p] = len(self.points)
            self.points.append(p)
        return self.index[p]

    def polyline(self, pts, closed=False):
        ids = [self.point(p) for p in pts]
        if closed:
            ids.append(ids[0])
        self.segments += list(zip(ids, ids[1:]))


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


def grid_3x3():
    d = Drawing()
    for k in range(4):
        d.polyline([(float(i), float(k)) for i in range(4)])
        d.polyline([(float(k), float(i)) for i in range(4)])
    seeds = [(i + 0.5, j + 0.5, 1 + i + 3 * j, -1.0) for j in range(3) for i in range(3)]
    write_pslg(os.path.join(OUT, "grid_3x3.poly"),
               ["grid_3x3: a square of 3 x 3 touching unit squares on lattice lines, labels 1..9; four",
                "X-junctions inside and eight T-junctions on the outline",
                "written by scripts/make_region_inputs.py for mixquad"],
               d.points, d.segments, [], seeds)


def stator_slots():
    """An annulus (radii 5 and 10) with six slots cut into the iron from the bore, each closed
    by the bore's own circle: the slot sides meet it at T-junctions."""
    d = Drawing()
    n, slots, half = 96, 6, 3  # bore vertices, slots, half a slot's width in bore steps
    polar = lambda r, k: (round(r * math.cos(2 * math.pi * k / n), 12), round(r * math.sin(2 * math.pi * k / n), 12))
    d.polyline([polar(10.0, k) for k in range(n)], closed=True)
    d.polyline([polar(5.0, k) for k in range(n)], closed=True)
    seeds = [(0.0, 0.0, 3, -1.0), (*polar(9.0, n // (2 * slots)), 1, -1.0)]
    for s in range(slots):
        k = s * n // slots
        a, b = k - half, k + half
        d.polyline([polar(5.0, a), polar(6.2, a), polar(7.5, a)] + [polar(7.5, j) for j in range(a + 1, b)] +
                   [polar(7.5, b), polar(6.2, b), polar(5.0, b)])
        seeds.append((*polar(6.5, k), 2, -1.0))
    write_pslg(os.path.join(OUT, "stator_slots.poly"),
               ["stator_slots: an annulus of iron (label 1) with six copper slots (label 2) open to the bore",
                "(air, label 3) and closed by the bore's circle, whose sides meet it at T-junctions",
                "written by scripts/make_region_inputs.py for mixquad"],
               d.points, d.segments, [], seeds)


def neighbours():
    """Three countries sharing bent borders that meet at a triple point, one with a lake (a
    hole point), turned 17 degrees off the axes."""
    d = Drawing()
    th = math.radians(17.0)
    turn = lambda p: (round(p[0] * math.cos(th) - p[1] * math.sin(th), 12),
                      round(p[0] * math.sin(th) + p[1] * math.cos(th), 12))
    outline = [(0, 0), (4, 0), (8, 0), (8, 3), (8, 6), (4, 6), (0, 6), (0, 3)]
    d.polyline([turn(p) for p in outline], closed=True)
    # A border from the bottom to the top, bent, and one from the left side to its middle.
    d.polyline([turn(p) for p in [(4, 0), (4.6, 1.2), (3.7, 2.1), (4.2, 3.0), (3.6, 4.4), (4, 6)]])
    d.polyline([turn(p) for p in [(0, 3), (1.1, 3.4), (2.3, 2.7), (4.2, 3.0)]])
    d.polyline([turn(p) for p in [(5.5, 2.5), (6.6, 2.2), (7.0, 3.6), (5.9, 4.1)]], closed=True)
    seeds = [(*turn((1.0, 1.0)), 1, -1.0), (*turn((1.0, 5.0)), 2, -1.0), (*turn((6.0, 1.0)), 3, 0.05)]
    write_pslg(os.path.join(OUT, "neighbours.poly"),
               ["neighbours: three countries (labels 1, 2, 3; the third with a size bound) sharing bent borders",
                "that meet at a T-junction inside and end on the outline at T-junctions; a lake (hole point)",
                "in the third; turned 17 degrees off the axes",
                "written by scripts/make_region_inputs.py for mixquad"],
               d.points, d.segments, [turn((6.3, 3.1))], seeds)


def neighbours_geojson():
    """neighbours.poly's countries as GeoJSON polygons sharing their borders (the faces, by
    shapely, each with its seed's label; the lake an interior ring)."""
    import json
    features = []
    for face, label in labelled_faces(*read_pslg(os.path.join(OUT, "neighbours.poly"))):
        rings = [list(face.exterior.coords)] + [list(r.coords) for r in face.interiors]
        features.append({"type": "Feature", "properties": {"region": label},
                         "geometry": {"type": "Polygon", "coordinates": [[list(p) for p in r] for r in rings]}})
    with open(os.path.join(OUT, "neighbours.geojson"), "w") as f:
        json.dump({"type": "FeatureCollection", "features": features}, f, indent=1)
        f.write("\n")


def main():
    shared = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "shared")
    os.makedirs(OUT, exist_ok=True)
    nested_rings()
    squares_in_square()
    lattice_inserts()
    rotor_bars(shared)
    grid_3x3()
    stator_slots()
    neighbours()
    neighbours_geojson()


if __name__ == "__main__":
    main()
