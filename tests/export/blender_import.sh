#!/usr/bin/env bash
# What docs/file_formats.md says of Blender (issue 27), checked in Blender itself, headless: the
# default sample's motion.glb and link-1.obj imported as a user would (blender_import.py).
# Usage: blender_import.sh SCREWMESH_EXE SOURCE_DIR. Skipped (77) without Blender, which
# scripts/setup does not install (Debian 12: apt install blender, ~100 MB).
set -uo pipefail
exe=$1 src=$2
command -v blender >/dev/null 2>&1 || { echo "blender not installed: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
jq '.solids = ["links", "assembly"] | .formats = ["stl", "stl-ascii", "glb", "obj"] | .figures = []' "$src/samples/default.json" >"$work/spec.json"
"$exe" run "$work/spec.json" --out "$work/out" >"$work/run.log" 2>&1 || { echo "FAIL: screwmesh run: $(cat "$work/run.log")"; exit 1; }
blender -b --factory-startup --python-exit-code 1 --python "$src/tests/export/blender_import.py" -- "$work/out" 2>&1 |
  grep -E "^(ok|FAIL)|Error|error" 
exit "${PIPESTATUS[0]}"
