"""The Python module against the command line: same meshes, same errors, meshio read-back.

Run by CTest (python_module) as
  PYTHONPATH=BUILD/python MIXQUAD_BIN=BUILD/mixquad /usr/bin/python3 -m pytest -q tests/python
"""
import os
import pathlib
import subprocess
import tempfile
import threading
import warnings

import numpy as np
import pytest

import mixquad

SOURCE = pathlib.Path(__file__).resolve().parents[2]
DATA = SOURCE / "data"
BIN = os.environ.get("MIXQUAD_BIN", str(SOURCE / "build" / "mixquad"))
meshio = pytest.importorskip("meshio")


def cli_mesh(tmp, source, *flags):
    """The CLI's mesh of SOURCE as a meshio.Mesh (legacy VTK, 17 significant digits)."""
    base = os.path.join(tmp, "cli")
    subprocess.run([BIN, "-p", str(source), "-u", base, "-v", "--quiet", *flags], check=True)
    return meshio.read(base + ".vtk")


def blocks(mesh):
    """meshio's cells by type, its consecutive blocks of one type joined in order."""
    out = {}
    for block in mesh.cells:
        out[block.type] = np.concatenate([out[block.type], block.data]) if block.type in out else block.data
    return out


@pytest.mark.parametrize("name,flags,options", [
    ("a.poly", ["-s", "5"], {"surface": 5}),
    ("box.poly", ["-a", "3", "-s", "6"], {"all": 3, "surface": 6}),
    ("square_with_hole.off", ["-s", "4", "--kernel", "epeck", "--no-smooth"],
     {"surface": 4, "kernel": "epeck", "smooth": False}),
    ("a.poly", ["-s", "4", "--all-quad"], {"surface": 4, "all_quad": True}),
])
def test_same_mesh_as_the_command_line(tmp_path, name, flags, options):
    m = mixquad.mesh(DATA / name, **options)
    cli = cli_mesh(tmp_path, DATA / name, *flags)
    assert m.points.shape == (len(cli.points), 2)
    assert np.array_equal(m.points, cli.points[:, :2])
    cli_cells = blocks(cli)
    assert np.array_equal(m.triangles, cli_cells.get("triangle", np.empty((0, 3))))
    assert np.array_equal(m.quads, cli_cells["quad"])
    assert m.stats["quads"] == len(m.quads) and m.stats["triangles"] == len(m.triangles)


def test_all_quad_meshes_have_no_triangle_and_keep_the_area():
    # lonso.poly's two regions: the split and smoothing keep each region's area exactly.
    m = mixquad.mesh(DATA / "regions" / "lonso.poly", surface=4, all_quad=True)
    assert len(m.triangles) == 0 and len(m.quads) > 0
    labels, areas = m.cell_data["region"], cell_areas(m)
    assert areas.min() > 0
    assert areas[labels == 2].sum() == pytest.approx(2.5, rel=1e-12)
    assert areas[labels == 1].sum() == pytest.approx(5.5, rel=1e-12)


def test_arrays_with_nesting_or_hole_points_mesh_like_the_file():
    outer = np.array([[0, 0], [4, 0], [4, 3], [0, 3]], dtype=float)
    hole = [(1, 1), (1, 2), (2, 2), (2, 1), (1, 1)]  # closing point optional, any sequence
    by_nesting = mixquad.mesh([outer, hole], surface=5)
    by_point = mixquad.mesh([outer, hole], holes=[(1.5, 1.5)], surface=5)
    assert len(by_nesting.quads) > 40
    assert np.array_equal(by_nesting.points, by_point.points)
    areas = []
    for cells in (by_nesting.triangles, by_nesting.quads):
        p = by_nesting.points[cells]
        x, y = p[..., 0], p[..., 1]
        areas.append(0.5 * np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))
    areas = np.concatenate(areas)
    assert np.all(areas > 0)  # counter-clockwise
    assert areas.sum() == pytest.approx(11.0, rel=1e-12)


def test_cell_data_follows_triangles_then_quads():
    m = mixquad.mesh(DATA / "a.poly", surface=5)
    n = len(m.triangles) + len(m.quads)
    assert set(m.cell_data) == {"region", "level", "min_angle", "scaled_jacobian"}
    assert not m.cell_data["region"].any()  # one unlabelled region
    for values in m.cell_data.values():
        assert values.shape == (n,)
    quads = m.cell_data["min_angle"][len(m.triangles):]
    p = m.points[m.quads]
    edge = np.roll(p, -1, axis=1) - p
    prev = np.roll(edge, 1, axis=1)
    cos = -np.sum(edge * prev, axis=2) / (np.linalg.norm(edge, axis=2) * np.linalg.norm(prev, axis=2))
    assert np.allclose(quads, np.degrees(np.arccos(np.clip(cos, -1, 1))).min(axis=1), atol=1e-9)


def cell_areas(m):
    areas = []
    for cells in (m.triangles, m.quads):
        p = m.points[cells]
        x, y = p[..., 0], p[..., 1]
        areas.append(0.5 * np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))
    return np.concatenate(areas)


def test_regions_carry_their_labels_and_areas(tmp_path):
    # lonso.poly: an L of area 8 holding a hexagonal interface loop of area 2.5 (label 2).
    m = mixquad.mesh(DATA / "regions" / "lonso.poly", surface=5)
    labels, areas = m.cell_data["region"], cell_areas(m)
    assert set(labels) == {1, 2}
    assert areas[labels == 2].sum() == pytest.approx(2.5, rel=1e-12)
    assert areas[labels == 1].sum() == pytest.approx(5.5, rel=1e-12)
    # The CLI's VTK carries the same labels (in its own cell order).
    cli = cli_mesh(tmp_path, DATA / "regions" / "lonso.poly", "-s", "5")
    assert np.array_equal(np.sort(np.concatenate(cli.cell_data["region"]).ravel()), np.sort(labels))


def test_constraints_are_followed_and_bad_ones_refused_like_the_cli(tmp_path):
    plate, cracks = DATA / "constraints" / "plate.poly", DATA / "constraints" / "plate_cracks.poly"
    m = mixquad.mesh(plate, surface=4, constraint=str(cracks))
    cli = cli_mesh(tmp_path, plate, "-s", "4", "--constraint", str(cracks))
    assert np.array_equal(m.points, cli.points[:, :2])
    # The floating sensor line's ends are nodes, and so is the crack's vertex on the side.
    for end in [(0.8, 4.9), (5.6, 5.1), (3.0, 0.0)]:
        assert np.any(np.all(m.points == end, axis=1)), end
    bad = DATA / "constraints" / "bad_constraint_leaves_the_domain.poly"
    with pytest.raises(ValueError, match="bad_constraint_leaves_the_domain.poly:7: the edges from"):
        mixquad.mesh(plate, constraint=str(bad))


def test_region_seeds_for_loops_given_as_arrays():
    outer = np.array([(0, 0), (3, 0), (3, 3), (0, 3)], float)
    inner = np.array([(1, 1), (2.2, 1), (2.2, 2.1), (1, 2.1)], float)
    m = mixquad.mesh([outer, inner], region_seeds=[(0.5, 0.5, 4), (1.5, 1.5, 7, 0.01)], surface=3)
    labels, areas = m.cell_data["region"], cell_areas(m)
    assert areas[labels == 7].sum() == pytest.approx(1.2 * 1.1, rel=1e-12)
    assert areas[labels == 4].sum() == pytest.approx(9 - 1.2 * 1.1, rel=1e-12)
    assert areas[labels == 7].max() <= 0.01  # the seed's size bound
    with pytest.raises(ValueError, match="lie in the same region"):
        mixquad.mesh([outer, inner], region_seeds=[(0.5, 0.5, 4), (2.5, 2.5, 5)])
    with pytest.raises(ValueError, match="label must be an int"):
        mixquad.mesh([outer, inner], region_seeds=[(0.5, 0.5, 1.5)])
    with pytest.raises(ValueError, match="goes with loops"):
        mixquad.mesh(DATA / "regions" / "lonso.poly", region_seeds=[(0.5, 0.5, 1)])


def test_meshio_read_back(tmp_path):
    m = mixquad.mesh(DATA / "box.poly", surface=5)
    converted = m.to_meshio()
    path = tmp_path / "box.vtu"
    converted.write(path)
    back = meshio.read(path)
    assert len(back.points) == len(m.points)
    assert np.array_equal(blocks(back)["quad"], m.quads)
    assert np.array_equal(np.concatenate(back.cell_data["level"]), m.cell_data["level"])


def test_write_follows_the_extension_like_the_command_line(tmp_path):
    m = mixquad.mesh(DATA / "a.poly", surface=4)
    m.write(str(tmp_path / "a.vtk"))
    cli = cli_mesh(tmp_path, DATA / "a.poly", "-s", "4")
    assert (tmp_path / "a.vtk").read_bytes() == (tmp_path / "cli.vtk").read_bytes()
    m.write(str(tmp_path / "a.msh"), msh41=True)
    assert (tmp_path / "a.msh").read_text().startswith("$MeshFormat\n4.1")
    with pytest.raises(ValueError, match="unknown extension '.xyz'"):
        m.write(str(tmp_path / "a.xyz"))


def bad_inputs():
    return sorted(p for p in (DATA / "bad").iterdir() if p.suffix != ".md")


@pytest.mark.parametrize("path", bad_inputs(), ids=lambda p: p.name)
def test_every_bad_input_raises_the_command_lines_message(tmp_path, path):
    flag = "-d" if path.suffix == ".mdl" else "-p"
    cli = subprocess.run([BIN, flag, str(path), "-s", "4", "-u", str(tmp_path / "x")],
                         capture_output=True, text=True)
    assert cli.returncode == 2
    with pytest.raises(ValueError) as error:
        mixquad.mesh(str(path), surface=4)
    assert str(error.value) == cli.stderr.strip()


@pytest.mark.parametrize("loops,phrase", [
    ([[(0, 0), (1, 0)]], "<loops>: loop 1: the ring has 3 points"),
    ([[(0, 0), (1, 0), (1, 1)], [(5, 5), (6, 5), (6, 5), (5, 6)]], "loop 2: point 2 and point 3 coincide"),
    ([[(0, 0), (2, 2), (2, 0), (0, 2)]], "the loop through loop 1, point 1 (4 vertices) intersects itself"),
    ([[(0, 0), (1, 0), (float("nan"), 1)]], "loop 1: point 3 has a coordinate that is not a finite number"),
])
def test_bad_arrays_raise_with_the_loop_and_point(loops, phrase):
    with pytest.raises(ValueError) as error:
        mixquad.mesh(loops, surface=3)
    assert phrase in str(error.value)


@pytest.mark.parametrize("options,phrase", [
    ({"surfase": 3}, "unknown option 'surfase'"),
    ({"vtk": True}, "'vtk' is an output option"),
    ({"surface": 99}, "-s 99: the level must be between 0 and 20"),
    ({"kernel": "gmp"}, "--kernel must be epick, epeck or fast, not 'gmp'"),
    ({"size_at": (0, 0, -1)}, "the size H must be positive"),
])
def test_bad_options_raise(options, phrase):
    with pytest.raises(ValueError) as error:
        mixquad.mesh(DATA / "a.poly", **options)
    assert phrase in str(error.value)


def test_refinement_options_take_the_command_lines_values(tmp_path):
    plain = mixquad.mesh(DATA / "a.poly", surface=3)
    sized = mixquad.mesh(DATA / "a.poly", surface=3, size_at=[(0.5, -0.5, 0.01), (0.3, -0.75, 0.02)], grading=0.3)
    cli_sized = cli_mesh(tmp_path, DATA / "a.poly", "-s", "3", "--size-at", "0.5,-0.5,0.01",
                         "--size-at", "0.3,-0.75,0.02", "--grading", "0.3")
    assert len(sized.quads) > len(plain.quads)
    assert np.array_equal(sized.points, cli_sized.points[:, :2])
    region = mixquad.mesh(DATA / "a.poly", surface=3, region=(str(DATA / "refinement" / "a_region.poly"), 6))
    cli_region = cli_mesh(tmp_path, DATA / "a.poly", "-s", "3", "-r", str(DATA / "refinement" / "a_region.poly"), "6")
    assert len(region.points) > len(plain.points)
    assert np.array_equal(region.points, cli_region.points[:, :2])


def test_warnings_reach_python():
    square = lambda lo, hi: [(lo, lo), (hi, lo), (hi, hi), (lo, hi)]
    # Hole points empty the ring between the second and third loops and the third's inside:
    # the third loop has no domain on either side and is ignored, with a warning.
    loops = [square(0, 10), square(1, 3), square(1.5, 2.5)]
    with pytest.warns(UserWarning, match="has no domain on either side; it is ignored"):
        m = mixquad.mesh(loops, holes=[(1.2, 1.2), (2, 2)], surface=4)
    assert len(m.quads) > 0


def test_the_gil_is_released_while_meshing():
    count = [0]
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            count[0] += 1

    worker = threading.Thread(target=spin)
    worker.start()
    try:
        before = count[0]
        m = mixquad.mesh(DATA / "a.poly", all=7, surface=10)
        during = count[0] - before
    finally:
        stop.set()
        worker.join()
    assert len(m.quads) > 8000
    # Holding the GIL through the call would freeze the worker (a few hundred steps at most).
    assert during > 10000


def test_threads_mesh_side_by_side_alike():
    reference = mixquad.mesh(DATA / "box.poly", surface=7)
    results = [None, None]

    def work(k):
        results[k] = mixquad.mesh(DATA / "box.poly", surface=7)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r.points, reference.points) and np.array_equal(r.quads, reference.quads)


@pytest.mark.parametrize("ext", ["vtk", "vtu"])
def test_binary_vtk_files_hold_what_the_ascii_ones_hold(tmp_path, ext):
    m = mixquad.mesh(DATA / "a.poly", surface=6)
    m.write(str(tmp_path / f"ascii.{ext}"), quality=True)
    m.write(str(tmp_path / f"binary.{ext}"), quality=True, binary=True)
    subprocess.run([BIN, "-p", str(DATA / "a.poly"), "-s", "6", "-u", str(tmp_path / "cli"), "--vtk", "--vtu",
                    "-q", "--binary", "--quiet"], check=True)
    assert (tmp_path / f"cli.{ext}").read_bytes() == (tmp_path / f"binary.{ext}").read_bytes()
    ascii_mesh, binary_mesh = meshio.read(tmp_path / f"ascii.{ext}"), meshio.read(tmp_path / f"binary.{ext}")
    assert np.array_equal(ascii_mesh.points, binary_mesh.points)
    for a, b in zip(ascii_mesh.cells, binary_mesh.cells):
        assert a.type == b.type and np.array_equal(a.data, b.data)
    assert set(binary_mesh.cell_data) == {"level", "type", "min_angle", "scaled_jacobian"}
    for name, blocks_ in ascii_mesh.cell_data.items():
        assert all(np.array_equal(a, b) for a, b in zip(blocks_, binary_mesh.cell_data[name]))
    with pytest.raises(ValueError, match="has no binary layout"):
        m.write(str(tmp_path / "x.msh"), binary=True)
