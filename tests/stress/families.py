"""Seeded generators of tricky input families for the stress campaign (run_stress.py).

Every generator takes a random.Random and returns (loops, note): loops is a list of closed
polylines (lists of (x, y), not repeating the first point), nested by the even-odd rule (no
hole points), and note says in a few words what was drawn. Shapes are then moved by
`similarity` (rotation, uniform scale, offset), so that edges leave the quadtree's axes and
vertices its lattice. A family of plane subdivisions returns a Pslg (points and segments
meeting at T- and X-junctions) in place of the loops.
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, "..", ".."))
SHARED_CORPUS = os.path.normpath(os.path.join(SOURCE, "..", "shared", "data", "corpus"))


def similarity(loops, rng, scale_exp=(-9, 9), max_offset_exp=9, angle=None):
    """Rotates by a random angle, scales the shape to a size of 10^U(scale_exp) and offsets it
    by nothing, a thousandth of its size, its size, or up to 10^max_offset_exp (at most 1e9)."""
    pts = [p for loop in loops for p in loop]
    cx = sum(p[0] for p in pts) / len(pts)
    cy = sum(p[1] for p in pts) / len(pts)
    size = max(max(p[0] for p in pts) - min(p[0] for p in pts), max(p[1] for p in pts) - min(p[1] for p in pts))
    th = math.radians(rng.uniform(0, 360) if angle is None else angle)
    s = 10 ** rng.uniform(*scale_exp) / size
    kind = rng.choice(["none", "small", "size", "large"])
    reach = {"none": 0.0, "small": 1e-3 * s * size, "size": s * size, "large": 10 ** max_offset_exp}[kind]
    # At most 1e9, and at most 1e9 times the shape's size (a unit square at 1e9, the issue's
    # extreme: still 4.5e6 ulps wide). Farther, a shape is a few thousand ulps wide and its
    # features tens of ulps: the lattice stops above them (Lattice::finest_resolvable_level)
    # and rounding its boundary moves more area than any checker allows.
    reach = min(reach, 1e9, 1e9 * s * size)
    ox, oy = rng.uniform(-reach, reach), rng.uniform(-reach, reach)
    c, si = math.cos(th), math.sin(th)
    out = [[(((x - cx) * c - (y - cy) * si) * s + ox, ((x - cx) * si + (y - cy) * c) * s + oy) for x, y in loop]
           for loop in loops]
    return out, f"rotated {math.degrees(th):.3f} deg, size {s * size:.3g}, offset {ox:.3g},{oy:.3g}"


def read_poly_loops(path):
    """The loops of a Triangle .poly (vertices and segments; hole points are dropped, so only
    inputs meant for the nesting rule are used)."""
    rows = []
    for raw in open(path, encoding="utf-8", errors="replace"):
        line = raw.split("#", 1)[0].strip()
        if line:
            rows.append(line.split())
    nv = int(rows[0][0])
    verts = {int(r[0]): (float(r[1]), float(r[2])) for r in rows[1:1 + nv]}
    ns = int(rows[1 + nv][0])
    nxt = {}
    for r in rows[2 + nv:2 + nv + ns]:
        nxt[int(r[1])] = int(r[2])
    loops, seen = [], set()
    for start in nxt:
        if start in seen:
            continue
        loop, v = [], start
        while v not in seen:
            seen.add(v)
            loop.append(verts[v])
            v = nxt[v]
        loops.append(loop)
    nholes = int(rows[2 + nv + ns][0]) if len(rows) > 2 + nv + ns else 0
    return loops, nholes


def corpus_files():
    files = []
    for folder in (os.path.join(SOURCE, "data"), SHARED_CORPUS):
        if os.path.isdir(folder):
            files += [os.path.join(folder, f) for f in sorted(os.listdir(folder)) if f.endswith(".poly")]
    # The 100k-vertex circle is a benchmark, not a stress case (seconds per mesh).
    return [f for f in files if "100k" not in f]


def rotated_corpus(rng):
    files = corpus_files()
    if not files:
        return square_with_holes(rng)
    for _ in range(20):
        path = rng.choice(files)
        loops, nholes = read_poly_loops(path)
        if nholes == 0:
            break
    moved, note = similarity(loops, rng)
    return moved, os.path.basename(path) + " " + note


def serpentine(rng):
    """A channel running back and forth: `runs` straight runs of length L and width w between
    walls of thickness t, starting at decimal coordinates (such as y = 85.9) that fall just
    off the quadtree's lattice lines; turned off the axes half of the time."""
    runs = rng.randint(2, 60)
    length = rng.uniform(5, 50)
    width = round(rng.uniform(0.2, 2.0), 1)
    wall = round(width * rng.uniform(0.1, 1.0), 2) or 0.05
    x0, y0 = round(rng.uniform(-100, 100), 1), round(rng.uniform(-100, 100), 1)
    pitch = width + wall
    centre = []
    for i in range(runs):
        y = y0 + width / 2 + i * pitch
        xs = (x0, x0 + length) if i % 2 == 0 else (x0 + length, x0)
        centre += [(xs[0], y), (xs[1], y)]
    loops = [offset_polyline(centre, width / 2)]
    note = f"serpentine runs={runs} length={length:.3g} width={width} wall={wall} at {x0},{y0}"
    if rng.random() < 0.5:
        loops, moved = similarity(loops, rng, scale_exp=(-3, 3))
        note += " " + moved
    return loops, note


def offset_polyline(centre, h):
    """The outline of an open polyline thickened by h on each side, with mitred corners: the
    right-hand side forward, then the left-hand side back (counter-clockwise)."""
    def normal(a, b):
        dx, dy = b[0] - a[0], b[1] - a[1]
        n = math.hypot(dx, dy)
        return (-dy / n, dx / n)  # to the left
    n = len(centre)
    left = []
    for k in range(n):
        if k == 0:
            nx, ny = normal(centre[0], centre[1])
        elif k == n - 1:
            nx, ny = normal(centre[-2], centre[-1])
        else:
            (ax, ay), (bx, by) = normal(centre[k - 1], centre[k]), normal(centre[k], centre[k + 1])
            mx, my = ax + bx, ay + by
            scale = 1.0 / (mx * ax + my * ay)  # the mitre reaches h along both normals
            nx, ny = mx * scale, my * scale
        left.append((nx * h, ny * h))
    right_side = [(c[0] - d[0], c[1] - d[1]) for c, d in zip(centre, left)]
    left_side = [(c[0] + d[0], c[1] + d[1]) for c, d in zip(centre, left)]
    return dedupe(right_side + left_side[::-1])


def dedupe(loop):
    out = []
    for p in loop:
        if not out or p != out[-1]:
            out.append(p)
    if len(out) > 1 and out[0] == out[-1]:
        out.pop()
    return out


def thin_rectangle(rng):
    aspect = 10 ** rng.uniform(1, 6)
    rect = [(0, 0), (aspect, 0), (aspect, 1), (0, 1)]
    moved, note = similarity([rect], rng, scale_exp=(-3, 3))
    return moved, f"rectangle {aspect:.3g}:1 " + note


def tapering_hole(rng):
    """A unit square far from the origin with a triangular hole whose two tips taper to far
    below the square's size (down to below one ulp of the offset)."""
    off = 10 ** rng.uniform(0, 9) * rng.choice([-1, 1])
    off2 = 10 ** rng.uniform(0, 9) * rng.choice([-1, 1])
    thick = 10 ** rng.uniform(-9, -2)
    outer = [(off, off2), (off + 1, off2), (off + 1, off2 + 1), (off, off2 + 1)]
    y = off2 + rng.uniform(0.3, 0.7)
    hole = [(off + 0.1, y), (off + rng.uniform(0.3, 0.7), y - thick), (off + 0.9, y)]
    return [outer, hole], f"tapering hole thickness {thick:.2g} at offset {off:.3g},{off2:.3g}"


def slit(rng):
    """A square with a thin slit cut in from one side, tapering to a point inside."""
    w = 10 ** rng.uniform(-9, -2)
    depth = rng.uniform(0.2, 0.9)
    y = rng.uniform(0.2, 0.8)
    loop = [(0, 0), (1, 0), (1, y - w / 2), (1 - depth, y), (1, y + w / 2), (1, 1), (0, 1)]
    moved, note = similarity([loop], rng, scale_exp=(-6, 6))
    return moved, f"slit width {w:.2g} depth {depth:.2f} " + note


def near_touching(rng):
    gap = 10 ** rng.uniform(-10, -2)
    a = [(0, 0), (1, 0), (1, 1), (0, 1)]
    shape = rng.choice(["square", "triangle", "circle"])
    if shape == "square":
        b = [(1 + gap, 0.2), (2, 0.2), (2, 0.8), (1 + gap, 0.8)]
    elif shape == "triangle":
        b = [(1 + gap, 0.5), (2, 0.1), (2, 0.9)]
    else:
        n = rng.randint(8, 64)
        b = [(1.5 + gap + 0.5 * math.cos(2 * math.pi * k / n + math.pi), 0.5 + 0.5 * math.sin(2 * math.pi * k / n + math.pi))
             for k in range(n)]
    moved, note = similarity([a, b], rng, scale_exp=(-6, 6))
    return moved, f"near-touching {shape} gap {gap:.2g} " + note


def sawtooth(rng):
    teeth = rng.randint(3, 200)
    depth = 10 ** rng.uniform(-3, 0)
    loop = [(0, -1), (1, -1)]
    for k in range(teeth, -1, -1):
        loop.append((k / teeth, 0.0))
        if k > 0:
            loop.append(((k - 0.5) / teeth, depth * rng.uniform(0.5, 1.0)))
    moved, note = similarity([dedupe(loop)], rng, scale_exp=(-6, 6))
    return moved, f"sawtooth teeth={teeth} depth={depth:.3g} " + note


def comb(rng):
    fingers = rng.randint(2, 100)
    width = rng.uniform(0.05, 0.9) / fingers
    length = rng.uniform(0.1, 3)
    loop = [(1, -0.2), (1, 0)]
    for k in range(fingers - 1, -1, -1):
        x0 = (k + 0.5) / fingers - width / 2
        loop += [(x0 + width, 0), (x0 + width, length), (x0, length), (x0, 0)]
    loop += [(0, 0), (0, -0.2)]
    moved, note = similarity([dedupe(loop)], rng, scale_exp=(-6, 6))
    return moved, f"comb fingers={fingers} width={width:.3g} length={length:.3g} " + note


def random_star(rng):
    n = rng.randint(5, 2000)
    loop = []
    for k in range(n):
        r = rng.uniform(0.2, 1.0)
        a = 2 * math.pi * (k + rng.uniform(-0.4, 0.4)) / n
        loop.append((r * math.cos(a), r * math.sin(a)))
    moved, note = similarity([loop], rng, scale_exp=(-6, 6))
    return moved, f"random star n={n} " + note


def disjoint_circles(rng, tries, radius_exp, gap_exp):
    """Up to `tries` circles in the unit square, each kept `gap` (10^U(gap_exp)) away from the
    square's sides and the circles kept before it. A generator: the caller may draw from rng
    between two circles."""
    circles = []
    for _ in range(tries):
        r = 10 ** rng.uniform(*radius_exp)
        cx, cy = rng.uniform(r, 1 - r), rng.uniform(r, 1 - r)
        gap = 10 ** rng.uniform(*gap_exp)
        if any(math.hypot(cx - x, cy - y) < r + q + gap for x, y, q in circles) or min(cx, cy, 1 - cx, 1 - cy) < r + gap:
            continue
        circles.append((cx, cy, r))
        yield cx, cy, r


def square_with_holes(rng):
    """A square with random disjoint polygonal holes, some with islands inside."""
    loops = [[(0, 0), (1, 0), (1, 1), (0, 1)]]
    for cx, cy, r in disjoint_circles(rng, rng.randint(1, 40), (-3, -0.8), (-9, -3)):
        n = rng.randint(3, 40)
        phase = rng.uniform(0, 2 * math.pi)
        loops.append([(cx + r * math.cos(phase + 2 * math.pi * k / n), cy + r * math.sin(phase + 2 * math.pi * k / n))
                      for k in range(n)])
        if rng.random() < 0.3 and n >= 4:
            ri = r * rng.uniform(0.1, 0.8)
            loops.append([(cx + ri * math.cos(2 * math.pi * k / n), cy + ri * math.sin(2 * math.pi * k / n)) for k in range(n)])
    moved, note = similarity(loops, rng, scale_exp=(-6, 6))
    return moved, f"square with {len(loops) - 1} holes and islands " + note


def nested_regions(rng):
    """A square of random disjoint regular polygons that are interfaces (a seed inside, a label)
    or holes (no seed), some holding an island: a region of its own or, unseeded, label 0.
    Returns the regional attributes too: (loops, note, seeds)."""
    loops = [[(0, 0), (1, 0), (1, 1), (0, 1)]]
    seeds = [(1e-3, 1e-3, 0)]  # the square's own region, just inside its corner
    for cx, cy, r in disjoint_circles(rng, rng.randint(1, 25), (-2.5, -0.8), (-7, -3)):
        n = rng.randint(4, 30)
        phase = rng.uniform(0, 2 * math.pi)
        loops.append([(cx + r * math.cos(phase + 2 * math.pi * k / n), cy + r * math.sin(phase + 2 * math.pi * k / n))
                      for k in range(n)])
        island = rng.random() < 0.4
        ri = r * rng.uniform(0.1, 0.5) if island else 0.0
        if island:
            loops.append([(cx + ri * math.cos(2 * math.pi * k / n), cy + ri * math.sin(2 * math.pi * k / n))
                          for k in range(n)])
        if rng.random() < 0.75:
            # Between the island and the polygon's inscribed circle, towards an edge's middle.
            rs = 0.5 * (ri + r * math.cos(math.pi / n))
            a = phase + math.pi / n
            seeds.append((cx + rs * math.cos(a), cy + rs * math.sin(a), rng.randint(1, 6)))
        if island and rng.random() < 0.5:
            seeds.append((cx, cy, rng.randint(1, 6)))
    moved, note = similarity(loops + [[(x, y) for x, y, _ in seeds]], rng, scale_exp=(-6, 6))
    moved_seeds = [(x, y, label) for (x, y), (_, _, label) in zip(moved[-1], seeds)]
    return moved[:-1], f"square with {len(loops) - 1} interfaces, holes and islands " + note, moved_seeds


def lattice_regions(rng):
    """Axis-aligned rectangles on sixteenths of the unit square (lines of the quadtree's lattice
    from level 4 on, so cells meet them from both sides), disjoint or nested, each a region with
    a label or a hole. Not moved: moving them would take them off the lattice.
    Returns the regional attributes too: (loops, note, seeds)."""
    loops = [[(0, 0), (1, 0), (1, 1), (0, 1)]]
    seeds = [(1 / 64, 1 / 64, 0)]
    boxes = []
    for _ in range(rng.randint(1, 12)):
        x0, y0 = rng.randint(1, 13), rng.randint(1, 13)
        x1, y1 = rng.randint(x0 + 1, min(x0 + 6, 15)), rng.randint(y0 + 1, min(y0 + 6, 15))
        # Strictly inside or strictly apart from every box kept (no shared sides or corners).
        inside = [b for b in boxes if b[0] < x0 and x1 < b[2] and b[1] < y0 and y1 < b[3]]
        apart = [b for b in boxes if x1 < b[0] or b[2] < x0 or y1 < b[1] or b[3] < y0]
        contains = [b for b in boxes if x0 < b[0] and b[2] < x1 and y0 < b[1] and b[3] < y1]
        if len(inside) + len(apart) + len(contains) != len(boxes) or contains:
            continue
        boxes.append((x0, y0, x1, y1))
        loops.append([(x0 / 16, y0 / 16), (x1 / 16, y0 / 16), (x1 / 16, y1 / 16), (x0 / 16, y1 / 16)])
        if rng.random() < 0.8:
            # A corner of the box just inside it, clear of the boxes that may come inside later
            # (they start a sixteenth further in).
            seeds.append(((x0 + 0.25) / 16, (y0 + 0.25) / 16, rng.randint(1, 6)))
    return loops, f"unit square with {len(loops) - 1} rectangles on sixteenths", seeds


class Pslg:
    """Points, segments (index pairs) that may meet at junctions, hole points, and the open
    polylines (lists of (x, y)) given with --constraint."""

    def __init__(self, points, segments, holes=(), constraints=()):
        self.points, self.segments, self.holes = points, segments, list(holes)
        self.constraints = list(constraints)

    def smallest_angle(self):
        """The smallest angle between neighbouring segments (constraints' too) around any
        vertex."""
        around = {}
        pairs = [(self.points[a], self.points[b]) for a, b in self.segments]
        pairs += [pq for line in self.constraints for pq in zip(line, line[1:])]
        for p, q in pairs:
            for (x, y), (x1, y1) in ((p, q), (q, p)):
                around.setdefault((x, y), []).append(math.atan2(y1 - y, x1 - x))
        best = 180.0
        for angles in around.values():
            angles.sort()
            for k, a in enumerate(angles):
                gap = math.degrees((angles[(k + 1) % len(angles)] - a) % (2 * math.pi)) if len(angles) > 1 else 360.0
                best = min(best, gap if gap > 0 else 360.0)
        return best


def junction_regions(rng):
    """A grid of m x n quadrilaterals, its inner vertices jittered and its edges bent, with
    some inner edges removed (faces merge; T-junctions appear where X-junctions were, and
    edges left dangling are removed too): each face a region with a label, or unseeded (label
    0); now and then a hole point removes a face. Returns (Pslg, note, seeds)."""
    m, n = rng.randint(1, 6), rng.randint(1, 6)
    if m * n == 1:
        m = 2
    jitter = rng.choice([0.0, 0.1, 0.2])
    removal = rng.choice([0.0, 0.2, 0.4])
    vid = lambda i, j: j * (m + 1) + i
    pts = []
    for j in range(n + 1):
        for i in range(m + 1):
            dx = rng.uniform(-jitter, jitter) if 0 < i < m else 0.0
            dy = rng.uniform(-jitter, jitter) if 0 < j < n else 0.0
            pts.append((i + dx, j + dy))
    edges = {}  # edge -> the cells beside it
    for j in range(n):
        for i in range(m):
            corners = [vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)]
            for k in range(4):
                e = tuple(sorted((corners[k], corners[(k + 1) % 4])))
                edges.setdefault(e, []).append((i, j))
    cells = {(i, j): k for k, (i, j) in enumerate((i, j) for j in range(n) for i in range(m))}
    parent = list(range(len(cells)))
    find = lambda x: x if parent[x] == x else find(parent[x])
    kept = []
    for e, beside in edges.items():
        if len(beside) == 2 and rng.random() < removal:
            parent[find(cells[beside[0]])] = find(cells[beside[1]])
        else:
            kept.append(e)
    while True:  # edges left dangling
        degree = {}
        for a, b in kept:
            degree[a] = degree.get(a, 0) + 1
            degree[b] = degree.get(b, 0) + 1
        left = [e for e in kept if degree[e[0]] > 1 and degree[e[1]] > 1]
        if len(left) == len(kept):
            break
        kept = left
    # Bend edges: up to three inner points, off the straight line by up to 5 % of a cell.
    points, segments = list(pts), []
    bend = rng.choice([0.0, 0.02, 0.05])
    for a, b in kept:
        (xa, ya), (xb, yb) = pts[a], pts[b]
        pieces = rng.randint(1, 4)
        chain = [a]
        for k in range(1, pieces):
            t = k / pieces
            off = rng.uniform(-bend, bend)
            points.append((xa + t * (xb - xa) - off * (yb - ya), ya + t * (yb - ya) + off * (xb - xa)))
            chain.append(len(points) - 1)
        chain.append(b)
        segments += list(zip(chain, chain[1:]))
    # One seed per face, at the centroid of one of its cells; labels repeat between faces.
    faces = {}
    for (i, j), k in cells.items():
        faces.setdefault(find(k), []).append((i, j))
    seeds, holes = [], []
    for members in faces.values():
        i, j = rng.choice(members)
        quad = [pts[vid(i, j)], pts[vid(i + 1, j)], pts[vid(i + 1, j + 1)], pts[vid(i, j + 1)]]
        cx, cy = sum(q[0] for q in quad) / 4, sum(q[1] for q in quad) / 4
        if rng.random() < 0.1 and len(faces) > 1 and not holes:
            holes.append((cx, cy))
        elif rng.random() < 0.85:
            seeds.append((cx, cy, rng.randint(1, 6)))
    moved, note = similarity([points, [(x, y) for x, y, _ in seeds], holes], rng, scale_exp=(-6, 6))
    moved_seeds = [(x, y, label) for (x, y), (_, _, label) in zip(moved[1], seeds)]
    note = f"{m} x {n} grid, {len(faces)} faces, jitter {jitter}, bend {bend}, {len(holes)} holes " + note
    return Pslg(moved[0], segments, moved[2]), note, moved_seeds


def constraint_lines(rng):
    """A star-shaped polygon (radius 0.85..1 of its own) with up to five constraint polylines
    in sectors of their own: some start at a vertex of the outline (merged with it), others
    float inside; each runs inwards, bending, and ends inside. Returns (Pslg, note)."""
    n = rng.randint(6, 200)
    outline = []
    for k in range(n):
        r = rng.uniform(0.85, 1.0)
        a = 2 * math.pi * k / n
        outline.append((r * math.cos(a), r * math.sin(a)))
    # The star holds the disc of radius 0.85 cos(pi / n) >= 0.73, and each polyline keeps to a
    # wedge of its own at most 90 degrees wide, radius and angle both monotone along it: no
    # polyline meets another, itself or the outline (but at the vertex it may start from, on
    # whose ray it goes in).
    lines = []
    count = rng.randint(1, 5)
    for c in range(count):
        lo = 2 * math.pi * c / count
        hi = lo + min(0.8 * 2 * math.pi / count, math.pi / 2)
        steps = rng.randint(1, 5)
        radii = sorted((rng.uniform(0.05, 0.7) for _ in range(steps + 1)), reverse=True)
        angles = sorted(rng.uniform(lo, hi) for _ in range(steps + 1))
        k = math.ceil(lo * n / (2 * math.pi))
        if rng.random() < 0.5 and 2 * math.pi * k / n < hi:
            angles = [2 * math.pi * k / n] + [max(a, 2 * math.pi * k / n) for a in angles[1:]]
            line = [outline[k]]  # from a vertex of the outline, in along its ray
        else:
            line = []
        line += [(r * math.cos(a), r * math.sin(a)) for r, a in zip(radii, angles)]
        lines.append(line)
    moved, note = similarity([outline] + lines, rng, scale_exp=(-6, 6))
    pslg = Pslg(moved[0], [(k, (k + 1) % n) for k in range(n)], constraints=moved[1:])
    return pslg, f"star n={n} with {count} constraint polylines " + note


def font_files():
    roots = ["/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/truetype/freefont",
             "/usr/share/fonts/truetype/liberation2", "/usr/share/fonts/truetype/wqy"]
    out = []
    for root in roots:
        if os.path.isdir(root):
            out += [os.path.join(root, f) for f in sorted(os.listdir(root)) if f.endswith((".ttf", ".ttc"))]
    return out


_FONTS = {}


def flattened_glyph(glyphset, name, steps):
    """The loops of glyph `name` (fontTools glyph set), each curve flattened into `steps` chords."""
    from fontTools.pens.basePen import BasePen

    class Flatten(BasePen):
        def __init__(self, glyphset):
            super().__init__(glyphset)
            self.loops, self.cur = [], []

        def _moveTo(self, p):
            self.cur = [p]

        def _lineTo(self, p):
            self.cur.append(p)

        def _curveToOne(self, p1, p2, p3):
            p0 = self.cur[-1]
            for k in range(1, steps + 1):
                t = k / steps
                u = 1 - t
                self.cur.append((u ** 3 * p0[0] + 3 * u * u * t * p1[0] + 3 * u * t * t * p2[0] + t ** 3 * p3[0],
                                 u ** 3 * p0[1] + 3 * u * u * t * p1[1] + 3 * u * t * t * p2[1] + t ** 3 * p3[1]))

        def _qCurveToOne(self, p1, p2):
            p0 = self.cur[-1]
            for k in range(1, steps + 1):
                t = k / steps
                u = 1 - t
                self.cur.append((u * u * p0[0] + 2 * u * t * p1[0] + t * t * p2[0], u * u * p0[1] + 2 * u * t * p1[1] + t * t * p2[1]))

        def _closePath(self):
            loop = dedupe([(float(x), float(y)) for x, y in self.cur])
            if len(loop) >= 3:
                self.loops.append(loop)
            self.cur = []

        _endPath = _closePath

    pen = Flatten(glyphset)
    glyphset[name].draw(pen)
    return pen.loops


def glyph(rng):
    """A glyph outline of an installed Debian font (python3-fonttools), curves flattened."""
    try:
        from fontTools.ttLib import TTFont
    except ImportError:
        return random_star(rng)
    files = font_files()
    if not files:
        return random_star(rng)
    path = rng.choice(files)
    if path not in _FONTS:
        _FONTS[path] = TTFont(path, fontNumber=0, lazy=True)
    font = _FONTS[path]
    cmap = font.getBestCmap() or {}
    codes = [c for c in cmap if 0x21 <= c < 0x250 or (0x4E00 <= c < 0x4E00 + 2000)]
    if not codes:
        return random_star(rng)
    code = rng.choice(codes)
    steps = rng.choice([2, 4, 8])
    loops = flattened_glyph(font.getGlyphSet(), cmap[code], steps)
    if not loops:
        return random_star(rng)
    if rng.random() < 0.5:
        moved, note = similarity(loops, rng, scale_exp=(-3, 6))
    else:
        moved, note = loops, "as drawn"
    return moved, f"glyph U+{code:04X} of {os.path.basename(path)} ({steps} steps per curve) " + note


FAMILIES = {
    "rotated_corpus": rotated_corpus,
    "serpentine": serpentine,
    "thin_rectangle": thin_rectangle,
    "tapering_hole": tapering_hole,
    "slit": slit,
    "near_touching": near_touching,
    "sawtooth": sawtooth,
    "comb": comb,
    "random_star": random_star,
    "square_with_holes": square_with_holes,
    "glyph": glyph,
    "nested_regions": nested_regions,
    "lattice_regions": lattice_regions,
    "junction_regions": junction_regions,
    "constraint_lines": constraint_lines,
}


def write_constraints(path, pslg):
    """The Pslg's constraint polylines as a .poly file for --constraint."""
    points = [p for line in pslg.constraints for p in line]
    segments, first = [], 0
    for line in pslg.constraints:
        segments += [(first + i, first + i + 1) for i in range(len(line) - 1)]
        first += len(line)
    lines = [f"{len(points)} 2 0 0"] + [f"{k + 1} {x!r} {y!r}" for k, (x, y) in enumerate(points)]
    lines += [f"{len(segments)} 0"] + [f"{k + 1} {a + 1} {b + 1}" for k, (a, b) in enumerate(segments)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_poly(path, loops, note, seeds=()):
    """Loops (or a Pslg) and regional attributes as a Triangle .poly file."""
    if isinstance(loops, Pslg):
        points, segments, holes = loops.points, loops.segments, loops.holes
    else:
        points, segments, holes = [p for loop in loops for p in loop], [], []
        first = 0
        for loop in loops:
            segments += [(first + i, first + (i + 1) % len(loop)) for i in range(len(loop))]
            first += len(loop)
    lines = [f"# {note}", f"{len(points)} 2 0 0"]
    lines += [f"{k + 1} {x!r} {y!r}" for k, (x, y) in enumerate(points)]
    lines.append(f"{len(segments)} 0")
    lines += [f"{k + 1} {a + 1} {b + 1}" for k, (a, b) in enumerate(segments)]
    lines.append(f"{len(holes)}")
    lines += [f"{k + 1} {x!r} {y!r}" for k, (x, y) in enumerate(holes)]
    if seeds:
        lines.append(f"{len(seeds)}")
        lines += [f"{i + 1} {x!r} {y!r} {label} -1" for i, (x, y, label) in enumerate(seeds)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
