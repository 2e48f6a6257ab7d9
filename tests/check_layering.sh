#!/usr/bin/env bash
# Data flows one way (docs/architecture.md): a module includes only the modules below it.
# Usage: check_layering.sh SOURCE_DIR. Prints each include that climbs, and fails when one does.
set -euo pipefail
cd "$1"
# module folder → the modules it may include (itself included)
below_pipeline="core geom mesh export cad raytrace figures pipeline"
declare -A allowed=(
  [core]="core"
  [geom]="core geom"
  [geom/mesh]="core geom mesh"
  [export]="core geom export"
  [cad]="core geom cad"
  [raytrace]="core geom raytrace"
  [figures]="core geom raytrace figures"
  [pipeline]="$below_pipeline"
  [spec]="$below_pipeline spec"
  [report]="$below_pipeline spec report"
  [output]="$below_pipeline spec report output"
  [sweep]="$below_pipeline spec sweep"
  [cli]="$below_pipeline spec report output sweep"
  [python]="$below_pipeline spec report output"
)
status=0
for dir in "${!allowed[@]}"; do
  # geom's own files, without the mesh module below it in the tree
  files=$(find "$dir" \( -name '*.cpp' -o -name '*.h' \) | { [ "$dir" = geom ] && grep -v '^geom/mesh/' || cat; })
  for f in $files; do
    while IFS= read -r used; do
      [[ " ${allowed[$dir]} " == *" $used "* ]] || { echo "$f includes screwmesh/$used/ (module $dir may use: ${allowed[$dir]})"; status=1; }
    done < <(grep -oE '#include "screwmesh/[a-z_]+/' "$f" | sed 's|#include "screwmesh/||; s|/$||' | sort -u)
  done
done
# The executable's own headers (cli/*.h) are no library's: only cli/ and its tests include them.
for h in cli/*.h; do
  name=$(basename "$h")
  for f in $(grep -rlF "#include \"$name\"" --include='*.cpp' --include='*.h' "${!allowed[@]}" bench tests | grep -vE '^(cli|tests/cli)/' || true); do
    echo "$f includes the executable's $h"; status=1
  done
done
# The report is text and the spec is reading: neither writes a file (output/ fills the folder).
for dir in spec report; do
  for f in $(grep -rlE '#include "screwmesh/core/atomic_output.h"' "$dir" || true); do
    echo "$f writes files (screwmesh/core/atomic_output.h): only output/ fills the output folder"; status=1
  done
done
exit $status
