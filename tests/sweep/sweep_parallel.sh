#!/bin/bash
# GNU parallel as a sweep's engine (issue 32, docs/sweeps.md): N seeded random tasks swept in four
# shards at once, `parallel screwmesh sweep ... --shard {}/4 ::: 1 2 3 4`, and merged: the bytes
# of one unsharded run. Then a shard stopped half way and rerun resumes to the same bytes.
# Usage: sweep_parallel.sh SCREWMESH N [WHAT]. Fails, never skips, without parallel (scripts/setup).
set -euo pipefail
exe=$1 n=$2 what=${3:-synth}
command -v parallel >/dev/null || { echo "GNU parallel is not installed (scripts/setup installs it)" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$exe" sweep --random "$n" --seed 32 --out "$dir/tasks.jsonl"
[ "$(wc -l < "$dir/tasks.jsonl")" -eq "$n" ] || { echo "--random $n wrote $(wc -l < "$dir/tasks.jsonl") lines" >&2; exit 1; }
"$exe" sweep "$dir/tasks.jsonl" --out "$dir/single.jsonl" --what "$what" --threads 1 > /dev/null
parallel --will-cite --halt now,fail=1 "$exe" sweep "$dir/tasks.jsonl" --out "$dir/shard-{}.jsonl" --shard {}/4 \
  --what "$what" --threads 1 '>' /dev/null ::: 1 2 3 4
"$exe" sweep merge "$dir"/shard-{1,2,3,4}.jsonl --out "$dir/merged.jsonl"
[ "$(wc -l < "$dir/single.jsonl")" -eq "$n" ] || { echo "one run gave $(wc -l < "$dir/single.jsonl") results of $n" >&2; exit 1; }
for k in 1 2 3 4; do
  [ -s "$dir/shard-$k.jsonl" ] || { echo "shard $k/4 is empty" >&2; exit 1; }
done
cmp "$dir/single.jsonl" "$dir/merged.jsonl" || { echo "the four shards merged differ from one run" >&2; exit 1; }
# A shard stopped half way, a torn line after its last result, then rerun: the same bytes as before.
cp "$dir/shard-2.jsonl" "$dir/whole-2.jsonl"
half=$(( $(wc -l < "$dir/whole-2.jsonl") / 2 ))
[ "$half" -ge 1 ] || { echo "shard 2/4 has too few results to stop half way" >&2; exit 1; }
{ head -n "$half" "$dir/whole-2.jsonl"; sed -n "$((half + 1))p" "$dir/whole-2.jsonl" | head -c 25; } > "$dir/shard-2.jsonl"
resumed=$("$exe" sweep "$dir/tasks.jsonl" --out "$dir/shard-2.jsonl" --shard 2/4 --what "$what" --threads 1)
echo "$resumed" | grep -q '"resumed_after_line": [1-9]' || { echo "the rerun did not resume: $resumed" >&2; exit 1; }
cmp "$dir/whole-2.jsonl" "$dir/shard-2.jsonl" || { echo "the resumed shard differs from its first run" >&2; exit 1; }
echo "$n tasks ($what): 4 shards under GNU parallel merged to the bytes of one run; a stopped shard resumed"
