#!/bin/bash
# scripts/slurm-sweep.sbatch as a Slurm job array runs it (issue 32): each array task with the
# variables Slurm sets (SLURM_ARRAY_TASK_ID, _MIN, _MAX, _COUNT; indices 0-3 here, so that K is
# counted from _MIN), and the shards merged: the bytes of one unsharded run.
# Usage: sweep_slurm.sh SCREWMESH SOURCE_DIR N
set -euo pipefail
exe=$1 src=$2 n=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$exe" sweep --random "$n" --seed 33 --out "$dir/tasks.jsonl"
"$exe" sweep "$dir/tasks.jsonl" --out "$dir/single.jsonl" --threads 1 > /dev/null
for id in 0 1 2 3; do
  SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=3 SLURM_ARRAY_TASK_COUNT=4 SLURM_CPUS_PER_TASK=1 \
    SCREWMESH=$exe bash "$src/scripts/slurm-sweep.sbatch" "$dir/tasks.jsonl" "$dir/results" > /dev/null
done
ls "$dir"/results-{1,2,3,4}-of-4.jsonl > /dev/null
"$exe" sweep merge "$dir"/results-*-of-4.jsonl --out "$dir/merged.jsonl"
cmp "$dir/single.jsonl" "$dir/merged.jsonl" || { echo "the array's shards merged differ from one run" >&2; exit 1; }
# Without the array's variables the script refuses, naming what is missing.
if out=$(SCREWMESH=$exe bash "$src/scripts/slurm-sweep.sbatch" "$dir/tasks.jsonl" "$dir/x" 2>&1); then
  echo "ran outside a job array" >&2; exit 1
fi
echo "$out" | grep -q SLURM_ARRAY_TASK_ID || { echo "unexpected refusal: $out" >&2; exit 1; }
echo "$n tasks: a 4-task Slurm array merged to the bytes of one run"
