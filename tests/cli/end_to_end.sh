#!/usr/bin/env bash
# The command line end to end.
#   MIXQUAD_BIN=build/mixquad tests/cli/end_to_end.sh SOURCE_DIR
# 1. Every bad input (data/bad/ and the shared bad/ folder) exits 2 within 5 s with one line on
#    stderr naming the file, and writes no output (bad_clockwise_outer may instead be accepted
#    with a warning).
# 2. Every bundled and shared corpus input meshes at -s 6 with exit 0, and the independent
#    checker (shared/tools/meshcheck.py, where /usr/bin/python3 has numpy) finds no inverted
#    element, no hanging node and no duplicate node.
# Prints "N passed, M failed"; exits non-zero on any failure.
set -u
src=${1:?usage: end_to_end.sh SOURCE_DIR}
bin=${MIXQUAD_BIN:?set MIXQUAD_BIN to the mixquad binary}
shared=${MIXQUAD_SHARED_DIR:-$src/../shared}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
fail() { echo "FAIL $1: $2"; failed=$((failed + 1)); }

for f in "$src"/data/bad/* "$shared"/data/bad/*.poly; do
  [ -f "$f" ] || continue
  name=$(basename "$f")
  [ "$name" = README.md ] && continue
  flag=-p; [ "${f##*.}" = mdl ] && flag=-d
  rm -f "$tmp"/out.*
  timeout 5 "$bin" "$flag" "$f" -s 4 -u "$tmp/out" -v >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
  lines=$(wc -l <"$tmp/stderr")
  if [ "$name" = bad_clockwise_outer.poly ] && [ $rc -eq 0 ] && grep -q warning "$tmp/stderr"; then
    passed=$((passed + 1)); continue
  fi
  if [ $rc -ne 2 ]; then fail "$name" "exit $rc, expected 2: $(head -c 200 "$tmp/stderr")"; continue; fi
  if [ "$lines" -ne 1 ]; then fail "$name" "$lines lines on stderr, expected 1"; continue; fi
  if ! grep -qF "$name" "$tmp/stderr"; then fail "$name" "message does not name the file: $(cat "$tmp/stderr")"; continue; fi
  if ls "$tmp"/out.* >/dev/null 2>&1; then fail "$name" "an output file was written"; continue; fi
  passed=$((passed + 1))
done

have_checker=0
if [ -x /usr/bin/python3 ] && [ -f "$shared/tools/meshcheck.py" ] && /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
  have_checker=1
fi
for f in "$src"/data/*.poly "$shared"/data/corpus/*.poly; do
  [ -f "$f" ] || continue
  name=$(basename "$f")
  if ! timeout 120 "$bin" -p "$f" -s 6 -u "$tmp/mesh" -v --check --quiet 2>"$tmp/stderr"; then
    fail "$name" "mixquad failed: $(tail -n 1 "$tmp/stderr")"; continue
  fi
  if [ $have_checker -eq 1 ]; then
    /usr/bin/python3 "$shared/tools/meshcheck.py" "$tmp/mesh.vtk" --input "$f" --json >"$tmp/report.json" 2>/dev/null
    verdict=$(/usr/bin/python3 - "$tmp/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
v, c = r["validity"], r["conformity"]
bad = {"inverted": v["inverted"] + v["degenerate"] + v["self_intersecting"],
       "hanging": c["hanging_nodes"], "duplicates": c["duplicate_node_pairs"],
       "edges": c["edges_shared_by_more_than_2"] + c["interior_edges_same_direction"]}
print(" ".join(f"{k}={n}" for k, n in bad.items() if n))
PY
)
    if [ -n "$verdict" ]; then fail "$name" "meshcheck: $verdict"; continue; fi
  fi
  passed=$((passed + 1))
done
[ $have_checker -eq 1 ] || echo "note: meshcheck.py not run (needs /usr/bin/python3 with numpy and ../shared)"
echo "end_to_end: $passed passed, $failed failed"
[ $failed -eq 0 ]
