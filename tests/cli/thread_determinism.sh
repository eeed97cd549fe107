#!/usr/bin/env bash
# One and two threads write the same bytes: every writer, both modes, on inputs whose band
# triangulations have ties (near-touching loops, lattice-aligned regions, ulp-thin slits).
#   MIXQUAD_BIN=build/mixquad tests/cli/thread_determinism.sh SOURCE_DIR
# The parallel stages split their loops by thread; what they produce must not depend on the
# split, nor on where the heap puts things (thread arenas move it). Prints "N passed, M failed";
# exits non-zero on any difference.
set -u
src=${1:?usage: thread_determinism.sh SOURCE_DIR}
bin=${MIXQUAD_BIN:?set MIXQUAD_BIN to the mixquad binary}
shared=${MIXQUAD_SHARED_DIR:-$src/../shared}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

writers=(-v -x -o -m -i -g --vtu --medit --svg -q)
cases=(
  "$src/data/a.poly|-a 8"
  "$src/data/a.poly|-a 2 -s 7 --all-quad"
  "$src/data/robustness/nearly_touching.poly|-a 6"
  "$src/data/robustness/nearly_touching.poly|-s 8"
  "$src/data/robustness/slit_ulps.poly|-s 7"
  "$src/data/regions/lattice_inserts.poly|-a 5 -s 7"
  "$src/data/geo/geo_greece_50m.geojson|-s 7 --all-quad"
)
# Two loops 1e-9 apart: the gaps the band opens there came in heap order once.
[ -f "$shared/data/corpus/syn_near_touching.poly" ] && cases+=("$shared/data/corpus/syn_near_touching.poly|-a 6")

for c in "${cases[@]}"; do
  input=${c%%|*}
  read -r -a opts <<<"${c#*|}"
  name="$(basename "$input") ${c#*|}"
  ok=1
  # One thread once, then two threads four times: the heap's layout varies from run to run
  # with the threads' timing, and a result that depends on it shows in some runs only.
  for run in 1 2 3 4 5; do
    t=$([ $run -eq 1 ] && echo 1 || echo 2)
    rm -rf "$tmp/$run"
    mkdir -p "$tmp/$run"
    for binary in "" --binary; do
      if ! OMP_NUM_THREADS=$t "$bin" -p "$input" "${opts[@]}" "${writers[@]}" $binary -u "$tmp/$run/m$binary" --quiet \
           >"$tmp/log" 2>&1; then
        echo "FAIL $name: mixquad failed with $t threads: $(tail -n 1 "$tmp/log")"
        ok=0
      fi
    done
    [ $run -eq 1 ] && continue
    files=$(cd "$tmp/1" && ls)
    [ -n "$files" ] || { echo "FAIL $name: no output"; ok=0; }
    for f in $files; do
      if ! cmp -s "$tmp/1/$f" "$tmp/$run/$f"; then
        echo "FAIL $name: $f differs between 1 and 2 threads (run $run)"
        ok=0
      fi
    done
    rm -rf "$tmp/$run"
  done
  if [ $ok -eq 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
  rm -rf "$tmp/1"
done

echo "thread determinism: $passed passed, $failed failed"
[ $failed -eq 0 ]
