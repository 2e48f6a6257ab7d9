#!/usr/bin/env bash
# The print parts through a real slicer (issue 15): runs one sample (the default or Perez
# Gracia's example 2: one ctest each) with the print solids, then slices print.3mf (when the
# printability analysis let it be written; else it must be absent and the refusal on stderr), the
# clearance coupon and every part file but the kit's with PrusaSlicer and fails on any warning or
# error in its output; admesh checks print.stl (nothing to fix, four parts). The kit, written even
# where its links need support (kit_allow_support), is sliced part by part twice at 0.2 mm layers
# (the layers the printability analysis assumes), supports off and PrusaSlicer's auto supports on:
# no warning, and the slicer extrudes support under a part exactly when the analysis' verdict is
# "needs support".
# Usage: slice_print.sh SCREWMESH_EXE SOURCE_DIR SAMPLE (a spec of samples/, without .json).
# Skipped (77) without prusa-slicer, except on CI, where scripts/setup has installed it and the
# test must run.
set -uo pipefail
exe=$1 src=$2 sample=$3
if ! command -v prusa-slicer >/dev/null 2>&1; then
  [[ ${CI:-} == true ]] && { echo "prusa-slicer is missing on CI (scripts/setup installs it)"; exit 1; }
  echo "prusa-slicer not installed: skipped"; exit 77
fi
. "$src/tests/sample_run.sh"
run_sample "$exe" "$src" "$sample" '.solids = ["cylindroid", "tetrahedron", "links", "print", "clearance-coupon", "kit"]
  | .formats = ["stl", "3mf"] | .figures = [] | .kit_allow_support = true'
status=0
fail() { echo "FAIL: $*"; status=1; }

# The slicer's own lines on a clean slice: its one start-up trace, progress ("NN => step") and the
# result. Anything else it prints is a warning or an error.
clean_line='^(\[[^]]*\] \[0x[0-9a-f]+\] \[trace\] +Initializing StaticPrintConfigs|[0-9]+ => .*|Slicing result exported to .*)$'
# A Prusa i3 MK3's bed and height, so that the sizes are checked against a real printer's.
printer=(--bed-shape 0x0,250x0,250x210,0x210 --max-print-height 210)

# slice FILE [SLICER OPTION...]: G-code into $work/out.gcode, kept for the caller until the next slice.
slice() {
  local file=$1 log=$work/slice.log start end
  shift
  start=$(date +%s%N)
  prusa-slicer --export-gcode "${printer[@]}" "$@" --output "$work/out.gcode" "$file" >"$log" 2>&1
  local rc=$?
  end=$(date +%s%N)
  printf '  %-46s %4d ms\n' "${file#"$work"/}" $(((end - start) / 1000000))
  [[ $rc -eq 0 ]] || fail "prusa-slicer exit $rc on $file"
  local noise
  noise=$(grep -Ev "$clean_line" "$log")
  [[ -z $noise ]] || fail "prusa-slicer on ${file#"$work"/}: $noise"
  [[ -s $work/out.gcode ]] || fail "no G-code for $file"
}

# The sample's files sliced.
check_sample() {
  local out=$work/out print report parts n supports verdict f i field need
  # A print that the printability analysis refuses is not written: report.json and stderr say why.
  print=$(jq -r '.print.written' "$out/report.json")
  case $print in
    true) ;;
    false)
      [[ ! -e $out/print.3mf && ! -e $out/print.stl ]] || fail "$sample: a refused print was written"
      grep -q '^screwmesh: warning: print: ' "$work/run.log" || fail "$sample: the refusal of the print is not on stderr"
      echo "$sample: no print ($(jq -r '.print.verdict' "$out/report.json")), the other parts sliced" ;;
    *) fail "$sample: report.json has no print.written"; return ;;
  esac
  echo "$sample:"
  # Every part file (not the assembly, which stays in the world frame), print.stl too; the kit's
  # below, at the layers its analysis assumes.
  for f in "$out"/*.3mf "$out"/print.stl; do
    [[ -f $f && $(basename "$f") != assembly* && $(basename "$f") != kit-* ]] && slice "$f"
  done
  # The kit: each part alone, 0.2 mm layers, supports off, then auto supports: support extruded
  # exactly under the parts the analysis says need it.
  [[ $(jq -r '.kit.written' "$out/report.json") == true ]] || fail "$sample: no kit ($(jq -r '.kit.refusal' "$out/report.json"))"
  for i in 1 2 3 4; do
    f=$out/kit-link-$i.3mf
    [[ -f $f ]] || continue
    slice "$f" --layer-height 0.2 --first-layer-height 0.2
    slice "$f" --layer-height 0.2 --first-layer-height 0.2 --support-material
    supports=$(grep -c '^;TYPE:Support material' "$work/out.gcode")
    verdict=$(jq -r ".kit.parts[$((i - 1))].verdict" "$out/report.json")
    echo "    kit-link-$i: analysis \"$verdict\", PrusaSlicer's auto supports: $supports support runs"
    case $verdict in
      free) [[ $supports == 0 ]] || fail "$sample: the analysis finds kit-link-$i free, PrusaSlicer supports it" ;;
      "needs support") [[ $supports != 0 ]] || fail "$sample: the analysis says kit-link-$i needs support, PrusaSlicer adds none" ;;
      *) fail "$sample: kit-link-$i: verdict $verdict" ;;
    esac
  done
  for need in clearance-coupon.3mf tetrahedron.3mf link-1.3mf kit-link-1.3mf; do
    [[ -f $out/$need ]] || fail "$sample: no $need"
  done
  [[ $print == true ]] || return
  [[ -f $out/print.3mf ]] || fail "$sample: no print.3mf"
  # admesh: the print's STL needs no repair (its exit code is always 0: read its report).
  report=$(admesh -e -d -v "$out/print.stl" 2>&1)
  count() { grep -E "^$1 *:" <<<"$report" | head -1 | sed -E 's/^[^:]*: *([0-9]+).*/\1/'; }
  for field in "Total disconnected facets" "Degenerate facets" "Edges fixed" "Facets removed" "Facets added" \
               "Facets reversed" "Backwards edges" "Normals fixed"; do
    n=$(count "$field")
    [[ ${n:-x} == 0 ]] || fail "admesh: $sample print.stl $field: ${n:-missing}"
  done
  parts=$(count "Number of parts")
  [[ ${parts:-0} == 4 ]] || fail "admesh: $sample print.stl has ${parts:-no} parts, not the 4 links"
}

check_sample
exit $status
