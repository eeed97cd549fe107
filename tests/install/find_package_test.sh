#!/usr/bin/env bash
# Installs the built mixquad into a temporary prefix, builds examples/mesh_a_file.cpp in a
# separate CMake project with find_package(mixquad), and meshes data/a.poly with it. Given a
# Python interpreter and the module's install folder (relative to the prefix), the installed
# module must import and mesh too.
#   find_package_test.sh SOURCE_DIR BUILD_DIR [PYTHON MODULE_DIR]
set -eu
src=$1
build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src/tests/install" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DMIXQUAD_EXAMPLE="$src/examples/mesh_a_file.cpp" >/dev/null
cmake --build "$tmp/build" >/dev/null
"$tmp/build/mesh_a_file" "$src/data/a.poly" "$tmp/a.vtk" 5
test -s "$tmp/a.vtk"
checks=1
if [ $# -ge 4 ]; then
  PYTHONPATH="$tmp/prefix/$4" "$3" -c "
import mixquad, sys
m = mixquad.mesh(sys.argv[1], surface=4)
assert mixquad.__file__.startswith(sys.argv[2]), mixquad.__file__
assert len(m.quads) > 0
" "$src/data/a.poly" "$tmp/prefix/$4"
  checks=2
fi
echo "find_package(mixquad): $checks passed, 0 failed"
