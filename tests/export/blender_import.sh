#!/usr/bin/env bash
# What docs/file_formats.md says of Blender (issue 27), checked in Blender itself, headless: the
# default sample's motion.glb and link-1.obj imported as a user would (blender_import.py).
# Usage: blender_import.sh SCREWMESH_EXE SOURCE_DIR. Skipped (77) without Blender, which
# scripts/setup does not install (Debian 12: apt install blender, ~100 MB).
set -uo pipefail
exe=$1 src=$2
command -v blender >/dev/null 2>&1 || { echo "blender not installed: skipped"; exit 77; }
. "$src/tests/sample_run.sh"
run_default_sample "$exe" "$src" '.solids = ["links", "assembly"] | .formats = ["stl", "stl-ascii", "glb", "obj"] | .figures = []'
blender -b --factory-startup --python-exit-code 1 --python "$src/tests/export/blender_import.py" -- "$work/out" 2>&1 |
  grep -E "^(ok|FAIL)|Error|error" 
exit "${PIPESTATUS[0]}"
