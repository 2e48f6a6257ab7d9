#!/usr/bin/env bash
# Format step read by FreeCAD 0.20 (issue 28, optional): `freecadcmd` imports every STEP file the
# default sample writes (as step_slicer.sh: meshes at 0.004 mm) and finds each shape valid, each
# shell closed, the solids a part should have, and the volume of the same part's STL (FreeCAD's
# Mesh) within 0.5 %. Skipped (exit 77) without FreeCAD, which scripts/setup does not install:
# Debian 12's freecad took 4 min and 119 MB to install on a loaded 2-core machine.
# Usage: step_freecad.sh SCREWMESH_EXE SOURCE_DIR.
set -uo pipefail
exe=$1 src=$2
command -v freecadcmd >/dev/null 2>&1 || { echo "freecadcmd is not installed: skipped"; exit 77; }
. "$src/tests/sample_run.sh"
require_tools jq
run_default_sample "$exe" "$src" \
  '.solids = ["links", "assembly", "tetrahedron", "clearance-coupon", "print", "kit"] | .formats = ["stl", "step"] | .figures = [] | .chordal_error_mm = 0.004 | .kit_allow_support = true'
cat >"$work/check.py" <<PY
import glob, os, Mesh, Part
solids = {"assembly": 4, "print": 4, "clearance-coupon": 10}
bad = 0
files = sorted(glob.glob("$work/out/*.step"))
for f in files:
    part = os.path.basename(f)[:-5]
    s = Part.read(f)
    stl = Mesh.Mesh(f[:-5] + ".stl").Volume
    ok = s.isValid() and all(x.isClosed() for x in s.Shells) and len(s.Solids) == solids.get(part, 1) and abs(s.Volume - stl) <= 0.005 * s.Volume
    print("%s: valid %s, %d solids, volume %.3f (stl %.3f)%s" % (part, s.isValid(), len(s.Solids), s.Volume, stl, "" if ok else " FAIL"))
    bad += not ok
print("%d passed, %d failed" % (len(files) - bad, bad))
open("$work/status", "w").write("0" if bad == 0 and len(files) >= 11 else "1")
PY
freecadcmd "$work/check.py" 2>&1 | grep -E ': valid|passed'
exit "$(cat "$work/status" 2>/dev/null || echo 1)"
