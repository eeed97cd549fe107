#!/usr/bin/env python3
"""The include graph of src/ points one way: each folder (a pipeline stage or a layer) may
include only its own headers, those of the folders below it and the public type headers
(include/mixquad/*.hpp); the public facade mixquad/mixquad.hpp (Domain, generate_mesh) only
from the pipeline, the command line and the Python module.

usage: check_layers.py SOURCE_DIR      Prints every include that points the wrong way and
"N passed, M failed" (files); exits 1 on any.
"""
import os
import re
import sys

# Bottom to top. Folders on one rank must not include each other.
LAYERS = [
    ["core"],                 # points, boxes, the lattice's constants, element measures, node motions
    ["io", "quality"],        # readers and writers; quality measures of a mesh
    ["geometry"],             # the validated domain and its exact queries, the band triangulation
    ["quadtree"],             # leaves on the lattice, their classification
    ["mesh"],                 # the mesh's edges and the checker
    ["refine"], ["balance"], ["conform"], ["boundary"], ["smooth"],
    ["allquad"],              # the mixed mesh split into quads
    ["pipeline"],             # the stages in order, Domain, the run report
    ["cli"],                  # the command line's options and its main
    ["python"],               # the Python module, over the command line's options
]
RANK = {folder: rank for rank, folders in enumerate(LAYERS) for folder in folders}
FACADE_ALLOWED = {"pipeline", "cli", "python"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def main():
    src = os.path.join(sys.argv[1], "src")
    bad, files = [], 0
    for folder in sorted(os.listdir(src)):
        if folder not in RANK:
            bad.append(f"src/{folder}: a folder the layer table does not know (add it to {__file__})")
            continue
        for name in sorted(os.listdir(os.path.join(src, folder))):
            if not name.endswith((".hpp", ".cpp")):
                continue
            files += 1
            path = os.path.join(src, folder, name)
            for number, line in enumerate(open(path, encoding="utf-8"), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(1)
                head = target.split("/")[0] if "/" in target else folder
                where = f"src/{folder}/{name}:{number}: includes {target}"
                if head == "mixquad":
                    if target == "mixquad/mixquad.hpp" and folder not in FACADE_ALLOWED:
                        bad.append(f"{where}: the public facade is for the pipeline and the command line")
                    continue
                if head not in RANK:
                    bad.append(f"{where}: unknown folder {head}")
                elif head != folder and RANK[head] >= RANK[folder]:
                    bad.append(f"{where}: {head} is not below {folder}")
    for b in bad:
        print(b)
    print(f"{files - len(bad)} passed, {len(bad)} failed")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
