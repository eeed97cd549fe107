#!/usr/bin/env bash
# Installs what mixquad needs to build and test, from Debian 12 packages only. Idempotent: it
# installs only what is missing, and runs apt-get update only when something is.
#   sudo scripts/install_deps.sh        (as root, sudo is not needed)
set -eu
packages=(
  build-essential cmake ccache
  libcgal-dev libgmp-dev libmpfr-dev libboost-program-options-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # The GeoJSON reader; the Python module (pybind11, the interpreter's headers) and its tests.
  nlohmann-json3-dev pybind11-dev python3-dev python3-pytest
  # The independent mesh checker (meshcheck.py) used by the tests, and SVG to PNG.
  python3 python3-numpy python3-meshio python3-shapely librsvg2-bin
  # The stress campaign's glyph family: whole Debian fonts, read with fontTools.
  python3-fonttools fonts-dejavu-core fonts-freefont-ttf fonts-liberation2 fonts-wqy-microhei
  # Gmsh opens the .msh and .mesh files in the format tests.
  gmsh
  # clang 14 and its libFuzzer runtime for the fuzz targets (scripts/fuzz.sh).
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: everything is installed"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: done"
