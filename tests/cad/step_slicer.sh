#!/usr/bin/env bash
# Format step read by an outside program (issue 28): PrusaSlicer 2.5 opens every STEP file the
# default sample writes (links, assembly, tetrahedron, clearance coupon, kit, and the print when
# its printability analysis writes it; meshes at 0.004 mm) and reports the size and volume
# of the same part's STL: each size within 0.1 mm, the volume within 0.5 %.
# Usage: step_slicer.sh SCREWMESH_EXE SOURCE_DIR. Fails, never skips, without prusa-slicer or jq
# (scripts/setup installs both).
set -uo pipefail
exe=$1 src=$2
. "$src/tests/sample_run.sh"
require_tools prusa-slicer jq
run_default_sample "$exe" "$src" \
  '.solids = ["links", "assembly", "tetrahedron", "clearance-coupon", "print", "kit"] | .formats = ["stl", "step"] | .figures = [] | .chordal_error_mm = 0.004 | .kit_allow_support = true'
# One value of `prusa-slicer --info FILE`.
info() { grep -m1 "^$2 = " "$1" | sed 's/.* = *//'; }
status=0
count=0
for step in "$work"/out/*.step; do
  part=$(basename "$step" .step) stl=${step%.step}.stl
  prusa-slicer --info "$step" >"$work/step.info" 2>&1 || { echo "FAIL: prusa-slicer cannot read $part.step"; status=1; continue; }
  prusa-slicer --info "$stl" >"$work/stl.info" 2>&1 || { echo "FAIL: prusa-slicer cannot read $part.stl"; status=1; continue; }
  line="$part:"
  for key in size_x size_y size_z volume; do
    a=$(info "$work/step.info" $key) b=$(info "$work/stl.info" $key)
    [[ -n $a && -n $b ]] || { echo "FAIL: $part: no $key"; status=1; continue; }
    line+=" $key $a (stl $b)"
    if [[ $key == volume ]]; then ok=$(awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; if (d < 0) d = -d; print (d <= 0.005 * a) }')
    else ok=$(awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; if (d < 0) d = -d; print (d <= 0.1) }'); fi
    [[ $ok == 1 ]] || { echo "FAIL: $part: $key $a in STEP, $b in STL"; status=1; }
  done
  # PrusaSlicer triangulates the STEP itself (OCCT's BRepMesh): at a kit's knee, where a keel's
  # cone ends in its apex on the bar's keel, it leaves one degenerate facet (one open edge, which
  # its own repair removes); anything more is a fault of the file.
  open=$(info "$work/step.info" open_edges)
  if [[ $part == kit-link-* ]]; then [[ ${open:-0} -le 1 ]] || { echo "FAIL: $part.step: $open open edges to the slicer"; status=1; }
  else grep -q '^manifold = yes' "$work/step.info" || { echo "FAIL: $part.step is not manifold to the slicer"; status=1; }; fi
  echo "$line"
  count=$((count + 1))
done
has() { [[ -f "$work/out/$1" ]] && echo 1 || echo 0; }
want=$((11 + $(has print.stl)))
[[ $(has print.stl) == $(has print.step) ]] || { echo "FAIL: print.stl and print.step: one written without the other"; status=1; }
[[ $count -eq $want ]] || { echo "FAIL: $count STEP files, not $want (links, assembly, tetrahedron, coupon, kit, print if written)"; status=1; }
exit $status
