# Sourced by the tests that hand a run's files to an outside program (tests/slice_print.sh,
# tests/cad/step_*.sh, tests/export/blender_import.sh, tests/export/stl_ascii_slicer.sh): the
# scratch folder and the run.
# require_tools TOOL...: exit 1 (a failure, never a skip) naming the first tool missing; scripts/setup
# installs them.
require_tools() {
  local tool
  for tool in "$@"; do
    command -v "$tool" >/dev/null 2>&1 || { echo "$tool is not installed (scripts/setup installs it)"; exit 1; }
  done
}

# run_sample EXE SOURCE_DIR SAMPLE JQ_FILTER: samples/SAMPLE.json changed by the jq filter, run
# into $work/out ($work a scratch folder removed on exit); exit 1 with the run's output when it fails.
run_sample() {
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  jq "$4" "$2/samples/$3.json" >"$work/spec.json" || { echo "FAIL: jq $4"; exit 1; }
  "$1" run "$work/spec.json" --out "$work/out" >"$work/run.log" 2>&1 || { echo "FAIL: screwmesh run $3: $(cat "$work/run.log")"; exit 1; }
}

# run_default_sample EXE SOURCE_DIR JQ_FILTER: run_sample on samples/default.json.
run_default_sample() { run_sample "$1" "$2" default "$3"; }
