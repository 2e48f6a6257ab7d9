#!/usr/bin/env bash
# The ASCII STL of several parts read by an outside program (issue 27): PrusaSlicer 2.5 opens the
# default sample's assembly-ascii.stl, one `solid link-N` a link, and finds every link in it: as
# many facets as the four link-N-ascii.stl files hold together, the four parts, their volumes summed
# (within 0.01 %), manifold. Usage: stl_ascii_slicer.sh SCREWMESH_EXE SOURCE_DIR. Fails, never
# skips, without prusa-slicer or jq (scripts/setup installs both).
set -uo pipefail
exe=$1 src=$2
. "$src/tests/sample_run.sh"
require_tools prusa-slicer jq
run_default_sample "$exe" "$src" '.solids = ["links", "assembly"] | .formats = ["stl-ascii"] | .figures = []'
# One value of `prusa-slicer --info FILE`.
info() { prusa-slicer --info "$1" 2>/dev/null | grep -m1 "^$2 = " | sed 's/.* = *//'; }
status=0
assembly=$work/out/assembly-ascii.stl
solids=$(grep -c '^solid link-[1-4]$' "$assembly")
[[ $solids == 4 ]] || { echo "FAIL: assembly-ascii.stl holds $solids solids named link-N, not 4"; status=1; }
facets=0 volume=0
for n in 1 2 3 4; do
  f=$(info "$work/out/link-$n-ascii.stl" number_of_facets) v=$(info "$work/out/link-$n-ascii.stl" volume)
  [[ -n $f && -n $v ]] || { echo "FAIL: prusa-slicer cannot read link-$n-ascii.stl"; exit 1; }
  facets=$((facets + f)) volume=$(awk -v a="$volume" -v b="$v" 'BEGIN { printf "%.6f", a + b }')
done
prusa-slicer --info "$assembly" >"$work/assembly.info" 2>/dev/null || { echo "FAIL: prusa-slicer cannot read assembly-ascii.stl"; exit 1; }
get() { grep -m1 "^$1 = " "$work/assembly.info" | sed 's/.* = *//'; }
echo "assembly-ascii.stl: $(get number_of_facets) facets, $(get number_of_parts) parts, volume $(get volume) mm³;" \
  "the links: $facets facets, volume $volume mm³"
[[ $(get number_of_facets) == "$facets" ]] || { echo "FAIL: $(get number_of_facets) facets, not the links' $facets"; status=1; }
[[ $(get number_of_parts | tr -d ' ') == 4 ]] || { echo "FAIL: $(get number_of_parts) parts, not 4"; status=1; }
[[ $(get manifold) == yes ]] || { echo "FAIL: assembly-ascii.stl is not manifold to the slicer"; status=1; }
ok=$(awk -v a="$(get volume)" -v b="$volume" 'BEGIN { d = a - b; if (d < 0) d = -d; print (d <= 1e-4 * b) }')
[[ $ok == 1 ]] || { echo "FAIL: volume $(get volume), not the links' $volume"; status=1; }
exit $status
