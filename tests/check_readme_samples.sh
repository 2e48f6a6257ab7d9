#!/usr/bin/env bash
# The README's table "What the samples produce" is what the runs produce: scripts/sample-table
# runs every run sample and prints the table; this fails, showing the difference, when the
# README's copy (between its sample-table markers) is not that output.
# Usage: check_readme_samples.sh SCREWMESH SOURCE_DIR
set -euo pipefail
exe=$1
cd "$2"
made=$(scripts/sample-table "$exe")
kept=$(sed -n '/<!-- sample-table: begin -->/,/<!-- sample-table: end -->/p' README.md | sed '1d;$d')
[[ -n $kept ]] || { echo "README.md has no sample-table block" >&2; exit 1; }
if [[ "$made" != "$kept" ]]; then
  echo "README.md's sample table differs from the runs (scripts/sample-table > the block):" >&2
  diff <(echo "$kept") <(echo "$made") >&2 || true
  exit 1
fi
echo "README.md's sample table: $(echo "$kept" | wc -l) lines, as the runs give"
