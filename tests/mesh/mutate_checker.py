#!/usr/bin/python3
"""Mutation test of the mesh checker, the oracle of every other test: in a copy of the sources
(a git worktree of HEAD), each validity criterion is switched off in turn, the GoogleTest suite
is rebuilt, and the checker's own tests (MeshCheck.*, FittedMeshCheck.*) must then fail. A
criterion whose tests still pass when it is gone is untested.

usage: tests/mesh/mutate_checker.py [--work DIR] [--jobs J]

Prints one row per criterion with the tests that caught it, and exits 1 if any mutation
survived. Slow (one rebuild per criterion, a full build first), so it is not part of CTest.
"""
import argparse
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, "..", ".."))

# criterion: (file, the code that decides it, the same code with the criterion switched off)
MUTATIONS = {
    "inverted": ("src/mesh/mesh_check.cpp", "else if (cell_signed_area(mesh, c) <= 0) ++r.inverted;",
                 "else if (false) ++r.inverted;"),
    "degenerate": ("src/mesh/mesh_check.cpp", "if (is_degenerate(mesh, c)) ++r.degenerate;",
                   "if (false) ++r.degenerate;"),
    "bad_edges": ("src/mesh/mesh_check.cpp", "r.bad_edges = edges.bad;", "r.bad_edges = 0;"),
    "hanging_nodes": ("src/mesh/mesh_check.cpp", "r.hanging_nodes = count_hanging_nodes(mesh, boundary, length_tolerance);",
                      "r.hanging_nodes = 0;"),
    "duplicate_nodes": ("src/mesh/mesh_check.cpp", "r.duplicate_nodes = count_duplicate_nodes(mesh, length_tolerance);",
                        "r.duplicate_nodes = 0;"),
    "unused_nodes": ("src/mesh/mesh_check.cpp", "r.unused_nodes = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));",
                     "r.unused_nodes = 0;"),
    "open_boundary_nodes": ("src/mesh/domain_check.cpp", "if (degree[n] != 2) ++r.open_boundary_nodes;",
                            "if (false) ++r.open_boundary_nodes;"),
    "boundary_loops": ("src/mesh/domain_check.cpp", "boundary_loops(mesh, edges, r);",
                       "boundary_loops(mesh, edges, r);\n  r.boundary_loops = r.input_loops;"),
    "nodes_off_boundary": ("src/mesh/domain_check.cpp", "++r.nodes_off_boundary;", ";"),
    "missing_features": ("src/mesh/domain_check.cpp", "++r.missing_features;", ";"),
    "cells_outside": ("src/mesh/domain_check.cpp", "++r.cells_outside;", ";"),
    "area_error": ("src/mesh/domain_check.cpp", "r.area_error = std::abs(area - b.area) / b.area;", "r.area_error = 0;"),
}
FILTER = "MeshCheck.*:FittedMeshCheck.*"


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def build(work, jobs):
    r = run(["cmake", "--build", os.path.join(work, "build"), "-j", str(jobs), "--target", "mixquad_tests"])
    if r.returncode != 0:
        sys.exit(f"mutate_checker: the build failed:\n{r.stdout[-3000:]}{r.stderr[-3000:]}")


def failing_tests(work):
    r = run([os.path.join(work, "build", "tests", "mixquad_tests"), f"--gtest_filter={FILTER}", "--gtest_brief=1"])
    return sorted(set(re.findall(r"\[  FAILED  \] (\S+\.\S+)", r.stdout)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", default="/tmp/mixquad-mutants")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    work = args.work
    if not os.path.isdir(work):
        r = run(["git", "-C", SOURCE, "worktree", "add", "--detach", work, "HEAD"])
        if r.returncode != 0:
            sys.exit(f"mutate_checker: git worktree add failed: {r.stderr.strip()}")
    r = run(["cmake", "-S", work, "-B", os.path.join(work, "build"), "-DCMAKE_BUILD_TYPE=RelWithDebInfo",
             "-DMIXQUAD_BUILD_BENCHMARKS=OFF", "-DMIXQUAD_BUILD_EXAMPLES=OFF"])
    if r.returncode != 0:
        sys.exit(f"mutate_checker: cmake failed: {r.stderr.strip()[-2000:]}")
    build(work, args.jobs)
    before = failing_tests(work)
    if before:
        sys.exit(f"mutate_checker: the checker's tests fail before any mutation: {before}")
    survived = []
    print(f"{'criterion switched off':<22} tests that fail")
    for name, (path, code, mutant) in MUTATIONS.items():
        file = os.path.join(work, path)
        original = open(file).read()
        if original.count(code) != 1:
            sys.exit(f"mutate_checker: {path} no longer has exactly one '{code}': update MUTATIONS")
        try:
            open(file, "w").write(original.replace(code, mutant))
            build(work, args.jobs)
            caught = failing_tests(work)
        finally:
            open(file, "w").write(original)
        print(f"{name:<22} {len(caught)}: {', '.join(caught) if caught else 'NONE (the mutation survived)'}", flush=True)
        if not caught:
            survived.append(name)
    build(work, args.jobs)
    print(f"{len(MUTATIONS) - len(survived)} of {len(MUTATIONS)} criteria caught" +
          (f"; survived: {', '.join(survived)}" if survived else ""))
    sys.exit(1 if survived else 0)


if __name__ == "__main__":
    main()
