#!/usr/bin/env bash
# A Slurm job array: each array task plans its shard of one sweep; a job that depends on the
# array merges them (docs/scale.md). Submit from a directory that every node sees:
#   jid=$(sbatch --parsable scripts/cluster/slurm-sweep.sbatch CASES OUT)
#   sbatch --dependency=afterok:$jid --wrap "mhs bench merge OUT/sweep OUT/shard-*"
# Tasks are numbered 1..N by --array; N is the array's size. Other sweep options follow OUT.
#SBATCH --job-name=mhs-sweep
#SBATCH --array=1-4
#SBATCH --cpus-per-task=2
#SBATCH --output=mhs-sweep-%a.log
set -euo pipefail
cases=$1 out=$2; shift 2
k=$SLURM_ARRAY_TASK_ID n=$SLURM_ARRAY_TASK_COUNT
"${MHS:-mhs}" bench sweep "$cases" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$n" \
  --out "$out/shard-$k" "$@"
