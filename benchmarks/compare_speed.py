#!/usr/bin/python3
"""Speed and memory beside Gmsh (Debian's gmsh) and, if a copy is given, the reference program
(MixedQuadTree's mesher_roi), on the same inputs at similar element counts: elements,
seconds, microseconds per element and peak resident memory. Prints a Markdown table.

    /usr/bin/python3 benchmarks/compare_speed.py build/mixquad [--shared ../shared] [--reference PATH/mesher_roi] [--quick]

mixquad runs with 1 and 2 OpenMP threads; its seconds are its pipeline's (reading done to the
mesh checked, --report-json's total_seconds). Gmsh runs its quad-dominant mode
(Frontal-Delaunay with simple recombination) and its triangle mode (Frontal-Delaunay); its
seconds are its own "Done meshing 2D" wall time, its size the one that gives mixquad's element
count within 15 % (from diagonal / 30, scaled by the square root of the count ratio, at most
four runs). The reference program's seconds are its whole run's (it has no stage
times). Peak memory is /usr/bin/time's maximum resident set, whole process, for every
program. Without a reference copy its rows are left out, with a note.
"""
import argparse, contextlib, io, json, math, os, re, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import compare_gmsh  # noqa: E402  (write_geo, bbox_diagonal)

# (input, mixquad options): an -a mesh of a quarter million elements (Gmsh's quad-dominant
# mode takes a minute there and grows faster than linearly), -s meshes where the band is most
# of the work.
CASES = [
    ("classic_pie_mixedquadtree", ["-a", "9"]),
    ("geo_switzerland_50m", ["-s", "10"]),
    ("glyph_A_dejavusans", ["-s", "9"]),
]
QUICK_CASES = [("classic_pie_mixedquadtree", ["-a", "7"]), ("geo_switzerland_50m", ["-s", "7"])]


def timed(cmd, env=None, timeout=3600):
    """(stdout, stderr, peak resident bytes) of cmd run under /usr/bin/time."""
    r = subprocess.run(["/usr/bin/time", "-f", "MAXRSS %M"] + cmd, capture_output=True, text=True, env=env,
                       timeout=timeout)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed: {r.stderr.strip().splitlines()[-2:]}")
    peak = int(re.findall(r"MAXRSS (\d+)", r.stderr)[-1]) * 1024
    return r.stdout, r.stderr, peak


def run_mixquad(binary, poly, opts, threads, work):
    report = os.path.join(work, "r.json")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    _, _, peak = timed([binary, "-p", poly, *opts, "-u", os.path.join(work, "m"), "--binary", "--report-json", report,
                        "--quiet"], env=env)
    r = json.load(open(report))
    return r["elements"], r["total_seconds"], peak


def gmsh_once(poly, size, quads, work):
    geo, msh = os.path.join(work, "g.geo"), os.path.join(work, "g.msh")
    compare_gmsh.write_geo(poly, geo, size, False)
    if not quads:  # the same geometry, triangles only
        text = open(geo).read().replace("Mesh.RecombineAll = 1;", "Mesh.RecombineAll = 0;")
        open(geo, "w").write(text)
    out, _, peak = timed(["gmsh", geo, "-2", "-format", "msh22", "-o", msh])
    seconds = float(re.findall(r"Done meshing 2D \(Wall ([0-9.eE+-]+)s", out)[-1])
    with contextlib.redirect_stdout(io.StringIO()):  # meshio talks on stdout
        mesh = compare_gmsh.meshio.read(msh)
    elements = sum(len(block.data) for block in mesh.cells if block.type in ("triangle", "quad"))
    return elements, seconds, peak


def run_gmsh(poly, target, quads, work):
    """Gmsh at the size whose element count is within 15 % of target (at most four runs)."""
    size = compare_gmsh.bbox_diagonal(poly) / 30.0
    for _ in range(4):
        run = gmsh_once(poly, size, quads, work)
        if abs(math.log(max(run[0], 1) / target)) < math.log(1.15):
            break
        size *= math.sqrt(max(run[0], 1) / target)
    return run


def run_reference(reference, poly, opts, work):
    start = time.monotonic()
    _, _, peak = timed([reference, "-p", poly, *opts, "-u", os.path.join(work, "ref"), "-v"])
    seconds = time.monotonic() - start  # the whole run: the reference prints no stage times
    with open(os.path.join(work, "ref.vtk")) as f:
        elements = int(re.findall(r"CELLS (\d+)", f.read())[0])
    return elements, seconds, peak


def row(program, name, opts, r):
    elements, seconds, peak = r
    return (f"| {name} `{' '.join(opts)}` | {program} | {elements} | {seconds:.3f} | "
            f"{1e6 * seconds / max(elements, 1):.2f} | {peak / 2**20:.0f} MB ({peak / max(elements, 1):.0f} B/el) |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mixquad")
    ap.add_argument("--shared", default=os.path.join(HERE, "..", "..", "shared"))
    ap.add_argument("--reference", help="a mesher_roi binary built from the public source")
    ap.add_argument("--quick", action="store_true", help="two small cases (a check of the script)")
    args = ap.parse_args()
    print("| input | program | elements | seconds | µs / element | peak memory |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for name, opts in QUICK_CASES if args.quick else CASES:
            poly = os.path.join(args.shared, "data", "corpus", name + ".poly")
            runs = {t: run_mixquad(args.mixquad, poly, opts, t, work) for t in (1, 2)}
            for t, r in runs.items():
                print(row(f"mixquad, {t} thread{'s' if t > 1 else ''}", name, opts, r), flush=True)
            target = runs[1][0]
            print(row("Gmsh quad-dominant", name, opts, run_gmsh(poly, target, True, work)), flush=True)
            print(row("Gmsh triangles", name, opts, run_gmsh(poly, target, False, work)), flush=True)
            if args.reference:
                print(row("mesher_roi", name, opts, run_reference(args.reference, poly, opts, work)), flush=True)
    if not args.reference:
        print("\n(no reference program given: --reference PATH/mesher_roi adds its rows)")


if __name__ == "__main__":
    main()
