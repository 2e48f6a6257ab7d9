#!/usr/bin/env bash
# docs/architecture.md's include graph is the code's: the list between its include-graph markers
# equals what scripts/include-graph measures. Usage: check_include_graph.sh SOURCE_DIR
set -uo pipefail
cd "$1" || exit 1
documented=$(sed -n '/<!-- include-graph: begin -->/,/<!-- include-graph: end -->/p' docs/architecture.md |
             grep ' → ' | sed 's/^ *//')
measured=$(bash scripts/include-graph .)
if [[ "$documented" != "$measured" ]]; then
  echo "docs/architecture.md's include graph differs from the code's (scripts/include-graph):"
  diff <(echo "$documented") <(echo "$measured")
  exit 1
fi
echo "the documented include graph is the code's ($(wc -l <<<"$measured") modules)"
