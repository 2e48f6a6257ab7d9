#!/bin/bash
# A sweep as a Slurm job array (docs/sweeps.md): array task K of N sweeps shard K/N of TASKS into
# RESULTS-K-of-N.jsonl; once all are done, `screwmesh sweep merge RESULTS-*-of-N.jsonl --out
# RESULTS.jsonl` gives the bytes of one unsharded run. A rerun of a task resumes its shard.
#   sbatch --array=1-64 scripts/slurm-sweep.sbatch TASKS.jsonl RESULTS [--what design]
# $SCREWMESH names the executable (default: screwmesh on PATH). The array's indices may start
# anywhere (--array=0-63 too): K counts from SLURM_ARRAY_TASK_MIN.
#SBATCH --job-name=screwmesh-sweep
#SBATCH --array=1-4
#SBATCH --cpus-per-task=1
#SBATCH --output=screwmesh-sweep-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N $0 TASKS.jsonl RESULTS [sweep options...]" >&2
  exit 2
fi
tasks=$1 results=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?not a job array task: submit with sbatch --array=1-N}"
min=${SLURM_ARRAY_TASK_MIN:-1}
count=${SLURM_ARRAY_TASK_COUNT:-$(( ${SLURM_ARRAY_TASK_MAX:?} - min + 1 ))}
k=$(( SLURM_ARRAY_TASK_ID - min + 1 ))
exec "${SCREWMESH:-screwmesh}" sweep "$tasks" --out "$results-$k-of-$count.jsonl" --shard "$k/$count" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" "$@"
