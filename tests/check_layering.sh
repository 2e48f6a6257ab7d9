#!/usr/bin/env bash
# Data flows one way (docs/architecture.md): a module includes only the modules below it.
# Usage: check_layering.sh SOURCE_DIR. Prints each include that climbs, and fails when one does.
set -euo pipefail
cd "$1"
# module folder → the modules it may include (itself included)
declare -A allowed=(
  [core]="core"
  [geom]="core geom"
  [geom/mesh]="core geom mesh"
  [export]="core geom export"
  [cad]="core geom cad"
  [raytrace]="core geom raytrace"
  [figures]="core geom raytrace figures"
  [pipeline]="core geom mesh export cad raytrace figures pipeline"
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
exit $status
