#!/usr/bin/python3
"""Writes the robustness inputs in data/robustness/ (deterministic; re-run to regenerate).

Each is a valid domain that plain floating point misjudges: near-collinear chains a few ulps
off a line, a 1e9 offset, a 1e-9 scale, a slit a few ulps wide, loops 1e-12 from touching.
"""
import math, os, sys

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "robustness")


ulp = math.ulp


def write(name, comment, loops):
    pts, segs = [], []
    for loop in loops:
        base = len(pts)
        pts += loop
        segs += [(base + i, base + (i + 1) % len(loop)) for i in range(len(loop))]
    with open(os.path.join(OUT, name), "w") as f:
        f.write(f"# {name}: {comment}\n# written by scripts/gen_robustness_inputs.py\n")
        f.write(f"{len(pts)} 2 0 0\n")
        for i, (x, y) in enumerate(pts):
            f.write(f"{i + 1} {x!r} {y!r}\n")
        f.write(f"{len(segs)} 0\n")
        for i, (a, b) in enumerate(segs):
            f.write(f"{i + 1} {a + 1} {b + 1}\n")
        f.write("0\n")


def main():
    os.makedirs(OUT, exist_ok=True)
    # A chain along y = 0.3 x + 0.1 whose vertices sit 0..3 ulps above or below the line.
    chain = []
    for i in range(1, 40):
        x = i / 40.0
        y = 0.3 * x + 0.1
        chain.append((x, y + (i % 4 - 1.5) * 2 * ulp(y)))
    write("near_collinear_ulps.poly", "a 39-vertex chain within 3 ulps of a straight line",
          [[(0.0, 0.0), (1.0, 0.0), (1.0, 0.4)] + list(reversed(chain)) + [(0.0, 0.1)]])
    # The unit square with a hole, offset by 1e9: ulp(1e9) is 1.2e-7.
    o = 1e9
    write("offset_1e9.poly", "a square with a hole 1e9 from the origin; details at 1e-3",
          [[(o, o), (o + 1, o), (o + 1, o + 1), (o, o + 1)],
           [(o + 0.4, o + 0.4), (o + 0.4, o + 0.401), (o + 0.6, o + 0.401), (o + 0.6, o + 0.4)]])
    # The same at 1e-9 scale.
    s = 1e-9
    write("scale_1e-9.poly", "a square with a thin hole, 1e-9 across",
          [[(0, 0), (s, 0), (s, s), (0, s)], [(0.4 * s, 0.4 * s), (0.4 * s, 0.401 * s), (0.6 * s, 0.401 * s), (0.6 * s, 0.4 * s)]])
    # A slit 4 ulps wide cut into a square from its right side.
    y0 = 0.5
    w = 4 * ulp(y0)
    write("slit_ulps.poly", "a slit 4 ulps wide reaching into a square from its right side",
          [[(0, 0), (1, 0), (1, y0), (0.3, y0), (0.3, y0 + w), (1, y0 + w), (1, 1), (0, 1)],
           [(0.1, 0.2), (0.1, 0.3), (0.2, 0.3), (0.2, 0.2)]])
    # Two holes 1e-12 apart along a whole side (a channel 4500 ulps wide), and a triangular
    # hole whose vertex stands 1e-12 above the outer edge.
    g = 1e-12
    write("nearly_touching.poly", "two holes 1e-12 apart along a side; a hole vertex 1e-12 from the outer edge",
          [[(0, 0), (1, 0), (1, 1), (0, 1)],
           [(0.2, 0.3), (0.2, 0.8), (0.5, 0.8), (0.5, 0.3)],
           [(0.5 + g, 0.3), (0.5 + g, 0.8), (0.8, 0.8), (0.8, 0.3)],
           [(0.5, g), (0.4, 0.1), (0.6, 0.1)]])
    # Two triangular holes, the tip of one two ulps beside the middle of the other's edge (the
    # near_touching_holes family of tests/robustness/test_predicate_families.cpp, cases 160 and
    # 79): the tip's foot on that edge is a node, constructed two ulps from the tip's own walls.
    write("tip_2ulps_from_edge.poly", "a hole's tip 1.9 ulps beside another hole's edge",
          [[(0, 0), (1, 0), (1, 1), (0, 1)],
           [(0.35, 0.35), (0.5910327197452363, 0.2836431765964166), (0.5872461086840102, 0.5336144981048467)],
           [(0.4686230543420048, 0.4418072490524237), (0.42529542516677704, 0.6611761542100462),
            (0.26713135271077015, 0.5387664888068149)]])
    write("tip_2ulps_from_edge_offset_9.poly", "a hole's tip 2.1 ulps beside another hole's edge, at 9 from the origin",
          [[(9, 9), (10, 9), (10, 10), (9, 10)],
           [(9.35, 9.35), (9.53725350966511, 9.184361468498121), (9.643835517200682, 9.410503626597153)],
           [(9.49691775860034, 9.38025181329858), (9.554527179935798, 9.59631003363142),
            (9.358636835135345, 9.55597428256665)]])
    # The same at 1e4 (case 210): with exact constructions, a gap cell 1.7 ulps thin whose
    # centroid rounds onto the wall.
    write("tip_2ulps_from_edge_offset_1e4.poly", "a hole's tip 1.7 ulps beside another hole's edge, at 1e4",
          [[(9999, 9999), (10000, 9999), (10000, 10000), (9999, 10000)],
           [(9999.3500000000004, 9999.3500000000004), (9999.58551277267, 9999.4338673590228),
            (9999.4390565316608, 9999.636476760259)],
           [(9999.3945282658278, 9999.4932383801315), (9999.233229269541, 9999.6481016546586),
            (9999.173858248434, 9999.4571171478183)]])
    return 0


if __name__ == "__main__":
    sys.exit(main())
