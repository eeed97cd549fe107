#!/usr/bin/env bash
# Replays the stress campaign's regression inputs (regressions/MANIFEST): each must give its
# exit status and reach its smallest angle where one is given, and a mesh must pass the
# library checker (the default) and, where
# ../shared/tools/meshcheck.py and /usr/bin/python3 with numpy are present, meshcheck.py.
#   MIXQUAD_BIN=build/mixquad tests/stress/replay.sh SOURCE_DIR
set -u
src=${1:?usage: replay.sh SOURCE_DIR}
bin=${MIXQUAD_BIN:?set MIXQUAD_BIN to the mixquad binary}
here=$src/tests/stress/regressions
meshcheck=${MIXQUAD_SHARED_DIR:-$src/../shared}/tools/meshcheck.py
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
while IFS='|' read -r file opts want what floor; do
  file=$(echo "$file" | xargs); opts=$(echo "$opts" | xargs); want=$(echo "$want" | xargs); floor=$(echo "${floor:-}" | xargs)
  case $file in '' | '#'*) continue ;; esac
  rm -f "$tmp"/out.*
  # shellcheck disable=SC2086
  timeout 120 "$bin" -p "$here/$file" $opts -u "$tmp/out" -v --quiet 2>"$tmp/stderr"
  rc=$?
  if [ $rc -ne "$want" ]; then
    echo "FAIL $file [$opts]: exit $rc, expected $want: $(tail -c 300 "$tmp/stderr")"; failed=$((failed + 1)); continue
  fi
  if [ "$want" -eq 0 ] && [ -f "$meshcheck" ] && /usr/bin/python3 -c 'import numpy' 2>/dev/null &&
     ! /usr/bin/python3 "$meshcheck" "$tmp/out.vtk" --input "$here/$file" >"$tmp/report" 2>&1; then
    echo "FAIL $file [$opts]: $(tail -n 1 "$tmp/report")"; failed=$((failed + 1)); continue
  fi
  if [ -n "$floor" ]; then
    angle=$("$bin" -p "$here/$file" $opts -u "$tmp/out" --quiet --no-oct --report-json "$tmp/report.json" >/dev/null 2>&1 &&
            python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["quality"]["min_angle_deg"])' "$tmp/report.json")
    if [ -z "$angle" ] || ! awk -v a="$angle" -v f="$floor" 'BEGIN { exit !(a >= f) }'; then
      echo "FAIL $file [$opts]: smallest angle ${angle:-?} below $floor"; failed=$((failed + 1)); continue
    fi
  fi
  passed=$((passed + 1))
done <"$here/MANIFEST"
echo "stress regressions: $passed passed, $failed failed"
[ $failed -eq 0 ]
