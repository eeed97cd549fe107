#!/usr/bin/python3
"""Reads mesh files with meshio and checks their node and cell counts.

usage: meshio_roundtrip.py --nodes N --cells M [--cell-data NAME,...] FILE...

meshio picks the reader from the extension (.vtk, .vtu, .msh, .mesh); both Gmsh versions are
recognised from the file's $MeshFormat. With --cell-data, every named cell array must be
present with one value per cell. Exits 1 naming the file on any read failure or mismatch.
Run it with the system python (/usr/bin/python3), which has python3-meshio.
"""
import argparse
import contextlib
import io
import sys
import warnings


def read(path):
    """meshio.read, its chatter captured: it prints its warnings, and on a file no reader
    accepts it prints why and calls sys.exit(1). Raises RuntimeError with that text."""
    import meshio

    chatter = io.StringIO()
    try:
        with warnings.catch_warnings(), contextlib.redirect_stdout(chatter), \
                contextlib.redirect_stderr(chatter):
            warnings.simplefilter("ignore")
            return meshio.read(path)
    except (Exception, SystemExit) as e:
        said = " ".join(chatter.getvalue().split())
        raise RuntimeError(f"{type(e).__name__}: {e} {said}".strip()) from e


def check(path, nodes, cells, cell_data):
    mesh = read(path)
    problems = []
    if len(mesh.points) != nodes:
        problems.append(f"{len(mesh.points)} nodes, expected {nodes}")
    found = sum(len(block.data) for block in mesh.cells)
    if found != cells:
        problems.append(f"{found} cells, expected {cells}")
    for name in cell_data:
        if name not in mesh.cell_data:
            problems.append(f"no cell data '{name}' (has: {', '.join(sorted(mesh.cell_data))})")
            continue
        values = sum(len(block) for block in mesh.cell_data[name])
        if values != cells:
            problems.append(f"cell data '{name}' has {values} values, expected {cells}")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nodes", type=int, required=True)
    parser.add_argument("--cells", type=int, required=True)
    parser.add_argument("--cell-data", default="", help="comma-separated cell array names")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    cell_data = [name for name in args.cell_data.split(",") if name]
    try:
        import meshio  # noqa: F401
    except ImportError as e:
        print(f"meshio_roundtrip: cannot import meshio: {e}", file=sys.stderr)
        return 1

    failed = False
    for path in args.files:
        try:
            problems = check(path, args.nodes, args.cells, cell_data)
        except RuntimeError as e:
            problems = [f"meshio cannot read it: {e}"]
        for p in problems:
            print(f"{path}: {p}", file=sys.stderr)
        failed |= bool(problems)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
