#!/usr/bin/env bash
# Installs the built mixquad into a temporary prefix, builds examples/mesh_a_file.cpp in a
# separate CMake project with find_package(mixquad), and meshes data/a.poly with it.
#   find_package_test.sh SOURCE_DIR BUILD_DIR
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
echo "find_package(mixquad): 1 passed, 0 failed"
