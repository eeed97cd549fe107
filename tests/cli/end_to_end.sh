#!/usr/bin/env bash
# The command line end to end.
#   MIXQUAD_BIN=build/mixquad tests/cli/end_to_end.sh SOURCE_DIR
# 1. Every bad input (data/bad/ and the shared bad/ folder) exits 2 within a second
#    (MIXQUAD_BAD_INPUT_MS, 1000; a sanitized build may need more) with one line on stderr
#    naming the file, and writes no output (bad_clockwise_outer may instead be accepted with a
#    warning); the shared bad_inputs.py contract checker agrees, where ../shared is present.
# 2. Every bundled and shared corpus input meshes at -s 2, at -a 1 -s 5 and at -s 3 --all-quad
#    (quads only, by meshcheck.py's count) with exit 0 and
#    passes the library checker (--check), and the independent checker
#    (shared/tools/meshcheck.py, where /usr/bin/python3 has numpy) finds it valid: no inverted
#    element, conforming, closed boundary, coverage, boundary fidelity, features, inside.
# 3. A mesh the checker rejects is never written: with the test hook MIXQUAD_TEST_BREAK_MESH=1
#    (one cell reversed before the check) the run exits 1 with one line naming the failed
#    properties, writes no mesh, quadtree or picture, and --report-json records the findings;
#    --no-check writes the broken mesh, and a normal run reports "status": "ok".
# 4. Regions and constraints: lonso's labels and areas in --report-json; the plate's
#    constraints meshed and checked, a constraint leaving the domain refused naming its file.
# Prints "N passed, M failed"; exits non-zero on any failure.
set -u
src=${1:?usage: end_to_end.sh SOURCE_DIR}
bin=${MIXQUAD_BIN:?set MIXQUAD_BIN to the mixquad binary}
limit_ms=${MIXQUAD_BAD_INPUT_MS:-1000}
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
  start=$(date +%s%N)
  timeout 5 "$bin" "$flag" "$f" -s 4 -u "$tmp/out" -v >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  if [ $ms -gt "$limit_ms" ]; then fail "$name" "took $ms ms, the limit is $limit_ms ms"; continue; fi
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

# The shared contract checker too, where it is beside the checkout.
if [ -x /usr/bin/python3 ] && [ -f "$shared/tools/bad_inputs.py" ]; then
  if /usr/bin/python3 "$shared/tools/bad_inputs.py" "$bin" "$shared/data/bad" "$src/data/bad" --timeout "$(printf '%d.%03d' $((limit_ms / 1000)) $((limit_ms % 1000)))" >"$tmp/bad_report" 2>&1; then
    passed=$((passed + 1))
  else
    fail bad_inputs.py "$(tail -n 3 "$tmp/bad_report")"
  fi
fi

have_checker=0
if [ -x /usr/bin/python3 ] && [ -f "$shared/tools/meshcheck.py" ] && /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
  have_checker=1
fi
for f in "$src"/data/*.poly "$shared"/data/corpus/*.poly; do
  [ -f "$f" ] || continue
  name=$(basename "$f")
  for levels in "-s 2" "-a 1 -s 5" "-s 3 --all-quad"; do
    # shellcheck disable=SC2086
    if ! timeout 120 "$bin" -p "$f" $levels -u "$tmp/mesh" -v --check --quiet 2>"$tmp/stderr"; then
      fail "$name $levels" "mixquad failed: $(tail -n 1 "$tmp/stderr")"; continue
    fi
    if [ $have_checker -eq 1 ] &&
       ! /usr/bin/python3 "$shared/tools/meshcheck.py" "$tmp/mesh.vtk" --input "$f" >"$tmp/report" 2>&1; then
      fail "$name $levels" "$(tail -n 1 "$tmp/report" | grep -oE 'failed=.*')"; continue
    fi
    if [ $have_checker -eq 1 ] && [ "${levels#*--all-quad}" != "$levels" ] && ! grep -q "quad_frac=1.000 " "$tmp/report"; then
      fail "$name $levels" "not quads only: $(grep -oE 'quad_frac=[0-9.]+' "$tmp/report")"; continue
    fi
    passed=$((passed + 1))
  done
done

# 3. The check refuses a broken mesh.
rm -f "$tmp"/broken.*
MIXQUAD_TEST_BREAK_MESH=1 "$bin" -p "$src/data/a.poly" -s 4 -u "$tmp/broken" -v --svg --report-json "$tmp/broken.json" \
  >"$tmp/stdout" 2>"$tmp/stderr"
rc=$?
if [ $rc -ne 1 ]; then fail "broken mesh" "exit $rc, expected 1"
elif [ "$(wc -l <"$tmp/stderr")" -ne 1 ] || ! grep -q "inverted=1" "$tmp/stderr"; then fail "broken mesh" "stderr: $(cat "$tmp/stderr")"
elif ls "$tmp"/broken.vtk "$tmp"/broken.oct "$tmp"/broken.svg >/dev/null 2>&1; then fail "broken mesh" "an output was written"
elif ! grep -q '"status": "invalid mesh"' "$tmp/broken.json" || ! grep -q '"inverted": 1' "$tmp/broken.json"; then
  fail "broken mesh" "report: $(head -c 300 "$tmp/broken.json")"
else passed=$((passed + 1)); fi
if ! MIXQUAD_TEST_BREAK_MESH=1 "$bin" -p "$src/data/a.poly" -s 4 -u "$tmp/broken" -v --no-check --quiet 2>/dev/null ||
   [ ! -f "$tmp/broken.vtk" ]; then fail "--no-check" "the unchecked mesh was not written"
else passed=$((passed + 1)); fi
if ! "$bin" -p "$src/data/a.poly" -s 4 -u "$tmp/fine" -v --quiet --report-json "$tmp/fine.json" ||
   ! grep -q '"status": "ok"' "$tmp/fine.json" || ! grep -q '"valid": true' "$tmp/fine.json"; then
  fail "--report-json" "$(head -c 300 "$tmp/fine.json" 2>/dev/null)"
elif [ -x /usr/bin/python3 ] && ! /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['elements'] > 0 and r['quality']['min_angle_deg'] > 0 and 'fit boundary' in r['stage_seconds']" "$tmp/fine.json"; then
  fail "--report-json" "not the JSON documented"
else passed=$((passed + 1)); fi
# Regions: lonso's two labels in the report, with their areas (2.5 inside the hexagon).
if ! "$bin" -p "$src/data/regions/lonso.poly" -s 4 -u "$tmp/lonso" --quiet --report-json "$tmp/lonso.json"; then
  fail "--report-json regions" "lonso.poly was not meshed"
elif [ -x /usr/bin/python3 ] && ! /usr/bin/python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
labels = [g['label'] for g in r['regions']]
areas = {g['label']: g['quality']['area'] for g in r['regions']}
assert labels == [1, 2] and abs(areas[2] - 2.5) < 1e-12 and abs(areas[1] - 5.5) < 1e-12, r['regions']" "$tmp/lonso.json"; then
  fail "--report-json regions" "$(grep -o '"regions".*' "$tmp/lonso.json" | head -c 300)"
else passed=$((passed + 1)); fi
# Constraints: the plate's cracks and sensor line are meshed and checked; a constraint leaving
# the domain exits 2 with one line naming the constraint file, and writes nothing.
plate="$src/data/constraints/plate.poly"
if ! "$bin" -p "$plate" --constraint "$src/data/constraints/plate_cracks.poly" -s 4 -u "$tmp/plate" --check >"$tmp/stdout" 2>"$tmp/stderr"; then
  fail "--constraint" "plate_cracks.poly: $(head -c 300 "$tmp/stderr")"
elif ! grep -q "3 constraints" "$tmp/stdout"; then
  fail "--constraint" "the summary does not count 3 constraints: $(grep domain "$tmp/stdout")"
else passed=$((passed + 1)); fi
rm -f "$tmp"/plate_bad.*
"$bin" -p "$plate" --constraint "$src/data/constraints/bad_constraint_leaves_the_domain.poly" -s 4 -u "$tmp/plate_bad" >/dev/null 2>"$tmp/stderr"
rc=$?
if [ $rc -ne 2 ] || [ "$(wc -l <"$tmp/stderr")" -ne 1 ] || ! grep -q "bad_constraint_leaves_the_domain.poly:7: " "$tmp/stderr" ||
   ls "$tmp"/plate_bad.* >/dev/null 2>&1; then
  fail "--constraint bad" "exit $rc: $(head -c 300 "$tmp/stderr")"
else passed=$((passed + 1)); fi
[ $have_checker -eq 1 ] || echo "note: meshcheck.py not run (needs /usr/bin/python3 with numpy and ../shared)"
echo "end_to_end: $passed passed, $failed failed"
[ $failed -eq 0 ]
