#!/usr/bin/env bash
# The guarantee matrix judged by the independent checker: meshcheck_matrix.py runs mixquad over
# every bundled and shared corpus input at the given levels and has shared/tools/meshcheck.py
# check each mesh (full validity: fitted boundary, features, coverage, inside) and the quality
# floors (quads' scaled Jacobian >= 0.3, angles >= min(15, half the smallest input angle)).
#   MIXQUAD_BIN=build/mixquad tests/boundary/meshcheck_matrix.sh SOURCE_DIR [OPTS...]
# Each OPTS is one option set ("-s 4"); without any, the matrix's levels. Exits 77 (skipped)
# where /usr/bin/python3 with numpy or the shared folder is missing.
set -u
src=${1:?usage: meshcheck_matrix.sh SOURCE_DIR [OPTS...]}
shift
bin=${MIXQUAD_BIN:?set MIXQUAD_BIN to the mixquad binary}
shared=${MIXQUAD_SHARED_DIR:-$src/../shared}
if [ ! -f "$shared/tools/meshcheck.py" ] || ! /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
  echo "skipped: needs /usr/bin/python3 with numpy and $shared/tools/meshcheck.py"
  exit 77
fi
if [ $# -eq 0 ]; then
  set -- "-s 2" "-s 3" "-s 4" "-s 5" "-s 6" "-s 7" "-s 8" "-s 9" "-a 2 -s 3" "-a 3 -s 5" "-a 4 -s 7" "-a 5 -s 9"
fi
opts=()
for o in "$@"; do opts+=(--opts "$o"); done
exec /usr/bin/python3 "$src/tests/boundary/meshcheck_matrix.py" "$bin" "$shared/tools/meshcheck.py" \
  --inputs "$shared/data/corpus" "$src/data" "${opts[@]}" --min-angle 15 --min-sj 0.3 --jobs 2 --timeout 300
