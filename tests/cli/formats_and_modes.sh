#!/usr/bin/env bash
# Output formats and refinement modes from the command line.
#   MIXQUAD_BIN=build/mixquad tests/cli/formats_and_modes.sh SOURCE_DIR
# 1. Every writer's file is read back by a real reader where one is installed: meshio
#    (/usr/bin/python3) with the node and element counts mixquad printed, and Gmsh
#    (`gmsh -check`) for the .msh and .mesh files.
# 2. Each refinement mode alone and all together gives a mesh the library checker (--check)
#    and, where present, meshcheck.py accept; re-meshing from NAME.oct without refinement
#    writes the same mesh; -l refines.
# 3. Every bad refinement input (data/bad_refinement/) exits 2 with one line naming the file
#    and its line, and writes nothing.
# Prints "N passed, M failed"; exits non-zero on any failure.
set -u
src=${1:?usage: formats_and_modes.sh SOURCE_DIR}
bin=${MIXQUAD_BIN:?set MIXQUAD_BIN to the mixquad binary}
shared=${MIXQUAD_SHARED_DIR:-$src/../shared}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { echo "FAIL $1: $2"; failed=$((failed + 1)); }
a="$src/data/a.poly"

have_meshio=0
/usr/bin/python3 -c 'import meshio' 2>/dev/null && have_meshio=1
have_gmsh=0
command -v gmsh >/dev/null && have_gmsh=1
have_checker=0
[ -f "$shared/tools/meshcheck.py" ] && /usr/bin/python3 -c 'import numpy' 2>/dev/null && have_checker=1

# "  mesh      114 nodes, 74 elements: ..." -> "114 74"
counts() { sed -n 's/^  mesh *\([0-9]*\) nodes, \([0-9]*\) elements.*/\1 \2/p' "$1"; }

# --- 1. formats ---------------------------------------------------------------------------
for input in "$a" "$src/data/square_with_hole.off"; do
  name=$(basename "$input")
  out="$tmp/f"
  rm -f "$out".*
  if ! "$bin" -p "$input" -s 5 -u "$out" -v -x -o -m -i -g --vtu --medit >"$tmp/log" 2>&1; then
    fail "$name formats" "mixquad failed: $(tail -n 1 "$tmp/log")"; continue
  fi
  read -r nodes cells < <(counts "$tmp/log")
  for ext in vtk vtu msh mesh off m3d mvm gmf oct; do
    if [ -s "$out.$ext" ]; then pass; else fail "$name" "no $ext file"; fi
  done
  "$bin" -p "$input" -s 5 -u "$tmp/q" --msh41 --vtu -v -q --quiet 2>"$tmp/log" || fail "$name -q" "$(tail -n 1 "$tmp/log")"
  if [ $have_meshio -eq 1 ]; then
    if /usr/bin/python3 "$src/tests/io/meshio_roundtrip.py" --nodes "$nodes" --cells "$cells" \
         "$out.vtk" "$out.vtu" "$out.msh" "$out.mesh" >"$tmp/log" 2>&1 &&
       /usr/bin/python3 "$src/tests/io/meshio_roundtrip.py" --nodes "$nodes" --cells "$cells" \
         --cell-data level,type,min_angle,scaled_jacobian "$tmp/q.msh" "$tmp/q.vtu" "$tmp/q.vtk" >>"$tmp/log" 2>&1; then
      pass
    else
      fail "$name meshio" "$(tail -n 2 "$tmp/log" | tr '\n' ' ')"
    fi
  fi
  if [ $have_gmsh -eq 1 ]; then
    for f in "$out.msh" "$tmp/q.msh" "$out.mesh"; do
      if gmsh -check "$f" >"$tmp/log" 2>&1 && ! grep -q '^Error' "$tmp/log" &&
         grep -q "Info    : $nodes nodes" "$tmp/log"; then
        pass
      else
        fail "$name gmsh $(basename "$f")" "$(grep -m1 -E 'Error|nodes' "$tmp/log")"
      fi
    done
  fi
done
[ $have_meshio -eq 1 ] || echo "note: meshio not installed, its reads skipped"
[ $have_gmsh -eq 1 ] || echo "note: gmsh not installed, its checks skipped"

# --- 2. refinement modes --------------------------------------------------------------------
check_mesh() {  # label, then mixquad arguments (output $tmp/m)
  local label=$1; shift
  rm -f "$tmp"/m.*
  if ! "$bin" -p "$a" "$@" -u "$tmp/m" -v --check --quiet 2>"$tmp/log"; then
    fail "$label" "mixquad failed: $(tail -n 1 "$tmp/log")"; return 1
  fi
  if [ $have_checker -eq 1 ] && ! /usr/bin/python3 "$shared/tools/meshcheck.py" "$tmp/m.vtk" --input "$a" >"$tmp/report" 2>&1; then
    fail "$label" "meshcheck: $(tail -n 1 "$tmp/report")"; return 1
  fi
  pass
}
cells_of() { grep -m1 '^CELLS' "$1" | cut -d' ' -f2; }
# A valid mesh with more elements than $base.
check_finer() {  # label, then mixquad arguments
  local label=$1
  if check_mesh "$@" && [ "$(cells_of "$tmp/m.vtk")" -le "$base" ]; then fail "$label" "no finer than $base elements"; fi
}
check_mesh "-s 3" -s 3
base=$(cells_of "$tmp/m.vtk")
check_finer "-b" -s 3 -b "$src/data/refinement/a_blocks.reg"
check_finer "-r" -s 3 -r "$src/data/refinement/a_region.poly" 8
check_finer "-w" -s 3 -w "$src/data/refinement/a_drawing.poly" 7
check_finer "--size-at" -s 3 --size-at 0.5,-0.6,0.002 --grading 0.4
check_mesh "all modes" -a 2 -s 4 -b "$src/data/refinement/a_blocks.reg" -r "$src/data/refinement/a_region.poly" 7 \
  -w "$src/data/refinement/a_drawing.poly" 6 --size-at 0.3,-0.75,0.003 --max-size 0.05
cp "$tmp/m.vtk" "$tmp/first.vtk"
cp "$tmp/m.oct" "$tmp/first.oct"
check_mesh "-c" -c "$tmp/first.oct"
if cmp -s "$tmp/first.vtk" "$tmp/m.vtk"; then pass; else fail "-c" "re-meshing from the .oct changed the mesh"; fi
base=$(cells_of "$tmp/first.vtk")
seq 0 5 $((base - 1)) >"$tmp/list.txt"
check_finer "-c -l" -c "$tmp/first.oct" -l "$tmp/list.txt"

# Determinism: the same run twice writes the same bytes, in every format.
for run in 1 2; do
  "$bin" -p "$a" -a 2 -s 5 -b "$src/data/refinement/a_blocks.reg" -u "$tmp/det$run" -v -x --msh41 -o -m -i -g --vtu --medit -q --quiet
done
for ext in vtk msh off m3d mvm gmf vtu mesh oct; do
  if cmp -s "$tmp/det1.$ext" "$tmp/det2.$ext"; then pass; else fail "determinism" "two runs wrote different .$ext files"; fi
done

# A failed run leaves an existing output alone (outputs are renamed into place).
echo "precious" >"$tmp/keep.vtk"
"$bin" -p "$a" -s 3 -b "$src/data/bad_refinement/word_level.reg" -u "$tmp/keep" >/dev/null 2>&1
if [ "$(cat "$tmp/keep.vtk")" = precious ] && [ ! -e "$tmp/keep.oct" ]; then pass; else fail "failed run" "touched an existing output"; fi

# --- 3. bad refinement inputs ----------------------------------------------------------------
"$bin" -p "$a" -s 3 -u "$tmp/good" --quiet
for f in "$src"/data/bad_refinement/*; do
  name=$(basename "$f")
  case "$name" in
    *.reg) args=(-s 3 -b "$f") ;;
    *.oct) args=(-c "$f") ;;
    *.txt) args=(-c "$tmp/good.oct" -l "$f") ;;
    *) continue ;;
  esac
  rm -f "$tmp"/bad.*
  timeout 5 "$bin" -p "$a" "${args[@]}" -u "$tmp/bad" >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
  if [ $rc -ne 2 ]; then fail "$name" "exit $rc, expected 2"; continue; fi
  if [ "$(wc -l <"$tmp/stderr")" -ne 1 ]; then fail "$name" "expected one line: $(cat "$tmp/stderr")"; continue; fi
  if ! grep -qE "$name:[0-9]+: " "$tmp/stderr"; then fail "$name" "no FILE:LINE: $(cat "$tmp/stderr")"; continue; fi
  if ls "$tmp"/bad.* >/dev/null 2>&1; then fail "$name" "an output file was written"; continue; fi
  pass
done

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
